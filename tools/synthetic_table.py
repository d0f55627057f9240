#!/usr/bin/env python3
"""Markdown table of the detectors on the synthetic sequences, from `vservo eval` summaries.

usage: synthetic_table.py SYNTH_DIR
SYNTH_DIR holds one folder per sequence (<marker>_<easy|hard>/) with eval/summary.txt
(written by `make sensitivity`). One row per sequence with eval's own figures: frames,
visible (= trusted: all reference points in view), success (found, every point within
5 px), point error median / max over the visible frames found, visible=0 frames found, and
median detection time.
"""

import os
import re
import sys

FIELDS = {
    "frames": r"frames in both:\s+(\d+)",
    "visible": r"visible:\s+(\d+)",
    "success": r"success:\s+(\d+ / \d+) trusted = ([\d.]+) %",
    "error": r"point error px:\s+median ([\d.]+)\s+p95 [\d.]+\s+max ([\d.]+)",
    "invisible": r"visible=0 frames:\s+(\d+) found, (\d+) not found",
    "ms": r"runtime ms:.*median ([\d.]+)",
}


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    root = sys.argv[1]
    print("| sequence | frames | visible | success | point error median / max px | visible=0 found | median ms |")
    print("|---|---|---|---|---|---|---|")
    for name in sorted(os.listdir(root)):
        path = os.path.join(root, name, "eval", "summary.txt")
        if not os.path.isfile(path):
            continue
        with open(path) as f:
            text = f.read()
        found = {key: re.search(pattern, text) for key, pattern in FIELDS.items()}
        missing = [key for key in ("frames", "visible", "success", "invisible") if not found[key]]
        if missing:
            sys.exit(f"{path}: no {', '.join(missing)} line; expected the output of vservo eval")
        success = f"{found['success'].group(1)} = {float(found['success'].group(2)):.0f} %"
        error = f"{found['error'].group(1)} / {found['error'].group(2)}" if found["error"] else "—"
        found_invisible, not_found_invisible = (int(g) for g in found["invisible"].groups())
        ms = found["ms"].group(1) if found["ms"] else "—"
        print(f"| {name} | {found['frames'].group(1)} | {found['visible'].group(1)} | {success} | {error} | "
              f"{found_invisible} / {found_invisible + not_found_invisible} | {ms} |")


if __name__ == "__main__":
    main()
