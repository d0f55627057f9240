#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-or-later
"""One Markdown row per marker for README: real frames, hard synthetic sequence, closed loop.

Reads what `make bench` and `make servo-matrix` wrote:
  DETECTION_CSV   vservo_bench --real ... --csv DIR: DIR/detection.csv (the plain detectors'
                  rows, variant empty); a marker without rows there has no real sequence
  SYNTH_DIR       <marker>_hard/eval/summary.csv of `vservo eval` (make sensitivity)
  SERVO_DIR       <marker>-fast-pa10-default/summary.csv of `vservo servo` (make servo-matrix)
Real frames: found within 5 px over the trusted frames of all the marker's sequences, the
range of the sequences' median point errors / the largest error, the range of their median
times. Closed loop: RMS error of the PA10 on the project's fast motion with the defaults.
"""

import argparse
import os
import sys

from vservo_runs import number, read_rows

# The marker's name on the command line, what it is, and its page (relative to README.md).
MARKERS = [
    ("color", "colour discs", "docs/color_marker.md"),
    ("thinline", "thin-line grid", "docs/line_markers.md"),
    ("thickline", "thick-line grid", "docs/line_markers.md"),
    ("texture", "textured picture", "docs/texture_marker.md"),
    ("apriltag", "AprilTag 36h11", "docs/apriltag.md"),
]


def one_row(path):
    if not os.path.isfile(path):
        sys.exit(f"marker_table: {path}: no such file (run the make target that writes it)")
    rows = read_rows(path)
    if len(rows) != 1:
        sys.exit(f"marker_table: {path}: expected one summary row, got {len(rows)}")
    return rows[0]


def span(values, digits):
    low, high = min(values), max(values)
    return f"{low:.{digits}f}" if f"{low:.{digits}f}" == f"{high:.{digits}f}" else f"{low:.{digits}f}–{high:.{digits}f}"


def real_cells(rows):
    """found / trusted, error median range / max, median ms range over the marker's sequences."""
    if not rows:
        return ["no real sequence", "—", "—"]
    found = sum(int(r["success"]) for r in rows)
    trusted = sum(int(r["trusted"]) for r in rows)
    measured = [r for r in rows if r["median_err_px"]]
    error = "—"
    if measured:
        error = f"{span([number(r['median_err_px']) for r in measured], 3)} / " \
                f"{max(number(r['max_err_px']) for r in measured):.3f}"
    return [f"{found} / {trusted} ({len(rows)} sequences)", error, span([number(r["median_ms"]) for r in rows], 2)]


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("detection", metavar="DETECTION_CSV", help="vservo_bench --csv DIR's DIR/detection.csv")
    parser.add_argument("synth", metavar="SYNTH_DIR", help="one folder per synthetic sequence, with eval/summary.csv")
    parser.add_argument("servo", metavar="SERVO_DIR", help="one folder per vservo servo run of make servo-matrix")
    args = parser.parse_args()
    if not os.path.isfile(args.detection):
        sys.exit(f"marker_table: {args.detection}: no such file (make bench writes it)")
    detection = [r for r in read_rows(args.detection) if r["variant"] == ""]
    print("| marker | real frames found | point error median / max [px] | median [ms] "
          "| hard synthetic found | closed-loop RMS [px] | details |")
    print("|---|---|---|---|---|---|---|")
    for name, what, page in MARKERS:
        real = real_cells([r for r in detection if r["detector"] == name])
        synth = one_row(os.path.join(args.synth, f"{name}_hard", "eval", "summary.csv"))
        servo = one_row(os.path.join(args.servo, f"{name}-fast-pa10-default", "summary.csv"))
        cells = [f"`{name}` ({what})", *real, f"{synth['success']} / {synth['trusted']}",
                 f"{number(servo['rms_err_px']):.2f}", f"[{os.path.basename(page)}]({page})"]
        print("| " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
