#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-or-later
"""Plots of one `vservo eval` run: point error and runtime per frame.

writes OUT_DIR/errors.png (e1..e4 per frame, log scale, tolerance line; frames without an
error value marked at the bottom) and OUT_DIR/runtime.png (detection time per frame).
"""

import argparse
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from vservo_csv import column, number, read_rows, save_figure  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("per_frame", metavar="PER_FRAME.csv", help="per_frame.csv of `vservo eval`")
    parser.add_argument("out_dir", metavar="OUT_DIR", help="folder for the figures")
    parser.add_argument("tolerance", type=float, metavar="TOLERANCE_PX", help="success tolerance, px")
    args = parser.parse_args()
    rows = read_rows(args.per_frame)
    out_dir = args.out_dir
    tolerance = args.tolerance
    index = list(range(len(rows)))

    fig, ax = plt.subplots(figsize=(9, 3.8))
    for k, color in zip(range(1, 5), ("tab:red", "tab:blue", "tab:green", "tab:purple")):
        ax.plot(index, column(rows, f"e{k}"), "o", markersize=3, color=color, label=f"p{k}")
    missing = [i for i, r in enumerate(rows) if r["trusted"] == "1" and r["e1"] == ""]
    floor = 1e-3
    if missing:
        ax.plot(missing, [floor] * len(missing), "x", color="black", label="trusted, not found")
    ax.axhline(tolerance, color="gray", linestyle="--", linewidth=1, label=f"tolerance {tolerance:g} px")
    ax.set_yscale("log")
    ax.set_ylim(bottom=floor * 0.8)
    ax.set_xlabel("frame (order of the detections file)")
    ax.set_ylabel("point error [px]")
    ax.set_title("Point error per frame")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8, ncol=3)
    fig.tight_layout()
    save_figure(fig, os.path.join(out_dir, "errors.png"), 110)
    plt.close(fig)

    fig, ax = plt.subplots(figsize=(9, 3.2))
    ms = [number(r["ms"]) for r in rows]
    ax.plot(index, ms, "-o", markersize=3)
    ax.set_xlabel("frame (order of the detections file)")
    ax.set_ylabel("detection time [ms]")
    ax.set_title("Runtime per frame")
    ax.set_ylim(bottom=0)
    ax.grid(True, alpha=0.3)
    fig.tight_layout()
    save_figure(fig, os.path.join(out_dir, "runtime.png"), 110)
    plt.close(fig)


if __name__ == "__main__":
    main()
