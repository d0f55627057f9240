# SPDX-License-Identifier: GPL-2.0-or-later
"""vservo for Python: marker detectors on NumPy images, the PA10 model, the simulated camera's
renderer, the same code and numbers as the `vservo` command.

    import cv2, vservo
    d = vservo.detect(cv2.imread("frame.png"), marker="color")
    d.found, d.points            # True, 4x2 float64 array (u, v) in pixels
    vservo.Pa10().fk(vservo.Pa10.start)   # the camera frame at q0, 4x4
    run = vservo.servo(marker="color", motion="smooth", tau=0.003, dt=0.05)
    run.steps["err_max_px"], run.summary["tracked"]   # as steps.csv and summary.csv
"""

import collections as _collections
import os as _os

import numpy as _np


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

from ._vservo import Detection, Detector, Pa10, _servo, detect, reference_points, render  # noqa: E402

ServoRun = _collections.namedtuple("ServoRun", ["steps", "summary"])
ServoRun.__doc__ = """One run of the closed loop: steps, a structured float64 array with steps.csv's columns
(one record per step; NaN where steps.csv leaves a cell empty), and summary, a dict with
summary.csv's and limits.csv's columns."""


def _option_value(value):
    """An option's value as the command line gives it: text, a path, or a number (repr keeps
    every digit of a float)."""
    if isinstance(value, float):
        return repr(float(value))  # a NumPy float's own repr is not a number in NumPy 2
    return _os.fspath(value) if isinstance(value, _os.PathLike) else str(value)


def servo(marker=None, motion=None, dt=None, tau=None, robot=None, predict=None, points=None, depth=None,
          out=None, **options):
    """Runs the closed loop of `vservo servo` and returns a ServoRun (steps, summary).

    Every keyword is the command's option of that name (dashes as underscores: servo_gain is
    --servo-gain); an option left at None is not given, so the command's default applies
    (dt "auto", tau "auto", robot "pa10", predict "ff", points 4, depth "z", ...; marker is
    required, motion too unless camera=). True gives a switch, False or None leaves it out.
    motion is a file or a shipped motion's name ("fast", "smooth", ...), as --motion reads it.
    out: a folder to write the command's files into (steps.csv, summary.csv, ..., the plots);
    without it nothing is written. The same options give the command's steps; with tau "auto"
    or "frame" they depend on the detector's measured time, as the command's do. Errors raise
    ValueError (a bad option) or RuntimeError with the command's message. display and video
    are the command's only."""
    given = dict(marker=marker, motion=motion, dt=dt, tau=tau, robot=robot, predict=predict, points=points,
                 depth=depth, out=out, **options)
    args = []
    for name, value in given.items():
        if value is None or value is False:
            continue
        args.append("--" + name.replace("_", "-"))
        if value is not True:
            args.append(_option_value(value))
    names, table, summary = _servo(args)
    steps = _np.empty(len(table), dtype=[(name, _np.float64) for name in names])
    for column, name in enumerate(names):
        steps[name] = table[:, column]
    return ServoRun(steps, summary)


__all__ = ["Detection", "Detector", "Pa10", "ServoRun", "detect", "reference_points", "render", "servo"]
