#!/usr/bin/env python3
"""Splits the RMS tracking error of `vservo servo` runs into the steps where the marker's
velocity changed (a new motion segment starts: no causal predictor can know it) and the rest.

"""

import argparse
import math
import os

from vservo_csv import column, read_rows  # noqa: E402


def onset_steps(motion_path):
    poses = [list(map(float, line.split())) for line in open(motion_path) if line.strip()]
    velocity = [[b - a for a, b in zip(poses[k - 1], poses[k])] for k in range(1, len(poses))]
    # Step k's error comes from the marker's motion from pose k-1 to pose k.
    onsets = {1}
    for k in range(2, len(poses)):
        if max(abs(x - y) for x, y in zip(velocity[k - 1], velocity[k - 2])) > 1e-9:
            onsets.add(k)
    return onsets


def rms(values):
    return math.sqrt(sum(v * v for v in values) / len(values)) if values else math.nan


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("motion", metavar="MOTION_FILE", help="the motion file of the runs")
    parser.add_argument("none_run", metavar="NONE_RUN_DIR", help="`vservo servo --predict none` output")
    parser.add_argument("ff_run", metavar="FF_RUN_DIR", help="`vservo servo --predict ff` output")
    args = parser.parse_args()
    onsets = onset_steps(args.motion)
    errors = {name: column(read_rows(os.path.join(d, "steps.csv")), "err_max_px")
              for name, d in (("none", args.none_run), ("ff", args.ff_run))}
    n = len(errors["none"])
    steady = [k for k in range(n) if k not in onsets]
    onset = [k for k in range(n) if k in onsets]
    print("| steps | count | rms none [px] | rms ff [px] | none / ff |")
    print("|---|---|---|---|---|")
    for label, ks in (("all", list(range(n))), ("velocity unchanged", steady), ("segment onsets", onset)):
        a, b = rms([errors["none"][k] for k in ks]), rms([errors["ff"][k] for k in ks])
        print(f"| {label} | {len(ks)} | {a:.1f} | {b:.1f} | {a / b:.2f} |")


if __name__ == "__main__":
    main()
