#!/usr/bin/env python3
"""What delay compensation can reach at best on a motion file: the RMS tracking error of two
ideal loops with a perfect arm (the camera lands exactly where it is sent) and perfect
knowledge of the marker's past poses.

simple:   at step k the camera sits where pose k-1 of the marker needed it (the marker seen
          one step ago, held: the lag of a loop without prediction).
ideal_cv: the camera sits where the constant-velocity extrapolation of poses k-2 and k-1
          needed it (position t_{k-1} + (t_{k-1} - t_{k-2}), rotation R_{k-1} R_{k-2}^T R_{k-1},
          as `--predict pose` extrapolates): about the best a causal predictor can do on
          piecewise constant-velocity motions, which jump to a new velocity every few poses.

"Where pose M needs the camera" keeps the first frame's camera-to-marker pose. The error of
a step is the worst of the tracked points' distances to their first-frame pixels, as in
`vservo servo`'s err_max_px; the RMS runs over every pose (step 0 has no error), as
rms_err_px does. The camera's start pose is the arm's forward kinematics at q0 (`vservo fk`).

The tracked points are --point X Y (repeated), or the servo_points.csv that `vservo servo`
writes into its output directory (--points-csv), so the bound is computed for the points that
run servoed; the default is the colour marker's p1..p4 (`vservo servo`'s default --points 4).

usage: ff_bound.py [--vservo EXE] [--point X Y]... [--points-csv FILE] --out FILE.csv MOTION [MOTION ...]
writes FILE.csv (motion,simple_rms_px,ideal_cv_rms_px,ratio) and prints it as a Markdown table
"""

import argparse
import csv
import math
import os
import subprocess
import sys

import numpy as np

FOCAL_PX = 823.0
PRINCIPAL_PX = (512.0, 384.0)
START_Q = ["0", "-0.65", "0", "1.80", "0", "0.42", "0"]
# The colour marker's p1..p4 (the points `vservo servo` servoes by default) in the plate frame,
# metres: artwork pixel (x, y) of the 250 px artwork at 1 mm per pixel maps to
# ((x + 0.5 - 125) mm, -(y + 0.5 - 125) mm) (src/sim/PlateGeometry.cpp).
COLOR_POINTS = [(-0.0545, 0.053), (0.051, 0.053), (0.051, -0.0525), (-0.0545, -0.0525)]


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


def read_points_csv(path):
    """The (x, y) plate-frame points of a servo_points.csv (point,x_m,y_m,z_m)."""
    try:
        with open(path, newline="") as f:
            rows = list(csv.DictReader(f))
    except OSError as error:
        sys.exit(f"{path}: cannot read the servoed points: {error.strerror}")
    points = []
    for number, row in enumerate(rows, 2):
        try:
            x, y = float(row["x_m"]), float(row["y_m"])
        except (KeyError, TypeError, ValueError):
            sys.exit(f"{path}:{number}: expected numbers in columns x_m and y_m, got {row}")
        if not (math.isfinite(x) and math.isfinite(y)):
            sys.exit(f"{path}:{number}: x_m and y_m must be finite, got {x}, {y}")
        points.append((x, y))
    if not points:
        sys.exit(f"{path}: no servoed points (a header only)")
    return points


def start_camera_pose(vservo):
    try:
        text = subprocess.run([vservo, "fk", *START_Q], check=True, capture_output=True, text=True).stdout
    except (OSError, subprocess.CalledProcessError) as error:
        sys.exit(f"cannot get the camera's start pose from '{vservo} fk': {error}; pass --vservo EXE")
    return pose(*[float(v) for v in text.split()])


def extrapolate(previous, current):
    """The pose one step on at constant velocity (`--predict pose`, src/control/TargetPrediction.h)."""
    m = np.eye(4)
    m[:3, :3] = current[:3, :3] @ previous[:3, :3].T @ current[:3, :3]
    m[:3, 3] = 2 * current[:3, 3] - previous[:3, 3]
    return m


def project(world_T_camera, world_T_marker, points):
    """Pixels of the plate points (rows of a 4 x n homogeneous array) seen from the camera."""
    p = np.linalg.inv(world_T_camera) @ world_T_marker @ points
    return np.stack([FOCAL_PX * p[0] / p[2] + PRINCIPAL_PX[0], FOCAL_PX * p[1] / p[2] + PRINCIPAL_PX[1]])


def rms_errors(markers, camera0, points):
    marker_T_camera = np.linalg.inv(np.linalg.inv(camera0) @ markers[0])
    targets = project(camera0, markers[0], points)

    def error(camera_for, k):
        return np.max(np.linalg.norm(project(camera_for @ marker_T_camera, markers[k], points) - targets, axis=0))

    simple, ideal = [0.0], [0.0]
    for k in range(1, len(markers)):
        simple.append(error(markers[k - 1], k))
        predicted = extrapolate(markers[k - 2], markers[k - 1]) if k >= 2 else markers[k - 1]
        ideal.append(error(predicted, k))
    rms = lambda e: math.sqrt(sum(x * x for x in e) / len(e))  # noqa: E731
    return rms(simple), rms(ideal)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("motions", nargs="+", metavar="MOTION", help="motion files, one 'X Y Z Roll Pitch Yaw' per line")
    parser.add_argument("--out", required=True, metavar="FILE.csv", help="CSV to write")
    parser.add_argument("--vservo", default=os.path.join(os.path.dirname(__file__), "..", "..", "build", "src", "apps",
                                                         "vservo"),
                        metavar="EXE", help="vservo executable for the camera's start pose (default: build/)")
    parser.add_argument("--point", nargs=2, type=float, action="append", metavar=("X", "Y"),
                        help="tracked point in the plate frame, metres (repeat; default: the colour marker's "
                             "p1..p4)")
    parser.add_argument("--points-csv", metavar="FILE", help="the servo_points.csv of a `vservo servo` run")
    args = parser.parse_args()
    if args.point and args.points_csv:
        parser.error("give the tracked points by --point or by --points-csv, not both")
    plate_points = read_points_csv(args.points_csv) if args.points_csv else (args.point or COLOR_POINTS)
    points = np.array([[x, y, 0.0, 1.0] for x, y in plate_points]).T
    camera0 = start_camera_pose(args.vservo)

    rows = []
    for path in args.motions:
        simple, ideal = rms_errors(read_motion(path), camera0, points)
        rows.append((os.path.splitext(os.path.basename(path))[0], simple, ideal, simple / ideal))
    with open(args.out, "w", newline="") as f:
        writer = csv.writer(f)
        writer.writerow(["motion", "simple_rms_px", "ideal_cv_rms_px", "ratio"])
        for name, simple, ideal, ratio in rows:
            writer.writerow([name, f"{simple:.3f}", f"{ideal:.3f}", f"{ratio:.3f}"])
    print("| motion | simple rms [px] | ideal constant-velocity rms [px] | simple / ideal |")
    print("|---|---|---|---|")
    for name, simple, ideal, ratio in rows:
        print(f"| {name} | {simple:.1f} | {ideal:.1f} | {ratio:.2f} |")


if __name__ == "__main__":
    main()
