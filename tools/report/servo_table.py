#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-or-later
"""Markdown table of `vservo servo` runs against the ideal loops of tools/report/ff_bound.py: one row per
marker, motion and robot, from that combination's run with the default delay compensation and
its run with --predict none (RUN_DIR/summary.csv, limits.csv; the ideal loops read servo_points.csv,
steps.csv and targets.csv).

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
    """The ideal RMS errors of each run, from the geometry (servoed points, camera, start pose) of
    that run if it is the PA10's, else of its PA10 twin: the same marker, motion and prediction
    kind. A free-camera run has no joint angles to read its start from; it starts where the PA10's
    camera does at q0, which the twin's equal first-frame exact projections (targets.csv) confirm."""

    def __init__(self, vservo, motion_dirs, groups):
        self.vservo = vservo
        self.motion_dirs = motion_dirs
        self.groups = groups
        self.cache = {}

    def source(self, run_dir, summary, kind):
        if summary["robot"] == "pa10":
            return run_dir
        twin = self.groups.get((summary["marker"], summary["motion"], "pa10"), {}).get(kind)
        if twin is None:
            sys.exit(f"{run_dir}: a --robot {summary['robot']} run needs its --robot pa10 twin (same marker, motion "
                     f"and prediction kind) for the camera's start pose")
        exact = [ff_bound.read_table(os.path.join(d, "targets.csv"), ["exact_u_px", "exact_v_px"])
                 for d in (run_dir, twin[0])]
        if len(exact[0]) != len(exact[1]) or any(abs(a - b) > 1e-6 for ra, rb in zip(*exact) for a, b in zip(ra, rb)):
            sys.exit(f"{run_dir}/targets.csv: the first frame's exact projections differ from {twin[0]}'s: "
                     f"the two runs do not start from the same camera")
        return twin[0]

    def of(self, run_dir, summary, kind):
        source = self.source(run_dir, summary, kind)
        if source not in self.cache:
            motion = find_motion(summary["motion"], self.motion_dirs)
            geometry = ff_bound.run_geometry(source, motion, self.vservo)
            self.cache[source] = ff_bound.rms_errors(ff_bound.read_motion(motion), geometry)
        return self.cache[source]


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("runs", nargs="+", metavar="RUN_DIR", help="output directories of `vservo servo`")
    parser.add_argument("--motions", nargs="+", default=["../shared/data/motions", "data/motions"], metavar="DIR",
                        help="where the runs' motion files are, by name (default: ../shared/data/motions data/motions)")
    parser.add_argument("--vservo", default=os.path.join(os.path.dirname(__file__), "..", "..", "build", "src",
                                                         "apps", "vservo"),
                        metavar="EXE", help="vservo executable for the camera's start pose (default: build/)")
    parser.add_argument("--check", action="store_true", help="exit 1 unless every run meets its bound")
    args = parser.parse_args()
    groups = OrderedDict()
    for run_dir in sorted(args.runs):
        summary, limits = servo_run(run_dir)
        key = (summary["marker"], summary["motion"], summary["robot"])
        kind = "none" if summary["predict"] == "none" else "predicting"
        if kind in groups.setdefault(key, {}):
            sys.exit(f"{run_dir}: a second {kind} run of {key} (also {groups[key][kind][0]})")
        groups[key][kind] = (run_dir, summary, limits)
    ideals = Ideals(args.vservo, args.motions, groups)

    print(HEADER)
    print("|" + "---|" * (HEADER.count("|") - 1))
    runs = passed = 0
    for (marker, motion, robot), pair in groups.items():
        if set(pair) != {"none", "predicting"}:
            sys.exit(f"{marker} on {motion} with {robot}: needs one run with --predict none and one predicting, "
                     f"has {sorted(pair)}")
        cells, lost, worst_qd = {}, 0, 0.0
        for kind, (run_dir, summary, limits) in pair.items():
            simple, ideal_cv = ideals.of(run_dir, summary, kind)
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
