# SPDX-License-Identifier: GPL-2.0-or-later
"""Shared pieces of the Python package's tests: the vservo command they compare against, the
course's real frames (skipped with a reason when absent, a failure when
VSERVO_REQUIRE_SHARED_DATA=1, as the C++ tests do) and a scratch directory."""

import os
import subprocess

import numpy as np
import pytest
from PIL import Image

SOURCE = os.path.normpath(os.path.join(os.path.dirname(__file__), "..", ".."))


def shared_data():
    return os.environ.get("VSERVO_SHARED_DATA") or os.path.join(SOURCE, "..", "shared", "data")


@pytest.fixture(scope="session")
def vservo_exe():
    exe = os.environ.get("VSERVO_EXE")
    if not exe or not os.access(exe, os.X_OK):
        pytest.fail("VSERVO_EXE must name the vservo executable these tests compare against (ctest sets it)")
    return exe


@pytest.fixture(scope="session")
def real_sequence():
    """The folder of a real course sequence, by name."""
    def folder(name):
        path = os.path.join(shared_data(), "real", name)
        if not os.path.isdir(path):
            message = f"the course's real frames are not here: {path}"
            if os.environ.get("VSERVO_REQUIRE_SHARED_DATA") == "1":
                pytest.fail(message + " (VSERVO_REQUIRE_SHARED_DATA=1)")
            pytest.skip(message)
        return path
    return folder


def run(*command):
    """Runs a command, failing the test with its stderr when it fails; returns its stdout."""
    done = subprocess.run(command, capture_output=True, text=True)
    if done.returncode != 0:
        pytest.fail(f"{' '.join(command)} exited {done.returncode}: {done.stderr.strip()}")
    return done.stdout


def imread(path):
    """An image file as OpenCV's cv2.imread gives it: HxWx3 uint8 BGR (PIL decodes it here:
    Debian's interpreter has no cv2 unless python3-opencv is installed)."""
    with Image.open(path) as image:
        return np.ascontiguousarray(np.asarray(image.convert("RGB"))[:, :, ::-1])
