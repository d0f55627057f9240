#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-or-later
"""Detect a marker in every image of a folder with vservo's Python package and plot the found
reference points over the first image in which the marker was found.

usage: detect_folder.py [--marker color] [--out points.png] FOLDER
"""

import argparse
import os
import sys

import matplotlib
matplotlib.use("Agg")  # a file, not a window: runs anywhere, ctest included
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from PIL import Image  # noqa: E402

import vservo  # noqa: E402


def read_bgr(path):
    """The image as cv2.imread gives it (HxWx3 uint8, BGR)."""
    with Image.open(path) as image:
        return np.ascontiguousarray(np.asarray(image.convert("RGB"))[:, :, ::-1])


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("folder")
    parser.add_argument("--marker", default="color", help="color, thinline, thickline, texture or apriltag")
    parser.add_argument("--out", default="points.png", help="the plot (default: points.png)")
    args = parser.parse_args()
    names = sorted(n for n in os.listdir(args.folder) if n.lower().endswith((".png", ".jpg", ".jpeg")))
    if not names:
        sys.exit(f"{args.folder}: no .png or .jpg images")

    detector = vservo.Detector(args.marker)
    found = {}
    for name in names:
        d = detector.track(read_bgr(os.path.join(args.folder, name)))
        print(f"{name}: " + (" ".join(f"({u:.2f}, {v:.2f})" for u, v in d.points) if d.found else "not found")
              + f"  {d.ms:.2f} ms")
        if d.found:
            found[name] = d.points
    print(f"{len(found)} of {len(names)} images: marker found")
    if not found:
        sys.exit(1)

    first = next(iter(found))
    plt.figure(figsize=(8, 6))
    plt.imshow(read_bgr(os.path.join(args.folder, first))[:, :, ::-1])
    points = found[first]
    plt.plot(points[:, 0], points[:, 1], "o", markerfacecolor="none", markeredgecolor="yellow", markersize=12)
    for i, (u, v) in enumerate(points, start=1):
        plt.annotate(f"p{i}", (u, v), xytext=(8, -8), textcoords="offset points", color="yellow")
    plt.title(f"{args.marker} marker in {first}")
    plt.axis("off")
    plt.savefig(args.out, dpi=80, bbox_inches="tight")
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
