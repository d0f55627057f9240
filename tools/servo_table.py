#!/usr/bin/env python3
"""Markdown table of `vservo servo` runs: one row per run directory (its summary.csv and limits.csv).

"""

import argparse

from vservo_csv import number, servo_run  # noqa: E402

HEADER = ("| marker | motion | dt [s] | tau [ms] | predict | points | max err [px] | rms err [px] | lost frames "
          "| tracked | max qd/limit | min joint margin | joint-limit avoidance |")


def row(run_dir):
    summary, limits = servo_run(run_dir)
    return (f"| {summary['marker']} | {summary['motion']} | {number(summary['dt']):.2f} "
            f"| {1e3 * number(summary['tau']):.1f} | {summary['predict']} | {summary['points']} "
            f"| {number(summary['max_err_px']):.1f} | {number(summary['rms_err_px']):.1f} | {summary['lost_frames']} "
            f"| {'yes' if summary['tracked'] == '1' else 'no'} | {number(limits['max_velocity_ratio']):.3f} "
            f"| {100 * number(limits['min_joint_margin']):.1f} % (joint {limits['min_margin_joint']}) "
            f"| {limits['joint_limit_avoidance']} |")


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("runs", nargs="+", metavar="RUN_DIR", help="output directories of `vservo servo`")
    args = parser.parse_args()
    print(HEADER)
    print("|" + "---|" * (HEADER.count("|") - 1))
    for run_dir in args.runs:
        print(row(run_dir))


if __name__ == "__main__":
    main()
