# SPDX-License-Identifier: GPL-2.0-or-later
"""Shared helpers of the plot scripts: reading vservo's CSV files with the standard library."""

import csv
import math
import os


def read_rows(path):
    """Rows of a CSV file as dicts of strings."""
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def number(text):
    """A cell as float; empty cells (undefined values) become NaN."""
    return float(text) if text not in ("", None) else math.nan


def column(rows, name):
    return [number(r[name]) for r in rows]


def save_figure(fig, path, dpi):
    """Saves a figure as PNG under a temporary name, then renames it: an interrupted plot never
    leaves a truncated image. The PNG carries the tag "Software: vservo" that vservo's own
    images carry, by which a later run recognises its previous output (src/io/TaggedImage.h)."""
    directory, name = os.path.split(path)
    stem, extension = os.path.splitext(name)
    temporary = os.path.join(directory, f".{stem}.partial-{os.getpid()}{extension}")
    try:
        fig.savefig(temporary, dpi=dpi, format="png", metadata={"Software": "vservo"})
        os.replace(temporary, path)
    finally:
        if os.path.exists(temporary):
            os.remove(temporary)

