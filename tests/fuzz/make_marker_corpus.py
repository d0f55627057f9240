#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-or-later
"""Writes the marker inputs of the detectors' fuzz corpus (tests/fuzz/corpus/detectors/marker_*):
each marker under each kind of stress, in the input layout of tests/fuzz/FuzzImage.h.

usage: /usr/bin/python3 tests/fuzz/make_marker_corpus.py tests/fuzz/corpus/detectors
"""

import glob
import os
import sys

MARKERS = ["color", "thinline", "thickline", "texture", "apriltag"]  # marker_kind_names()
# width, height, scale, roll, tilt x, tilt y, centre x, centre y, noise, background, occluder x, y, w, h
# (128 is the middle of every range: no tilt, centred; see FuzzImage.h for the scales).
STRESSES = {
    "tilted": [170, 170, 180, 20, 190, 128, 128, 128, 0, 110, 0, 0, 0, 0],
    "cut": [128, 128, 160, 10, 128, 128, 104, 128, 0, 110, 0, 0, 0, 0],  # a plate corner 7 px outside
    "cut_deep": [128, 128, 160, 10, 128, 128, 92, 128, 0, 110, 0, 0, 0, 0],  # 25 px outside
    "tiny": [128, 128, 70, 30, 128, 128, 128, 128, 0, 110, 0, 0, 0, 0],
    "occluded": [128, 128, 150, 15, 128, 128, 128, 128, 0, 110, 120, 120, 40, 30],
    "noisy": [128, 128, 150, 40, 140, 128, 128, 128, 25, 110, 0, 0, 0, 0],
}


def main():
    folder = sys.argv[1]
    for old in glob.glob(os.path.join(folder, "marker_*")):
        os.remove(old)
    for index, marker in enumerate(MARKERS):
        for stress, parameters in STRESSES.items():
            with open(os.path.join(folder, f"marker_{marker}_{stress}"), "wb") as f:
                f.write(bytes([1, index] + parameters))


if __name__ == "__main__":
    main()
