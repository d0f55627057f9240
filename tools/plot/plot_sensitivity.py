#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-or-later
"""Plots of a `vservo sensitivity` run: one figure per factor with every marker overlaid.

usage: plot_sensitivity.py SENSITIVITY.csv OUT_DIR
writes OUT_DIR/<factor>.png (success rate and median point error against the factor's
value, one line per marker; the 90 % line marks "stops working") and OUT_DIR/overview.png
(the success rates of all factors on one page).
"""

import argparse
import math
import os
from collections import OrderedDict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from vservo_csv import number, read_rows, save_figure  # noqa: E402

MARKER_COLOURS = {"color": "tab:red", "thinline": "tab:blue", "thickline": "tab:purple",
                  "texture": "tab:orange", "apriltag": "black"}

def by_factor(rows):
    """{factor: {marker: [(value, row), ...] sorted by value}} in the CSV's order."""
    factors = OrderedDict()
    for row in rows:
        factors.setdefault(row["factor"], OrderedDict()).setdefault(row["marker"], []).append(
            (number(row["value"]), row))
    for markers in factors.values():
        for series in markers.values():
            series.sort(key=lambda item: item[0])
    return factors


def success_axes(ax, factor, markers):
    for marker, series in markers.items():
        values = [v for v, _ in series]
        rates = [100 * number(r["success_rate"]) for _, r in series]
        ax.plot(values, rates, "-o", markersize=3, color=MARKER_COLOURS.get(marker), label=marker)
    ax.axhline(90, color="gray", linestyle="--", linewidth=1)
    ax.set_ylim(-5, 105)
    ax.set_xlabel(factor)
    ax.set_ylabel("success [%]")
    ax.grid(True, alpha=0.3)


def factor_figure(factor, markers, path):
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(7, 6), sharex=True)
    success_axes(top, factor, markers)
    top.set_xlabel("")
    top.set_title(f"Sensitivity to {factor} (dashed: 90 %)")
    top.legend(fontsize=8)
    for marker, series in markers.items():
        points = [(v, number(r["median_err_px"])) for v, r in series if not math.isnan(number(r["median_err_px"]))]
        if points:
            bottom.plot(*zip(*points), "-o", markersize=3, color=MARKER_COLOURS.get(marker), label=marker)
    bottom.set_yscale("log")
    bottom.set_xlabel(factor)
    bottom.set_ylabel("median point error [px]")
    bottom.grid(True, which="both", alpha=0.3)
    fig.tight_layout()
    save_figure(fig, path, 100)
    plt.close(fig)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("results", metavar="RESULTS.csv", help="the CSV `vservo sensitivity` wrote")
    parser.add_argument("out_dir", metavar="OUT_DIR", help="folder for the figures")
    args = parser.parse_args()
    factors = by_factor(read_rows(args.results))
    out_dir = args.out_dir
    for factor, markers in factors.items():
        factor_figure(factor, markers, os.path.join(out_dir, f"{factor}.png"))
    columns = 4
    rows = max(1, math.ceil(len(factors) / columns))
    fig, axes = plt.subplots(rows, columns, figsize=(4 * columns, 2.8 * rows), squeeze=False)
    for ax, (factor, markers) in zip(axes.flat, factors.items()):
        success_axes(ax, factor, markers)
    for ax in list(axes.flat)[len(factors):]:
        ax.axis("off")
    handles, labels = axes.flat[0].get_legend_handles_labels()
    fig.suptitle("Success rate against each factor (one at a time from the nominal view; dashed: 90 %)", y=0.995)
    fig.legend(handles, labels, loc="upper center", bbox_to_anchor=(0.5, 0.97), ncol=len(labels))
    fig.tight_layout(rect=(0, 0, 1, 0.93))
    save_figure(fig, os.path.join(out_dir, "overview.png"), 90)
    plt.close(fig)


if __name__ == "__main__":
    main()
