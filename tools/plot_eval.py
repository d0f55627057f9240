#!/usr/bin/env python3
"""Plots of one `vservo eval` run: point error and runtime per frame.

usage: plot_eval.py PER_FRAME.csv OUT_DIR TOLERANCE_PX
writes OUT_DIR/errors.png (e1..e4 per frame, log scale, tolerance line; frames without an
error value marked at the bottom) and OUT_DIR/runtime.png (detection time per frame).
"""

import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from vservo_csv import column, number, read_rows  # noqa: E402


def main():
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    rows = read_rows(sys.argv[1])
    out_dir = sys.argv[2]
    tolerance = float(sys.argv[3])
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
    fig.savefig(os.path.join(out_dir, "errors.png"), dpi=110)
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
    fig.savefig(os.path.join(out_dir, "runtime.png"), dpi=110)
    plt.close(fig)


if __name__ == "__main__":
    main()
