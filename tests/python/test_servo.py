# SPDX-License-Identifier: GPL-2.0-or-later
"""vservo.servo against `vservo servo`: at a fixed tau the same options give the same steps.csv
(every column but the detector's measured time) and summary, out= writes the command's files,
a bad option raises with the command's message, and the GIL is free while the loop runs."""

import csv
import math
import os
import subprocess
import sys
import threading
import time

import numpy as np
import pytest

import vservo
from conftest import SOURCE, run

MOTION = os.path.join(SOURCE, "data", "motions", "smooth_fast.txt")
TIMING_COLUMNS = {"detect_ms"}  # the detector's wall time, measured anew by each run
SUMMARY_TIMING = {"mean_detect_ms"}
LOOP = dict(marker="color", dt=0.05, tau=0.003)


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def number(text):
    """A CSV cell as vservo.servo gives it: an empty cell is NaN."""
    return float(text) if text != "" else math.nan


def cli_run(vservo_exe, out, robot):
    run(vservo_exe, "servo", "--marker", "color", "--motion", MOTION, "--dt", "0.05", "--tau", "0.003",
        "--robot", robot, "--out", str(out))
    return read_csv(out / "steps.csv"), read_csv(out / "summary.csv")[0], read_csv(out / "limits.csv")[0]


def assert_close(got, expected, name):
    """steps.csv writes 10 significant digits: equal to 1e-9, relative for values above 1."""
    if math.isnan(expected):
        assert math.isnan(got), name
    else:
        assert got == pytest.approx(expected, rel=1e-9, abs=1e-9), name


@pytest.mark.parametrize("robot, motion", [("pa10", MOTION), ("camera", "smooth_fast")])
def test_servo_gives_the_commands_steps_and_summary(vservo_exe, tmp_path, robot, motion):
    """The camera case names the shipped motion, which the command reads as the same file."""
    steps, summary, limits = cli_run(vservo_exe, tmp_path / "cli", robot)
    result = vservo.servo(motion=motion, robot=robot, **LOOP)
    assert list(result.steps.dtype.names) == list(steps[0].keys())
    assert len(result.steps) == len(steps) == 80
    for got, row in zip(result.steps, steps):
        for name in row:
            if name not in TIMING_COLUMNS:
                assert_close(float(got[name]), number(row[name]), f"step {row['step']} {name}")
    assert (result.steps["detect_ms"] > 0).all()
    expected = {**summary, **limits}
    assert list(result.summary) == list(expected)
    for name, text in expected.items():
        value = result.summary[name]
        if name in SUMMARY_TIMING:
            continue
        if isinstance(value, str):
            assert value == text, name
        else:
            assert_close(float(value), number(text), name)


def test_out_writes_the_commands_files(vservo_exe, tmp_path):
    cli_run(vservo_exe, tmp_path / "cli", "pa10")
    result = vservo.servo(motion=MOTION, robot="pa10", out=tmp_path / "py", **LOOP)
    assert sorted(os.listdir(tmp_path / "py")) == sorted(os.listdir(tmp_path / "cli"))
    for name in ("servo_points.csv", "targets.csv", "joint_limits.csv", "summary.csv"):
        assert read_csv(tmp_path / "py" / name) == read_csv(tmp_path / "cli" / name), name
    written = read_csv(tmp_path / "py" / "steps.csv")
    assert [number(row["err_max_px"]) for row in written] == pytest.approx(list(result.steps["err_max_px"]),
                                                                         rel=1e-9, abs=1e-9, nan_ok=True)


def short_motion(tmp_path, poses=8):
    with open(MOTION) as f:
        lines = f.readlines()[:poses]
    path = tmp_path / "short.txt"
    path.write_text("".join(lines))
    return str(path)


def command_error(vservo_exe, *options):
    """`vservo servo OPTIONS`'s message, without the program's name and the word "error:"."""
    done = subprocess.run([vservo_exe, "servo", *options], capture_output=True, text=True)
    assert done.returncode != 0
    return done.stderr.strip().removeprefix("vservo ").replace("servo: error: ", "")


@pytest.mark.parametrize("options, keywords, error", [
    (["--dt", "0.05", "--tau", "0.06"], dict(dt=0.05, tau=0.06), ValueError),
    (["--robot", "none", "--tau", "0.003"], dict(robot="none", tau=0.003), ValueError),
    (["--points", "5"], dict(points=5), ValueError),
    (["--servo-gain", "-1"], dict(servo_gain=-1), ValueError),
    (["--desired", "/nonexistent/desired.csv", "--tau", "0.003"],
     dict(desired="/nonexistent/desired.csv", tau=0.003), RuntimeError),
])
def test_a_bad_option_raises_with_the_commands_message(vservo_exe, tmp_path, options, keywords, error):
    motion = short_motion(tmp_path)
    message = command_error(vservo_exe, "--marker", "color", "--motion", motion, *options, "--out",
                            str(tmp_path / "out"))
    with pytest.raises(error) as raised:
        vservo.servo(marker="color", motion=motion, **keywords)
    assert str(raised.value) == message


def test_an_unknown_option_is_refused():
    with pytest.raises(ValueError, match="unknown option --no-such-option"):
        vservo.servo(marker="color", motion="smooth_fast", no_such_option=1)


def test_the_loop_lets_other_threads_run(tmp_path):
    """As for the detector (test_detect.py): with a switch interval far longer than the run, the
    counting thread ticks during the loop only if the loop released the GIL."""
    motion = short_motion(tmp_path, poses=20)
    ticks, stop = [0], threading.Event()

    def count():
        while not stop.is_set():
            ticks[0] += 1
            time.sleep(0)

    counter = threading.Thread(target=count)
    interval = sys.getswitchinterval()
    sys.setswitchinterval(100.0)
    try:
        counter.start()
        before = ticks[0]
        result = vservo.servo(motion=motion, **LOOP)
        during = ticks[0] - before
    finally:
        stop.set()
        counter.join(10)
        sys.setswitchinterval(interval)
    assert len(result.steps) == 20
    assert during > 0, "no tick while the loop ran: the GIL was held"
