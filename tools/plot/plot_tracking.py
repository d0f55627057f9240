#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-or-later
"""Plots of one `vservo track` run: joints, tool pose and tracking error against time.

writes OUT_DIR/joints.png, OUT_DIR/tool_pose.png, OUT_DIR/error.png
"""

import argparse
import os

import matplotlib
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from vservo_csv import column, read_rows, save_figure  # noqa: E402


def plot_joints(rows, t, path):
    fig, ax = plt.subplots(figsize=(8, 4.5))
    for j in range(1, 8):
        ax.plot(t, column(rows, f"q{j}"), label=f"q{j}")
    ax.set_xlabel("t [s]")
    ax.set_ylabel("joint angle [rad]")
    ax.set_title("PA10 joint angles")
    ax.grid(True, alpha=0.3)
    ax.legend(ncol=7, fontsize="small", loc="upper center")
    fig.tight_layout()
    save_figure(fig, path, 110)
    plt.close(fig)


def plot_tool_pose(rows, t, path):
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
    for axis in ("x", "y", "z"):
        top.plot(t, column(rows, f"tool_{axis}"), label=axis)
    top.set_ylabel("tool position [m]")
    top.legend(ncol=3, fontsize="small")
    for angle in ("roll", "pitch", "yaw"):
        # RPY angles wrap at +-pi; unwrapped, a turn through pi reads as the smooth motion it is.
        bottom.plot(t, np.unwrap(column(rows, f"tool_{angle}")), label=angle)
    bottom.set_ylabel("tool RPY [rad], unwrapped")
    bottom.set_xlabel("t [s]")
    bottom.legend(ncol=3, fontsize="small")
    for ax in (top, bottom):
        ax.grid(True, alpha=0.3)
    top.set_title("Tool pose in world")
    fig.tight_layout()
    save_figure(fig, path, 110)
    plt.close(fig)


def plot_error(rows, t, path):
    fig, ax = plt.subplots(figsize=(8, 4))
    ax.plot(t, column(rows, "err_max_px"), label="before the move")
    ax.plot(t, column(rows, "err_after_max_px"), label="after the move")
    saturated = [ti for ti, s in zip(t, column(rows, "saturated")) if s == 1]
    if saturated:
        ax.plot(saturated, [0] * len(saturated), "|", color="red", markersize=12, label="velocity-limited step")
    ax.set_xlabel("t [s]")
    ax.set_ylabel("max tracking error [px]")
    ax.set_title("Tracking error (worst point)")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize="small")
    fig.tight_layout()
    save_figure(fig, path, 110)
    plt.close(fig)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("log", metavar="TRACK.csv", help="the CSV `vservo track` wrote")
    parser.add_argument("out_dir", metavar="OUT_DIR", help="folder for the figures")
    args = parser.parse_args()
    rows = read_rows(args.log)
    out_dir = args.out_dir
    t = column(rows, "t")
    plot_joints(rows, t, os.path.join(out_dir, "joints.png"))
    plot_tool_pose(rows, t, os.path.join(out_dir, "tool_pose.png"))
    plot_error(rows, t, os.path.join(out_dir, "error.png"))


if __name__ == "__main__":
    main()
