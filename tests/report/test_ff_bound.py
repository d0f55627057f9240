# SPDX-License-Identifier: GPL-2.0-or-later
"""Tests of tools/report/ff_bound.py: the pinhole camera it reads from a run's targets.csv and the
ideal loops it computes, on hand-made geometry whose answers are known without the script.

Run by ctest (`report_tools`) with Debian's /usr/bin/python3; needs no vservo binary (the camera's
start pose, which the script gets from `vservo fk`, is given here).
"""

import math
import os
import subprocess
import sys
import tempfile
import unittest

import numpy as np

SOURCE = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(SOURCE, "tools", "report"))

import ff_bound  # noqa: E402

# A camera 0.6 m in front of the plate, looking at it, slightly turned; another camera than the
# course's (f = 823 px, principal point (512, 384)), so that nothing of it can be assumed.
CAMERA0 = ff_bound.pose(0.02, -0.01, 0.0, 0.05, -0.03, 0.02)
MARKER0 = ff_bound.pose(0.0, 0.0, 0.6, 0.1, 0.0, math.pi)
INTRINSICS = (600.0, 601.5, 330.25, 245.75)
POINTS = np.array([[-0.05, 0.05, 0, 1], [0.05, 0.05, 0, 1], [0.05, -0.05, 0, 1], [-0.05, -0.05, 0, 1.0]]).T


def write(path, text):
    with open(path, "w") as f:
        f.write(text)


def pixels(intrinsics, camera, marker):
    """The plate points seen from `camera`, written out without the script: x/z and y/z scaled."""
    fu, fv, cu, cv = intrinsics
    p = np.linalg.inv(camera) @ marker @ POINTS
    return [(fu * x / z + cu, fv * y / z + cv) for x, y, z in zip(p[0], p[1], p[2])]


def write_targets(run_dir, targets):
    write(os.path.join(run_dir, "targets.csv"), "point,u_px,v_px,exact_u_px,exact_v_px\n" + "".join(
        f"p{i + 1},{u:.7f},{v:.7f},{u:.7f},{v:.7f}\n" for i, (u, v) in enumerate(targets)))


class Camera(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.run = self.tmp.name

    def tearDown(self):
        self.tmp.cleanup()

    def test_the_pinhole_camera_comes_back_from_the_exact_projections(self):
        write_targets(self.run, pixels(INTRINSICS, CAMERA0, MARKER0))
        fitted = ff_bound.fit_pinhole(self.run, CAMERA0, MARKER0, POINTS)
        np.testing.assert_allclose(fitted, INTRINSICS, rtol=0, atol=1e-4)

    def test_targets_no_pinhole_camera_gives_are_refused(self):
        targets = pixels(INTRINSICS, CAMERA0, MARKER0)
        targets[2] = (targets[2][0] + 0.01, targets[2][1])  # a lens distortion, another run's file
        write_targets(self.run, targets)
        with self.assertRaises(SystemExit) as refused:
            ff_bound.fit_pinhole(self.run, CAMERA0, MARKER0, POINTS)
        self.assertIn("targets.csv: no pinhole camera", str(refused.exception))

    def test_too_few_targets_are_refused(self):
        write_targets(self.run, pixels(INTRINSICS, CAMERA0, MARKER0)[:2])
        with self.assertRaises(SystemExit) as refused:
            ff_bound.fit_pinhole(self.run, CAMERA0, MARKER0, POINTS[:, :2])
        self.assertIn("--points 3 or 4", str(refused.exception))

    def test_a_free_camera_run_has_no_start_configuration(self):
        write(os.path.join(self.run, "steps.csv"), "step,t,found,q1,q2,q3,q4,q5,q6,q7\n0,0,1,,,,,,,\n")
        with self.assertRaises(SystemExit) as refused:
            ff_bound.start_configuration(self.run)
        self.assertIn("steps.csv:2: no joint angles", str(refused.exception))


class IdealLoops(unittest.TestCase):
    def geometry(self):
        return ff_bound.Geometry(CAMERA0, INTRINSICS, POINTS)

    def test_constant_velocity_leaves_the_predictor_only_the_first_step(self):
        # The marker slides 1 cm per pose along x: the constant-velocity extrapolation is exact from
        # step 2 on, so the predictor's only error is step 1's, where it holds pose 0 as the simple
        # loop does; the simple loop lags one pose at every step.
        markers = [ff_bound.pose(0.01 * k, 0.0, 0.6, 0.1, 0.0, math.pi) for k in range(6)]
        first = pixels(INTRINSICS, CAMERA0, markers[0])
        marker_T_camera = np.linalg.inv(markers[0]) @ CAMERA0
        lag = [max(math.dist(a, b) for a, b in zip(pixels(INTRINSICS, markers[k - 1] @ marker_T_camera, markers[k]),
                                                   first)) for k in range(1, 6)]
        simple, ideal = ff_bound.rms_errors(markers, self.geometry())
        self.assertAlmostEqual(simple, math.sqrt(sum(e * e for e in lag) / 6), places=9)
        self.assertAlmostEqual(ideal, math.sqrt(lag[0] ** 2 / 6), places=9)
        self.assertGreater(lag[0], 1.0)

    def test_a_still_marker_has_no_error(self):
        markers = [MARKER0] * 4
        for rms in ff_bound.rms_errors(markers, self.geometry()):
            self.assertLess(rms, 1e-9)


    def test_the_exponential_map_inverts_its_logarithm(self):
        motion = ff_bound.pose(0.03, -0.02, 0.01, 0.4, -0.2, 0.3)
        np.testing.assert_allclose(ff_bound.se3_exp(ff_bound.se3_log(motion)), motion, atol=1e-12)
        twist = np.array([0.01, 0.02, -0.03, 0.0, 0.0, 0.0])
        np.testing.assert_allclose(ff_bound.se3_exp(twist)[:3, 3], twist[:3], atol=1e-15)

    def test_constant_acceleration_leaves_that_predictor_only_the_first_steps(self):
        # The marker's twist per pose grows by the same change each pose: exact for the
        # constant-acceleration extrapolation from step 3 on, not for the constant-velocity one.
        twist, change = np.array([0.004, 0.0, 0.002, 0.0, 0.01, 0.0]), np.array([0.001, 0.0005, 0.0, 0.002, 0.0, 0.001])
        markers = [MARKER0]
        for k in range(12):
            markers.append(ff_bound.se3_exp(twist + k * change) @ markers[-1])
        _, cv, ca = ff_bound.step_errors(markers, self.geometry())
        self.assertTrue(all(e < 1e-9 for e in ca[3:]), ca)
        self.assertTrue(all(e > 1e-3 for e in cv[3:]), cv)
        bounds = ff_bound.predictor_bounds(markers, self.geometry())
        self.assertLess(bounds["ca_after"], 1e-9)
        self.assertAlmostEqual(bounds["best"], math.sqrt(sum(min(a, b) ** 2 for a, b in zip(cv, ca)) / len(cv)), places=12)


class CommandLine(unittest.TestCase):
    def test_the_runs_motion_must_be_among_the_motions(self):
        with tempfile.TemporaryDirectory() as run:
            write(os.path.join(run, "summary.csv"), "marker,motion,dt\ncolor,fast,0.05\n")
            motion = os.path.join(SOURCE, "data", "motions", "slow.txt")
            result = subprocess.run([sys.executable, os.path.join(SOURCE, "tools", "report", "ff_bound.py"), "--run",
                                     run, "--out", os.path.join(run, "bound.csv"), motion],
                                    capture_output=True, text=True)
        self.assertNotEqual(result.returncode, 0)
        self.assertIn("the run's motion 'fast' is not among the MOTIONs (slow)", result.stderr)


if __name__ == "__main__":
    unittest.main()
