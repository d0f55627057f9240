# Type stubs of the package vservo (its compiled part, vservo._vservo, re-exported).
import os
from typing import Any, Dict, List, NamedTuple, Optional, Sequence, Union

import numpy as np
import numpy.typing as npt

class Detection:
    """One detector's answer for one image."""
    @property
    def found(self) -> bool: ...
    @property
    def points(self) -> npt.NDArray[np.float64]:
        """Nx2 (u, v) pixels in the detect CSV's order (4x2 when found, 0x2 when not)."""
    @property
    def center(self) -> Optional[npt.NDArray[np.float64]]: ...
    @property
    def ms(self) -> float: ...

class Detector:
    """A detector that keeps its last answer for tracking mode (as `vservo detect --track`)."""
    def __init__(self, marker: str = "color", config: Optional[str] = None, reference: Optional[str] = None) -> None: ...
    def detect(self, image: npt.NDArray[np.uint8]) -> Detection: ...
    def track(self, image: npt.NDArray[np.uint8]) -> Detection: ...
    def reset(self) -> None: ...
    @property
    def marker(self) -> str: ...

def detect(image: npt.NDArray[np.uint8], marker: str = "color", config: Optional[str] = None,
           reference: Optional[str] = None) -> Detection:
    """Detects `marker` in an HxWx3 uint8 BGR image; ValueError for an array that is no image."""

class Pa10:
    """The Mitsubishi PA10 carrying the camera."""
    start: List[float]
    def __init__(self) -> None: ...
    def fk(self, q: Sequence[float]) -> npt.NDArray[np.float64]:
        """The camera frame in world (4x4) at the joint angles q (rad), as `vservo fk`."""
    def tool(self, q: Sequence[float]) -> npt.NDArray[np.float64]: ...
    def eJe(self, q: Sequence[float]) -> npt.NDArray[np.float64]:
        """The tool's 6x7 Jacobian in the tool frame."""
    @property
    def limits(self) -> Dict[str, npt.NDArray[np.float64]]: ...

def render(marker: str, camera_T_marker: npt.ArrayLike, texture: Optional[str] = None) -> npt.NDArray[np.uint8]:
    """The default camera's view of the marker plate at camera_T_marker (4x4), HxWx3 uint8 BGR."""

def reference_points(marker: str, texture: Optional[str] = None) -> npt.NDArray[np.float64]:
    """The marker's reference points p1..p4 in its plate frame (4x3, metres)."""

class ServoRun(NamedTuple):
    """One closed-loop run: steps.csv's columns as a structured float64 array (NaN where the CSV
    cell is empty), summary.csv's and limits.csv's columns as a dict."""
    steps: npt.NDArray[Any]
    summary: Dict[str, Any]

def servo(marker: Optional[str] = None, motion: Optional[Union[str, os.PathLike[str]]] = None,
          dt: Optional[Union[str, float]] = None, tau: Optional[Union[str, float]] = None,
          robot: Optional[str] = None, predict: Optional[str] = None, points: Optional[int] = None,
          depth: Optional[str] = None, out: Optional[Union[str, os.PathLike[str]]] = None,
          **options: Any) -> ServoRun:
    """The closed loop of `vservo servo` with the same options (None: the command's default)."""
