# SPDX-License-Identifier: GPL-2.0-or-later
"""What the report tools read from vservo's output folders: the CSV helpers of the plot scripts
(tools/plot/vservo_csv.py, installed with the commands, imported from there) and a servo run's
summary."""

import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), os.pardir, "plot"))

from vservo_csv import column, number, read_rows, save_figure  # noqa: E402,F401  (re-exported)


def servo_run(run_dir):
    """The one-row summary.csv and limits.csv of a `vservo servo` run directory, as dicts."""
    return (read_rows(os.path.join(run_dir, "summary.csv"))[0],
            read_rows(os.path.join(run_dir, "limits.csv"))[0])
