#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-or-later
"""Markdown table comparing the delay compensations of `vservo servo` at the same dt and tau,
per motion, with the ideal loops of tools/report/ff_bound.py (its CSV, for the same servoed points).

COMPARE_DIR holds one run directory per motion and prediction, named MOTION-PREDICTION
(e.g. fast-none, fast-ff, fast-pose), each with its summary.csv and limits.csv. "ff / ideal
predictor" is the default compensation's RMS over the ideal constant-velocity predictor's;
"none / ff" what the compensation gains over none.
"""

import argparse
import os
import sys

from vservo_runs import number, read_rows, servo_run  # noqa: E402

PREDICTIONS = ("none", "ff", "pose")


def run_summary(compare_dir, motion, predict):
    run_dir = os.path.join(compare_dir, f"{motion}-{predict}")
    summary, limits = servo_run(run_dir)
    if summary["predict"] != predict or summary["motion"] != motion:
        sys.exit(f"{run_dir}: summary.csv says motion {summary['motion']}, predict {summary['predict']}")
    return summary, limits


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("compare_dir", metavar="COMPARE_DIR", help="folder of `vservo servo` runs, one per compensation")
    parser.add_argument("bound", metavar="BOUND.csv", help="what tools/report/ff_bound.py wrote")
    args = parser.parse_args()
    compare_dir, bound_path = args.compare_dir, args.bound
    print("| motion | dt [s] | tau [ms] | rms none [px] | rms ff [px] | rms pose [px] | ideal simple [px] "
          "| ideal predictor [px] | ff / ideal predictor | none / ff | lost frames | max qd/limit |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    for bound in read_rows(bound_path):
        motion = bound["motion"]
        runs = {p: run_summary(compare_dir, motion, p) for p in PREDICTIONS}
        rms = {p: number(runs[p][0]["rms_err_px"]) for p in PREDICTIONS}
        lost = sum(int(runs[p][0]["lost_frames"]) for p in PREDICTIONS)
        ratio = max(number(runs[p][1]["max_velocity_ratio"]) for p in PREDICTIONS)
        first = runs["none"][0]
        ideal = number(bound["ideal_cv_rms_px"])
        print(f"| {motion} | {number(first['dt']):.2f} | {1e3 * number(first['tau']):.1f} "
              f"| {rms['none']:.2f} | {rms['ff']:.2f} | {rms['pose']:.2f} | {number(bound['simple_rms_px']):.2f} "
              f"| {ideal:.2f} | {rms['ff'] / ideal:.2f} | {rms['none'] / rms['ff']:.2f} | {lost} | {ratio:.3f} |")


if __name__ == "__main__":
    main()
