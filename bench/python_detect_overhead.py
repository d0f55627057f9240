#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-or-later
"""What calling a detector from Python costs beyond the C++ detection: for every frame of a folder,
the wall time of vservo.Detector.detect measured in Python against the C++ detection time it
reports (Detection.ms, the same clock the CLI's ms column reads), in one run. Prints the medians
of both and of their difference (the binding's overhead: the array check, the GIL's release and
return, the result's conversion), and the CLI's own median from `vservo detect` on the same
frames for comparison.

usage: python_detect_overhead.py [--marker color] [--repeat 5] [--vservo EXE] FOLDER
(run with PYTHONPATH=<build>/python; FOLDER e.g. ../shared/data/real/marker_color)
"""

import argparse
import csv
import os
import statistics
import subprocess
import sys
import tempfile
import time

import numpy as np
from PIL import Image

import vservo


def bgr(path):
    with Image.open(path) as image:
        return np.ascontiguousarray(np.asarray(image.convert("RGB"))[:, :, ::-1])


def cli_median_ms(exe, marker, folder):
    with tempfile.TemporaryDirectory() as scratch:
        out = os.path.join(scratch, "detect.csv")
        subprocess.run([exe, "detect", "--marker", marker, "--out", out, folder], check=True, capture_output=True)
        with open(out, newline="") as f:
            return statistics.median(float(row["ms"]) for row in csv.DictReader(f))


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("folder", help="a folder of frames (.png, .jpg)")
    parser.add_argument("--marker", default="color", help="the detector (default: color)")
    parser.add_argument("--repeat", type=int, default=5, help="detections per frame (default: 5)")
    parser.add_argument("--vservo", help="the vservo executable, for the CLI's own median (optional)")
    args = parser.parse_args()
    names = sorted(f for f in os.listdir(args.folder) if f.lower().endswith((".png", ".jpg", ".jpeg")))
    if not names:
        sys.exit(f"{args.folder}: no .png or .jpg frames")
    detector = vservo.Detector(args.marker)
    python_ms, cpp_ms = [], []
    for name in names:
        image = bgr(os.path.join(args.folder, name))
        for _ in range(args.repeat):
            start = time.perf_counter()
            d = detector.detect(image)
            python_ms.append((time.perf_counter() - start) * 1e3)
            cpp_ms.append(d.ms)
    overhead = [p - c for p, c in zip(python_ms, cpp_ms)]
    print(f"{args.marker} on {len(names)} frames x {args.repeat}: median per detection")
    print(f"  from Python (vservo.Detector.detect): {statistics.median(python_ms):.4f} ms")
    print(f"  C++ detection inside it:              {statistics.median(cpp_ms):.4f} ms")
    print(f"  overhead (median of the differences): {statistics.median(overhead):.4f} ms")
    if args.vservo:
        print(f"  vservo detect's ms column:            {cli_median_ms(args.vservo, args.marker, args.folder):.4f} ms")


if __name__ == "__main__":
    main()
