#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-or-later
"""Plots of one `vservo servo` run: tracking error, joints scaled to their limits and joint
velocities scaled to their limits, against time.

writes OUT_DIR/error.png, OUT_DIR/joints.png, OUT_DIR/velocities.png; a run of the free camera
(`--robot free-camera`, empty joint columns) has no joints: then only error.png
"""

import argparse
import math
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from vservo_csv import column, number, read_rows, save_figure  # noqa: E402


def plot_error(rows, t, path):
    fig, ax = plt.subplots(figsize=(8, 4.5))
    ax.plot(t, column(rows, "err_max_px"), label="true tracking error (exact projection vs target)")
    ax.plot(t, column(rows, "det_err_max_px"), label="detector error (detected vs exact)")
    lost = [ti for ti, r in zip(t, rows) if r["found"] == "0"]
    if lost:
        ax.plot(lost, [0] * len(lost), "rx", label="marker not found")
    ax.set_xlabel("t [s]")
    ax.set_ylabel("worst point [px]")
    ax.set_title("Closed-loop tracking error")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize="small")
    fig.tight_layout()
    save_figure(fig, path, 110)
    plt.close(fig)


def plot_scaled(rows, t, limits, prefix, limit_of, ylabel, title, path):
    fig, ax = plt.subplots(figsize=(8, 4.5))
    for j, limit in enumerate(limits, start=1):
        ax.plot(t, [v / limit_of(limit, v) for v in column(rows, f"{prefix}{j}")], label=f"joint {j}")
    for bound in (-1, 1):
        ax.axhline(bound, color="red", linewidth=0.8, linestyle="--")
    ax.set_ylim(-1.1, 1.1)
    ax.set_xlabel("t [s]")
    ax.set_ylabel(ylabel)
    ax.set_title(title)
    ax.grid(True, alpha=0.3)
    ax.legend(ncol=7, fontsize="small", loc="lower center")
    fig.tight_layout()
    save_figure(fig, path, 110)
    plt.close(fig)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("steps", metavar="STEPS.csv", help="steps.csv of `vservo servo`")
    parser.add_argument("limits", metavar="LIMITS.csv", help="limits.csv of the same run")
    parser.add_argument("out_dir", metavar="OUT_DIR", help="folder for the figures")
    args = parser.parse_args()
    rows = read_rows(args.steps)
    limits = read_rows(args.limits)
    out_dir = args.out_dir
    t = column(rows, "t")
    plot_error(rows, t, os.path.join(out_dir, "error.png"))
    if all(math.isnan(q) for q in column(rows, "q1")):
        return  # the free camera: no joints to plot
    # Position limits are not symmetric in general: scale each side by its own bound.
    plot_scaled(rows, t, limits, "q",
                lambda lim, v: number(lim["q_max"]) if v >= 0 else -number(lim["q_min"]),
                "q / limit", "Joint positions scaled to their limits", os.path.join(out_dir, "joints.png"))
    plot_scaled(rows, t, limits, "qd", lambda lim, v: number(lim["qd_max"]),
                "qd / limit", "Joint velocities scaled to their limits", os.path.join(out_dir, "velocities.png"))


if __name__ == "__main__":
    main()
