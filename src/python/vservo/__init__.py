# SPDX-License-Identifier: GPL-2.0-or-later
"""vservo for Python: marker detectors on NumPy images, the PA10 model, the simulated camera's
renderer, the same code and numbers as the `vservo` command.

    import cv2, vservo
    d = vservo.detect(cv2.imread("frame.png"), marker="color")
    d.found, d.points            # True, 4x2 float64 array (u, v) in pixels
    vservo.Pa10().fk(vservo.Pa10.start)   # the camera frame at q0, 4x4
"""

import os as _os


def _share_directory():
    """vservo's shipped data (detector configs, motions): $VSERVO_SHARE_DIR, else beside the
    package as installed (<prefix>/share/vservo) or as built (<build>/share/vservo)."""
    here = _os.path.dirname(_os.path.abspath(__file__))
    for relative in ("../../../../share/vservo", "../../share/vservo"):
        candidate = _os.path.normpath(_os.path.join(here, relative))
        if _os.path.isdir(_os.path.join(candidate, "config")):
            return candidate
    return None


# The compiled part finds shipped data through the variable the commands also read.
if "VSERVO_SHARE_DIR" not in _os.environ and _share_directory():
    _os.environ["VSERVO_SHARE_DIR"] = _share_directory()

from ._vservo import Detection, Detector, Pa10, detect, reference_points, render  # noqa: E402

__all__ = ["Detection", "Detector", "Pa10", "detect", "reference_points", "render"]
