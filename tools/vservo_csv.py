"""Shared helpers of the plot scripts: reading vservo's CSV files with the standard library."""

import csv
import math


def read_rows(path):
    """Rows of a CSV file as dicts of strings."""
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def number(text):
    """A cell as float; empty cells (undefined values) become NaN."""
    return float(text) if text not in ("", None) else math.nan


def column(rows, name):
    return [number(r[name]) for r in rows]
