#!/usr/bin/env python3
"""Maximum tracking error against the time step dt, one curve per motion and point count.

usage: plot_sweep.py SWEEP.csv OUT.png
Lost runs (a point left the image) are drawn as crosses at the top of the plot.
"""

import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from vservo_csv import number, read_rows  # noqa: E402


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    curves = defaultdict(list)
    for row in read_rows(sys.argv[1]):
        curves[(row["motion"], row["points"])].append(
            (number(row["dt"]), number(row["max_err_px"]), row["tracked"] == "1"))
    fig, ax = plt.subplots(figsize=(9, 5.5))
    for (motion, points), values in sorted(curves.items()):
        values.sort()
        tracked = [(dt, e) for dt, e, ok in values if ok]
        style = "-o" if points == "1" else "--s"
        line, = ax.plot([v[0] for v in tracked], [v[1] for v in tracked], style, markersize=3,
                        label=f"{motion}, {points} pt")
        lost = [dt for dt, _, ok in values if not ok]
        if lost:
            ax.plot(lost, [1.0] * len(lost), "x", color=line.get_color(), transform=ax.get_xaxis_transform())
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("time step dt [s]")
    ax.set_ylabel("max tracking error [px]")
    ax.set_title("Image-Jacobian tracking: max error against dt (x at top: tracking lost)")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize="x-small", ncol=2)
    fig.tight_layout()
    fig.savefig(sys.argv[2], dpi=110)
    plt.close(fig)


if __name__ == "__main__":
    main()
