#!/usr/bin/env python3
"""Markdown table of `vservo servo` runs against the ideal loops of tools/report/ff_bound.py: one row per
marker, motion and robot, from that combination's run with the default delay compensation and
its run with --predict none (RUN_DIR/summary.csv, limits.csv, servo_points.csv).

The bound of a run is 1.25 x the ideal RMS + 0.5 px, with the marker's own servoed points:
the ideal constant-velocity predictor for a predicting run, the ideal simple loop (the camera
where the previous pose needed it) for --predict none. "rms / bound" <= 1 meets it. The last
line counts the runs within their bound with 0 lost frames and max |qd_i|/limit_i <= 1;
--check makes the script exit 1 when one is not.
"""

import argparse
import os
import sys
from collections import OrderedDict

import ff_bound
from vservo_runs import number, servo_run  # noqa: E402

HEADER = ("| marker | motion | robot | dt [s] | tau [ms] | rms [px] | ideal predictor [px] | rms / bound "
          "| rms none [px] | ideal simple [px] | none / bound | lost frames | max qd/limit |")


def find_motion(name, motion_dirs):
    for folder in motion_dirs:
        path = os.path.join(folder, name + ".txt")
        if os.path.isfile(path):
            return path
    sys.exit(f"motion '{name}': no {name}.txt in {', '.join(motion_dirs)} (pass --motions DIR)")


def bound(rms_ideal):
    return 1.25 * rms_ideal + 0.5


class Ideals:
    """The ideal RMS errors per (motion, servoed points), computed once each."""

    def __init__(self, vservo, motion_dirs):
        self.camera0 = ff_bound.start_camera_pose(vservo)
        self.motion_dirs = motion_dirs
        self.cache = {}

    def of(self, run_dir, motion):
        points_csv = os.path.join(run_dir, "servo_points.csv")
        points = tuple(ff_bound.read_points_csv(points_csv))
        key = (motion, points)
        if key not in self.cache:
            markers = ff_bound.read_motion(find_motion(motion, self.motion_dirs))
            plate = ff_bound.np.array([[x, y, 0.0, 1.0] for x, y in points]).T
            self.cache[key] = ff_bound.rms_errors(markers, self.camera0, plate)
        return self.cache[key]


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("runs", nargs="+", metavar="RUN_DIR", help="output directories of `vservo servo`")
    parser.add_argument("--motions", nargs="+", default=["../shared/data/motions", "data/motions"], metavar="DIR",
                        help="where the runs' motion files are, by name (default: ../shared/data/motions data/motions)")
    parser.add_argument("--vservo", default=os.path.join(os.path.dirname(__file__), "..", "..", "build", "src", "apps",
                                                         "vservo"),
                        metavar="EXE", help="vservo executable for the camera's start pose (default: build/)")
    parser.add_argument("--check", action="store_true", help="exit 1 unless every run meets its bound")
    args = parser.parse_args()
    ideals = Ideals(args.vservo, args.motions)

    groups = OrderedDict()
    for run_dir in sorted(args.runs):
        summary, limits = servo_run(run_dir)
        key = (summary["marker"], summary["motion"], summary["robot"])
        kind = "none" if summary["predict"] == "none" else "predicting"
        if kind in groups.setdefault(key, {}):
            sys.exit(f"{run_dir}: a second {kind} run of {key} (also {groups[key][kind][0]})")
        groups[key][kind] = (run_dir, summary, limits)

    print(HEADER)
    print("|" + "---|" * (HEADER.count("|") - 1))
    runs = passed = 0
    for (marker, motion, robot), pair in groups.items():
        if set(pair) != {"none", "predicting"}:
            sys.exit(f"{marker} on {motion} with {robot}: needs one run with --predict none and one predicting, "
                     f"has {sorted(pair)}")
        cells, lost, worst_qd = {}, 0, 0.0
        for kind, (run_dir, summary, limits) in pair.items():
            simple, ideal_cv = ideals.of(run_dir, motion)
            ideal = simple if kind == "none" else ideal_cv
            rms = number(summary["rms_err_px"])
            ratio = rms / bound(ideal)
            qd = number(limits["max_velocity_ratio"])
            ok = ratio <= 1 and summary["lost_frames"] == "0" and qd <= 1 + 1e-9
            runs += 1
            passed += ok
            cells[kind] = (rms, ideal, ratio)
            lost += int(summary["lost_frames"])
            worst_qd = max(worst_qd, qd)
        _, summary, _ = pair["predicting"]
        (rms, ideal, ratio), (rms_n, ideal_n, ratio_n) = cells["predicting"], cells["none"]
        print(f"| {marker} | {motion} | {robot} | {number(summary['dt']):.2f} | {1e3 * number(summary['tau']):.1f} "
              f"| {rms:.2f} | {ideal:.2f} | {ratio:.2f} | {rms_n:.2f} | {ideal_n:.2f} | {ratio_n:.2f} "
              f"| {lost} | {worst_qd:.3f} |")
    print(f"\n{passed} of {runs} runs within 1.25 x ideal + 0.5 px, with 0 lost frames and max qd/limit <= 1.")
    if args.check and passed != runs:
        sys.exit(f"{runs - passed} of {runs} runs miss their bound")


if __name__ == "__main__":
    main()
