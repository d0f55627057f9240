#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-or-later
"""One CSV of several `vservo servo` runs: each run directory's summary.csv and limits.csv.

Columns: run,marker,motion,dt,tau,predict,points,max_err_px,rms_err_px,lost_frames,tracked,
joint_limit_avoidance,min_joint_margin,min_margin_joint,max_velocity_ratio,mean_detect_ms,
max_det_err_px (the detector's largest point error over the run's steps.csv, frames found).
With --compare, also OUT-with-"_compare" (e.g. runs_compare.csv): for every marker, motion, dt
and tau run with --predict none and with another prediction, one row per prediction
(marker,motion,dt,tau,points,predict,rms_none_px,rms_px,ratio,max_velocity_ratio): the two RMS
errors, their ratio none/prediction and the larger velocity ratio of the two runs.
"""

import argparse
import csv
import os
import sys

from vservo_runs import number, read_rows, servo_run

SUMMARY = ["marker", "motion", "dt", "tau", "predict", "points", "max_err_px", "rms_err_px", "lost_frames", "tracked"]
LIMITS = ["joint_limit_avoidance", "min_joint_margin", "min_margin_joint", "max_velocity_ratio", "mean_detect_ms"]


def run_row(run_dir):
    summary, limits = servo_run(run_dir)
    row = {"run": os.path.basename(os.path.normpath(run_dir))}
    row.update({k: summary[k] for k in SUMMARY})
    row.update({k: limits[k] for k in LIMITS})
    detector_errors = [number(r["det_err_max_px"]) for r in read_rows(os.path.join(run_dir, "steps.csv"))
                       if r["found"] == "1"]
    row["max_det_err_px"] = f"{max(detector_errors):.4f}" if detector_errors else ""
    return row


def comparisons(rows):
    by_key = {}
    for row in rows:
        by_key.setdefault((row["marker"], row["motion"], row["dt"], row["tau"], row["points"]), {})[row["predict"]] = row
    for (marker, motion, dt, tau, points), runs in by_key.items():
        if "none" not in runs:
            continue
        none = number(runs["none"]["rms_err_px"])
        for predict, run in sorted(runs.items()):
            if predict == "none":
                continue
            rms = number(run["rms_err_px"])
            yield {"marker": marker, "motion": motion, "dt": dt, "tau": tau, "points": points, "predict": predict,
                   "rms_none_px": f"{none:.4f}", "rms_px": f"{rms:.4f}", "ratio": f"{none / rms:.4f}",
                   "max_velocity_ratio": f"{max(number(runs['none']['max_velocity_ratio']), number(run['max_velocity_ratio'])):.4f}"}


def write(path, rows, fields):
    with open(path, "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=fields)
        writer.writeheader()
        writer.writerows(rows)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--compare", action="store_true", help="also write the none/prediction comparison")
    parser.add_argument("out", metavar="OUT.csv", help="CSV to write")
    parser.add_argument("run_dirs", nargs="+", metavar="RUN_DIR", help="output directories of `vservo servo`")
    args = parser.parse_args()
    compare, out = args.compare, args.out
    rows = [run_row(d) for d in args.run_dirs]
    write(out, rows, ["run"] + SUMMARY + LIMITS + ["max_det_err_px"])
    if compare:
        pairs = list(comparisons(rows))
        if not pairs:
            sys.exit("collect_runs: --compare found no --predict none run with a predicted twin (same marker, motion, "
                     "dt and tau)")
        write(os.path.splitext(out)[0] + "_compare.csv", pairs, list(pairs[0]))


if __name__ == "__main__":
    main()
