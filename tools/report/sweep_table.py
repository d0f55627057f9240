#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-or-later
"""Markdown table of max tracking error against dt from a `vservo sweep` CSV.

One row per motion and point count; columns for a few dt values, the smallest dt still
tracked, and where tracking was first lost.
"""

import argparse
from collections import defaultdict

from vservo_runs import number, read_rows

SHOWN_DT = ["1", "0.5", "0.2", "0.1", "0.05"]


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("sweep", metavar="SWEEP.csv", help="the CSV `vservo sweep` wrote")
    args = parser.parse_args()
    runs = defaultdict(dict)
    order = []
    for row in read_rows(args.sweep):
        key = (row["motion"], row["points"])
        if key not in runs:
            order.append(key)
        runs[key][row["dt"]] = row
    header = ["motion", "points"] + [f"dt={dt} s" for dt in SHOWN_DT] + ["smallest dt tracked", "lost at dt"]
    print("| " + " | ".join(header) + " |")
    print("|" + "---|" * len(header))
    for key in order:
        by_dt = runs[key]
        cells = list(key)
        for dt in SHOWN_DT:
            row = by_dt.get(dt)
            if row is None:
                cells.append("")
            elif row["tracked"] == "1":
                cells.append(f"{number(row['max_err_px']):.1f}")
            else:
                cells.append("lost")
        tracked = sorted((number(r["dt"]), number(r["max_err_px"])) for r in by_dt.values() if r["tracked"] == "1")
        lost = sorted((number(r["dt"]) for r in by_dt.values() if r["tracked"] != "1"), reverse=True)
        cells.append(f"{tracked[0][0]:g} s ({tracked[0][1]:.1f} px)" if tracked else "none")
        cells.append(f"{lost[0]:g} s" if lost else "not lost")
        print("| " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
