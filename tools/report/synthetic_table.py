#!/usr/bin/env python3
"""Markdown table of the detectors on the synthetic sequences, from `vservo eval` summaries.

SYNTH_DIR holds one folder per sequence (<marker>_<easy|hard>/) with eval/summary.csv
(written by `make sensitivity`). One row per sequence with eval's own figures: frames,
visible (= trusted: all reference points in view), success (found, every point within
5 px), point error median / max over the visible frames found, visible=0 frames found, and
median detection time.
"""

import argparse
import os
import sys

from vservo_runs import number, read_rows


def cell(row, name, digits):
    return f"{number(row[name]):.{digits}f}" if row[name] else "—"


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("root", metavar="SYNTH_DIR", help="one folder per sequence, each with eval/summary.csv")
    root = parser.parse_args().root
    print("| sequence | frames | visible | success | point error median / max px | visible=0 found | median ms |")
    print("|---|---|---|---|---|---|---|")
    for name in sorted(os.listdir(root)):
        path = os.path.join(root, name, "eval", "summary.csv")
        if not os.path.isfile(path):
            continue
        rows = read_rows(path)
        if len(rows) != 1:
            sys.exit(f"{path}: expected one summary row (vservo eval's summary.csv), got {len(rows)}")
        s = rows[0]
        success = f"{s['success']} / {s['trusted']} = {100 * number(s['success_rate']):.0f} %"
        error = f"{cell(s, 'median_err_px', 3)} / {cell(s, 'max_err_px', 3)}" if s["median_err_px"] else "—"
        invisible = int(s["visible0_found"]) + int(s["visible0_not_found"])
        print(f"| {name} | {s['frames']} | {s['visible']} | {success} | {error} | "
              f"{s['visible0_found']} / {invisible} | {cell(s, 'median_ms', 3)} |")


if __name__ == "__main__":
    main()
