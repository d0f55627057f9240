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


def servo_run(run_dir):
    """The one-row summary.csv and limits.csv of a `vservo servo` run directory, as dicts."""
    return (read_rows(os.path.join(run_dir, "summary.csv"))[0],
            read_rows(os.path.join(run_dir, "limits.csv"))[0])
