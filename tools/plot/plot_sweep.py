#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-or-later
"""Maximum tracking error against the time step dt, one curve per motion and point count.

Lost runs (a point left the image) are drawn as crosses at the top of the plot.
"""

import argparse
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from vservo_csv import number, read_rows, save_figure  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("sweep", metavar="SWEEP.csv", help="the CSV `vservo sweep` wrote")
    parser.add_argument("out", metavar="OUT.png", help="figure to write")
    args = parser.parse_args()
    curves = defaultdict(list)
    for row in read_rows(args.sweep):
        curves[(row["motion"], row["points"])].append(
            (number(row["dt"]), number(row["max_err_px"]), row["tracked"] == "1"))
    motions = sorted({motion for motion, _ in curves})
    columns = min(3, len(motions))
    rows = (len(motions) + columns - 1) // columns
    fig, axes = plt.subplots(rows, columns, figsize=(4.2 * columns, 3.4 * rows), sharex=True, sharey=True,
                             squeeze=False)
    for ax, motion in zip(axes.flat, motions):
        for points, color in (("1", "tab:blue"), ("2", "tab:green"), ("3", "tab:orange")):
            values = sorted(curves.get((motion, points), []))
            if not values:
                continue
            tracked = [(dt, e) for dt, e, ok in values if ok]
            ax.plot([v[0] for v in tracked], [v[1] for v in tracked], "-o", markersize=3, color=color,
                    label=f"{points} point{'s' if points != '1' else ''}")
            lost = [dt for dt, _, ok in values if not ok]
            if lost:
                ax.plot(lost, [0.97] * len(lost), "x", color=color, markersize=8,
                        transform=ax.get_xaxis_transform(), label=f"{points} pt: lost")
        ax.set_title(motion, fontsize="medium")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize="x-small")
    for ax in axes.flat[len(motions):]:
        ax.set_visible(False)
    for ax in axes[-1]:
        ax.set_xlabel("time step dt [s]")
    for ax in axes[:, 0]:
        ax.set_ylabel("max tracking error [px]")
    fig.suptitle("Image-Jacobian tracking: max error against dt (x: tracking lost)")
    fig.tight_layout()
    save_figure(fig, args.out, 110)
    plt.close(fig)


if __name__ == "__main__":
    main()
