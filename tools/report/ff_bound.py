#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-or-later
"""What delay compensation can reach at best on a motion file: the RMS tracking error of two
ideal loops with a perfect arm (the camera lands exactly where it is sent) and perfect
knowledge of the marker's past poses.

simple:   at step k the camera sits where pose k-1 of the marker needed it (the marker seen
          one step ago, held: the lag of a loop without prediction).
ideal_cv: the camera sits where the constant-velocity extrapolation of poses k-2 and k-1
          needed it (position t_{k-1} + (t_{k-1} - t_{k-2}), rotation R_{k-1} R_{k-2}^T R_{k-1},
          as `--predict pose` extrapolates): about the best a causal predictor can do on
          piecewise constant-velocity motions, which jump to a new velocity every few poses.
ideal_ca: the constant-acceleration extrapolation of poses k-3..k-1, as `--predict adaptive`'s
          second model makes it (the marker's motion M_j = P_j P_{j-1}^-1, and
          M_k = exp(2 log M_{k-1} - log M_{k-2})): far closer on smooth motions, worse after a jump.
ideal_best: the better of the two at each step, chosen with hindsight: a lower reference for an
          adaptive predictor, which has to choose before it sees the step.

"Where pose M needs the camera" keeps the first frame's camera-to-marker pose. The error of
a step is the worst of the tracked points' distances to their first-frame pixels, as in
`vservo servo`'s err_max_px; the RMS runs over every pose (step 0 has no error), as
rms_err_px does.

The points, the camera and its start pose are those of a `vservo servo --robot pa10` run
(--run DIR), read from what it wrote: the servoed points from servo_points.csv; the start
configuration from the first row of steps.csv, whose camera pose `vservo fk` gives; the
camera's pinhole intrinsics from targets.csv, whose exact first-frame projections of those
points (with the marker at the first pose of the run's motion, which must be one of the
MOTIONs) fix the focal lengths and the principal point.

The *_after5 columns take the RMS over the steps after the first 5 only: the first steps after a
start at full speed hold an error no predictor can avoid.

usage: ff_bound.py --run DIR [--vservo EXE] --out FILE.csv MOTION [MOTION ...]
writes FILE.csv (motion,simple_rms_px,ideal_cv_rms_px,ratio,ideal_ca_rms_px,ideal_best_rms_px,
ideal_cv_rms_after5_px,ideal_ca_rms_after5_px,ideal_best_rms_after5_px) and prints it as a
Markdown table
"""

import argparse
import collections
import csv
import math
import os
import subprocess
import sys

import numpy as np

# The largest distance [px] between targets.csv's exact projections and the fitted pinhole
# camera's: the file holds ten significant digits, so a pinhole camera fits to far better.
FIT_TOLERANCE_PX = 1e-4

# A run's start camera pose (4x4, in world), pinhole (fu, fv, cu, cv) and servoed points (4 x n, plate frame).
Geometry = collections.namedtuple("Geometry", "camera0 intrinsics points")


def pose(x, y, z, roll, pitch, yaw):
    """4x4 pose with R = Rz(roll) Ry(pitch) Rx(yaw), the motion files' convention."""
    cz, sz = math.cos(roll), math.sin(roll)
    cy, sy = math.cos(pitch), math.sin(pitch)
    cx, sx = math.cos(yaw), math.sin(yaw)
    rz = np.array([[cz, -sz, 0], [sz, cz, 0], [0, 0, 1]])
    ry = np.array([[cy, 0, sy], [0, 1, 0], [-sy, 0, cy]])
    rx = np.array([[1, 0, 0], [0, cx, -sx], [0, sx, cx]])
    m = np.eye(4)
    m[:3, :3] = rz @ ry @ rx
    m[:3, 3] = (x, y, z)
    return m


def read_motion(path):
    poses = []
    with open(path) as f:
        for number, line in enumerate(f, 1):
            if not line.strip():
                continue
            cells = line.split()
            try:
                values = [float(c) for c in cells]
            except ValueError:
                values = []
            if len(values) != 6 or not all(math.isfinite(v) for v in values):
                sys.exit(f"{path}:{number}: expected 6 numbers 'X Y Z Roll Pitch Yaw', got '{line.strip()}'")
            poses.append(pose(*values))
    if len(poses) < 2:
        sys.exit(f"{path}: needs at least 2 poses, has {len(poses)}")
    return poses


def motion_name(path):
    """The name `vservo servo` gives a motion file in summary.csv: its file name without .txt."""
    return os.path.splitext(os.path.basename(path))[0]


def read_table(path, columns):
    """The cells of `columns` in each row of a CSV file the run wrote, as floats; exits naming file:line."""
    try:
        with open(path, newline="") as f:
            rows = list(csv.DictReader(f))
    except OSError as error:
        sys.exit(f"{path}: cannot read it: {error.strerror}")
    if not rows:
        sys.exit(f"{path}: no rows (a header only)")
    values = []
    for number, row in enumerate(rows, 2):
        try:
            cells = [float(row[c]) for c in columns]
        except (KeyError, TypeError, ValueError):
            sys.exit(f"{path}:{number}: expected numbers in columns {', '.join(columns)}, got {row}")
        if not all(math.isfinite(v) for v in cells):
            sys.exit(f"{path}:{number}: {', '.join(columns)} must be finite, got {cells}")
        values.append(cells)
    return values


def read_summary(run_dir):
    """The run's one-row summary.csv, as a dict."""
    path = os.path.join(run_dir, "summary.csv")
    try:
        with open(path, newline="") as f:
            return next(csv.DictReader(f))
    except OSError as error:
        sys.exit(f"{path}: cannot read it: {error.strerror}")
    except StopIteration:
        sys.exit(f"{path}: no rows (a header only)")


def camera_pose(vservo, q):
    """The camera's pose in world at the joint angles q, from `vservo fk` (which reads plain decimals only)."""
    arguments = [np.format_float_positional(v, trim="-") for v in q]
    try:
        text = subprocess.run([vservo, "fk", *arguments], check=True, capture_output=True, text=True).stdout
    except (OSError, subprocess.CalledProcessError) as error:
        sys.exit(f"cannot get the camera's pose from '{vservo} fk': {error}; pass --vservo EXE")
    return pose(*[float(v) for v in text.split()])


def start_configuration(run_dir):
    """q1..q7 of the first row of the run's steps.csv (empty for a --robot free-camera run)."""
    path = os.path.join(run_dir, "steps.csv")
    try:
        with open(path, newline="") as f:
            first = next(csv.DictReader(f))
    except OSError as error:
        sys.exit(f"{path}: cannot read it: {error.strerror}")
    except StopIteration:
        sys.exit(f"{path}: no rows (a header only)")
    cells = [first.get(f"q{j}") for j in range(1, 8)]
    if any(c in (None, "") for c in cells):
        sys.exit(f"{path}:2: no joint angles q1..q7 (a --robot free-camera run?): give a --robot pa10 run, "
                 f"whose start configuration fixes the camera's start pose")
    try:
        return [float(c) for c in cells]
    except ValueError:
        sys.exit(f"{path}:2: q1..q7 are not numbers: {cells}")


def fit_pinhole(run_dir, camera0, marker0, points):
    """(fu, fv, cu, cv) that project `points` from camera0, the marker at marker0, to the exact
    first-frame pixels of the run's targets.csv; exits when no pinhole camera does."""
    path = os.path.join(run_dir, "targets.csv")
    exact = read_table(path, ["exact_u_px", "exact_v_px"])
    exact = np.array(exact).T
    if exact.shape[1] != points.shape[1]:
        sys.exit(f"{path}: {exact.shape[1]} targets for {points.shape[1]} servoed points in servo_points.csv")
    if exact.shape[1] < 3:
        sys.exit(f"{path}: {exact.shape[1]} point(s) cannot fix the camera's four intrinsics with a check; "
                 f"give a run with --points 3 or 4")
    p = np.linalg.inv(camera0) @ marker0 @ points
    intrinsics = []
    for axis in (0, 1):
        design = np.stack([p[axis] / p[2], np.ones(p.shape[1])], axis=1)
        (focal, principal), *_ = np.linalg.lstsq(design, exact[axis], rcond=None)
        intrinsics.append((focal, principal))
    (fu, cu), (fv, cv) = intrinsics
    worst = np.max(np.abs(project_with((fu, fv, cu, cv), camera0, marker0, points) - exact))
    if worst > FIT_TOLERANCE_PX:
        sys.exit(f"{path}: no pinhole camera without distortion projects the servoed points to these targets "
                 f"(off by {worst:.3g} px)")
    return fu, fv, cu, cv


def run_geometry(run_dir, motion_path, vservo):
    """The Geometry of a `vservo servo --robot pa10` run whose motion file is motion_path."""
    plate = read_table(os.path.join(run_dir, "servo_points.csv"), ["x_m", "y_m"])
    points = np.array([[x, y, 0.0, 1.0] for x, y in plate]).T
    camera0 = camera_pose(vservo, start_configuration(run_dir))
    intrinsics = fit_pinhole(run_dir, camera0, read_motion(motion_path)[0], points)
    return Geometry(camera0, intrinsics, points)


def extrapolate(previous, current):
    """The pose one step on at constant velocity (`--predict pose`, src/control/TargetPrediction.h)."""
    m = np.eye(4)
    m[:3, :3] = current[:3, :3] @ previous[:3, :3].T @ current[:3, :3]
    m[:3, 3] = 2 * current[:3, 3] - previous[:3, 3]
    return m


def skew(v):
    return np.array([[0, -v[2], v[1]], [v[2], 0, -v[0]], [-v[1], v[0], 0]])


def se3_log(m):
    """The twist (v, w) whose exponential is the 4x4 rigid motion m."""
    r, t = m[:3, :3], m[:3, 3]
    angle = math.acos(max(-1.0, min(1.0, (np.trace(r) - 1) / 2)))
    if angle < 1e-9:
        return np.concatenate([t, np.zeros(3)])
    w_hat = angle / (2 * math.sin(angle)) * (r - r.T)
    v_inv = np.eye(3) - 0.5 * w_hat + (1 / angle ** 2) * (1 - angle * math.sin(angle) / (2 * (1 - math.cos(angle)))) \
        * (w_hat @ w_hat)
    return np.concatenate([v_inv @ t, [w_hat[2, 1], w_hat[0, 2], w_hat[1, 0]]])


def se3_exp(twist):
    v, w = twist[:3], twist[3:]
    angle = np.linalg.norm(w)
    w_hat = skew(w)
    if angle < 1e-9:
        r, v_mat = np.eye(3) + w_hat, np.eye(3)
    else:
        a, b = math.sin(angle) / angle, (1 - math.cos(angle)) / angle ** 2
        r = np.eye(3) + a * w_hat + b * (w_hat @ w_hat)
        v_mat = np.eye(3) + b * w_hat + (angle - math.sin(angle)) / angle ** 3 * (w_hat @ w_hat)
    m = np.eye(4)
    m[:3, :3], m[:3, 3] = r, v_mat @ v
    return m


def extrapolate_acceleration(before, previous, current):
    """The pose one step on at constant acceleration of the marker's motion (the twist of each
    step changes by its last change), as `--predict adaptive`'s second model."""
    last = current @ np.linalg.inv(previous)
    earlier = previous @ np.linalg.inv(before)
    return se3_exp(2 * se3_log(last) - se3_log(earlier)) @ current


def project_with(intrinsics, world_T_camera, world_T_marker, points):
    """Pixels of the plate points (rows of a 4 x n homogeneous array) seen from the camera."""
    fu, fv, cu, cv = intrinsics
    p = np.linalg.inv(world_T_camera) @ world_T_marker @ points
    return np.stack([fu * p[0] / p[2] + cu, fv * p[1] / p[2] + cv])


def step_errors(markers, geometry):
    """The error of every step (step 0: none) of the simple, ideal constant-velocity and ideal
    constant-acceleration loops."""
    camera0, intrinsics, points = geometry
    marker_T_camera = np.linalg.inv(np.linalg.inv(camera0) @ markers[0])
    targets = project_with(intrinsics, camera0, markers[0], points)

    def error(camera_for, k):
        seen = project_with(intrinsics, camera_for @ marker_T_camera, markers[k], points)
        return np.max(np.linalg.norm(seen - targets, axis=0))

    simple, ideal, acceleration = [0.0], [0.0], [0.0]
    for k in range(1, len(markers)):
        simple.append(error(markers[k - 1], k))
        predicted = extrapolate(markers[k - 2], markers[k - 1]) if k >= 2 else markers[k - 1]
        ideal.append(error(predicted, k))
        if k >= 3:
            predicted = extrapolate_acceleration(markers[k - 3], markers[k - 2], markers[k - 1])
        acceleration.append(error(predicted, k))
    return simple, ideal, acceleration


def rms(errors, skip=0):
    kept = errors[skip:]
    return math.sqrt(sum(x * x for x in kept) / len(kept))


def rms_errors(markers, geometry):
    simple, ideal, _ = step_errors(markers, geometry)
    return rms(simple), rms(ideal)


def predictor_bounds(markers, geometry, skip=5):
    """RMS of every ideal loop, over the whole run and over the steps after the first `skip`."""
    simple, cv, ca = step_errors(markers, geometry)
    best = [min(a, b) for a, b in zip(cv, ca)]
    return {"simple": rms(simple), "cv": rms(cv), "ca": rms(ca), "best": rms(best),
            "cv_after": rms(cv, skip), "ca_after": rms(ca, skip), "best_after": rms(best, skip)}


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("motions", nargs="+", metavar="MOTION", help="motion files, one 'X Y Z Roll Pitch Yaw' per line")
    parser.add_argument("--run", required=True, metavar="DIR",
                        help="a `vservo servo --robot pa10` output directory: its points, camera and start pose")
    parser.add_argument("--out", required=True, metavar="FILE.csv", help="CSV to write")
    parser.add_argument("--vservo", default=os.path.join(os.path.dirname(__file__), "..", "..", "build", "src",
                                                         "apps", "vservo"),
                        metavar="EXE", help="vservo executable for the camera's start pose (default: build/)")
    args = parser.parse_args()
    run_motion = read_summary(args.run).get("motion")
    by_name = {motion_name(path): path for path in args.motions}
    if run_motion not in by_name:
        sys.exit(f"{os.path.join(args.run, 'summary.csv')}: the run's motion '{run_motion}' is not among the "
                 f"MOTIONs ({', '.join(by_name)}): give its motion file too")
    geometry = run_geometry(args.run, by_name[run_motion], args.vservo)

    rows = [(motion_name(path), predictor_bounds(read_motion(path), geometry)) for path in args.motions]
    with open(args.out, "w", newline="") as f:
        writer = csv.writer(f)
        writer.writerow(["motion", "simple_rms_px", "ideal_cv_rms_px", "ratio", "ideal_ca_rms_px", "ideal_best_rms_px",
                         "ideal_cv_rms_after5_px", "ideal_ca_rms_after5_px", "ideal_best_rms_after5_px"])
        for name, b in rows:
            writer.writerow([name] + [f"{x:.3f}" for x in (b["simple"], b["cv"], b["simple"] / b["cv"], b["ca"], b["best"],
                                                            b["cv_after"], b["ca_after"], b["best_after"])])
    print("| motion | simple rms [px] | ideal constant-velocity rms [px] | simple / ideal | ideal constant-acceleration "
          "[px] | ideal best of both [px] | after step 5: cv / ca / best [px] |")
    print("|---|---|---|---|---|---|---|")
    for name, b in rows:
        print(f"| {name} | {b['simple']:.1f} | {b['cv']:.1f} | {b['simple'] / b['cv']:.2f} | {b['ca']:.1f} | "
              f"{b['best']:.1f} | {b['cv_after']:.2f} / {b['ca_after']:.2f} / {b['best_after']:.2f} |")


if __name__ == "__main__":
    main()
