#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-or-later
"""One figure of the per-frame point errors of every evaluated sequence.

DETECTION_DIR holds one folder per sequence with its per_frame.csv (as vservo eval and
vservo_bench --csv write it). One panel per sequence: the largest point error of each trusted
frame found (log scale), trusted frames not found marked at the bottom in red, untrusted
frames left out.
"""

import argparse
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from vservo_runs import number, read_rows, save_figure  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("root", metavar="EVAL_ROOT", help="folder of evaluated sequences")
    parser.add_argument("out", metavar="OUT.png", help="figure to write")
    args = parser.parse_args()
    root, out = args.root, args.out
    names = sorted(n for n in os.listdir(root) if os.path.isfile(os.path.join(root, n, "per_frame.csv")))
    if not names:
        sys.exit(f"plot_frame_errors: no <sequence>/per_frame.csv in {root}")
    columns = 2
    rows_of_panels = math.ceil(len(names) / columns)
    fig, axes = plt.subplots(rows_of_panels, columns, figsize=(11, 2.3 * rows_of_panels), sharey=True, squeeze=False)
    for ax, name in zip(axes.flat, names):
        frames = [r for r in read_rows(os.path.join(root, name, "per_frame.csv")) if r["trusted"] == "1"]
        found = [(i, number(r["max_error"])) for i, r in enumerate(frames) if r["max_error"]]
        missed = [i for i, r in enumerate(frames) if not r["max_error"]]
        ax.semilogy([i for i, _ in found], [e for _, e in found], "o", markersize=3, color="tab:blue")
        ax.plot(missed, [0.011] * len(missed), "x", color="tab:red", label="not found" if missed else None)
        ax.set_title(f"{name}: {len(found)}/{len(frames)} trusted frames found", fontsize=9)
        ax.set_ylim(0.01, 10)
        ax.grid(True, which="both", alpha=0.3)
        if missed:
            ax.legend(fontsize=7, loc="upper right")
    for ax in axes.flat[len(names):]:
        ax.axis("off")
    for ax in axes[:, 0]:
        ax.set_ylabel("max point error [px]", fontsize=8)
    for ax in axes[-1, :]:
        ax.set_xlabel("trusted frame (sequence order)", fontsize=8)
    fig.tight_layout()
    save_figure(fig, out, 110)


if __name__ == "__main__":
    main()
