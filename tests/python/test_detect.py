# SPDX-License-Identifier: GPL-2.0-or-later
"""vservo.detect and vservo.Detector against `vservo detect` on the course's real colour frames:
the same points, from an array in memory instead of a file; tracking mode as `--track`; and
clear errors for arrays that are no image."""

import csv
import os
import sys
import threading
import time

import numpy as np
import pytest

import vservo
from conftest import imread, run


def cli_points(vservo_exe, folder, out, *options):
    """{frame file name: 4x2 points or None} from `vservo detect --out`."""
    run(vservo_exe, "detect", "--marker", "color", *options, "--out", out, folder)
    rows = {}
    with open(out, newline="") as f:
        for row in csv.DictReader(f):
            found = row["found"] == "1"
            points = [[float(row[f"p{i}x"]), float(row[f"p{i}y"])] for i in range(1, 5)] if found else None
            rows[os.path.basename(row["frame"])] = np.array(points) if found else None
    return rows


def frames(folder):
    return sorted(f for f in os.listdir(folder) if f.endswith(".png"))


def test_detect_gives_the_commands_points_on_the_real_frames(vservo_exe, real_sequence, tmp_path):
    folder = real_sequence("marker_color")
    expected = cli_points(vservo_exe, folder, str(tmp_path / "detect.csv"))
    assert len(expected) == len(frames(folder))
    found = 0
    for name in frames(folder):
        d = vservo.detect(imread(os.path.join(folder, name)), marker="color")
        if expected[name] is None:
            assert not d.found, name
            continue
        assert d.found, name
        assert d.points.shape == (4, 2) and d.points.dtype == np.float64
        np.testing.assert_allclose(d.points, expected[name], rtol=0, atol=1e-9, err_msg=name)
        assert d.ms > 0
        found += 1
    assert found >= len(frames(folder)) - 2, "the colour detector finds (nearly) every course frame"


def test_tracking_mode_gives_the_commands_track_points(vservo_exe, real_sequence, tmp_path):
    folder = real_sequence("marker_color")
    expected = cli_points(vservo_exe, folder, str(tmp_path / "track.csv"), "--track")
    detector = vservo.Detector("color")
    for name in frames(folder):
        d = detector.track(imread(os.path.join(folder, name)))
        assert d.found == (expected[name] is not None), name
        if d.found:
            np.testing.assert_allclose(d.points, expected[name], rtol=0, atol=1e-9, err_msg=name)


@pytest.mark.parametrize("image, message", [
    (np.zeros((48, 64, 3), np.float32), "uint8"),
    (np.zeros((48, 64, 4), np.uint8), "HxWx3"),
    (np.zeros((48,), np.uint8), "HxWx3"),
    (np.zeros((64, 48, 3), np.uint8).transpose(1, 0, 2), "C-contiguous"),
    (np.zeros((0, 64, 3), np.uint8), "empty"),
])
def test_an_array_that_is_no_image_raises_value_error(image, message):
    with pytest.raises(ValueError, match=message):
        vservo.detect(image)


def test_an_unknown_marker_raises_with_the_commands_message():
    with pytest.raises(ValueError, match="color"):
        vservo.detect(np.zeros((48, 64, 3), np.uint8), marker="nosuchmarker")


def test_a_blank_image_is_not_found_rather_than_wrong():
    d = vservo.detect(np.full((768, 1024, 3), 128, np.uint8))
    assert not d.found and d.points.shape == (0, 2) and d.center is None


def test_the_detector_lets_other_threads_run_while_it_works(real_sequence):
    """With a switch interval far longer than the test, a thread that holds the GIL is never
    preempted: the counting thread can tick during a detection only if the detector released the
    GIL. Then two threads detect the same frame at once and agree."""
    folder = real_sequence("marker_color")
    image = imread(os.path.join(folder, frames(folder)[0]))
    # Three times larger each way: long enough a detection that the other thread, woken when
    # the GIL is released, is scheduled during it even on a loaded machine.
    large = np.ascontiguousarray(np.kron(image, np.ones((3, 3, 1), np.uint8)))
    ticks, during, stop = [0], [], threading.Event()

    def count():
        while not stop.is_set():
            ticks[0] += 1
            time.sleep(0)  # hands the GIL back at once whenever the detecting thread wants it

    counter = threading.Thread(target=count)
    interval = sys.getswitchinterval()
    sys.setswitchinterval(100.0)
    try:
        counter.start()
        detector = vservo.Detector("color")
        for _ in range(10):
            before = ticks[0]
            detector.detect(large)
            during.append(ticks[0] - before)
    finally:
        stop.set()
        counter.join(10)
        sys.setswitchinterval(interval)
    assert sum(during) > 0, f"no tick during any of 10 detections ({during}): the GIL was held"

    results = []
    workers = [threading.Thread(target=lambda: results.append(vservo.detect(image).points)) for _ in range(2)]
    for w in workers:
        w.start()
    for w in workers:
        w.join(60)
    assert len(results) == 2
    np.testing.assert_array_equal(results[0], results[1])
