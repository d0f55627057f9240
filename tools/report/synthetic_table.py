#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-or-later
"""Markdown table of the detectors on the synthetic sequences, from `vservo eval` summaries.

SYNTH_DIR holds one folder per sequence (<marker>_<easy|hard>/, <marker>_<condition>/) with
eval/summary.csv (written by `make sensitivity`). One row per sequence with eval's own
figures: frames, visible (= trusted: all reference points in view), success (found, every
point within 5 px), point error median / max over the visible frames found, visible=0 frames
found, and median detection time; and, from eval/per_frame.csv and frames/conditions.csv, the
frames with at least half of the plate in view (plate_in_view >= 0.5) found with every point,
those outside the image included, within 3 px.
"""

import argparse
import os
import sys

from vservo_runs import number, read_rows


def cell(row, name, digits):
    return f"{number(row[name]):.{digits}f}" if row[name] else "—"


def half_in_view_cell(sequence_dir):
    """'found within 3 px / frames with half the plate in view', or '—' without the files."""
    per_frame = os.path.join(sequence_dir, "eval", "per_frame.csv")
    conditions = os.path.join(sequence_dir, "frames", "conditions.csv")
    if not (os.path.isfile(per_frame) and os.path.isfile(conditions)):
        return "—"
    in_view = {r["frame"]: r.get("plate_in_view") for r in read_rows(conditions)}
    if any(v in (None, "") for v in in_view.values()):
        return "—"
    frames = [r for r in read_rows(per_frame) if number(in_view.get(r["frame"], "0")) >= 0.5]
    within = sum(1 for r in frames if r["max_error"] and number(r["max_error"]) <= 3.0)
    return f"{within} / {len(frames)} = {100 * within / len(frames):.0f} %" if frames else "—"


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("root", metavar="SYNTH_DIR", help="one folder per sequence, each with eval/summary.csv")
    root = parser.parse_args().root
    print("| sequence | frames | visible | success | point error median / max px | visible=0 found | "
          "half in view, all within 3 px | median ms |")
    print("|---|---|---|---|---|---|---|---|")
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
              f"{s['visible0_found']} / {invisible} | {half_in_view_cell(os.path.join(root, name))} | "
              f"{cell(s, 'median_ms', 3)} |")


if __name__ == "__main__":
    main()
