#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-or-later
"""Markdown list of the project's files, each with the first sentence of its own header
comment (C++, CMake) or docstring (Python); files without one are listed as such. A source
folder missing from FOLDERS is an error, so that a new module is described, not left out.

usage: files_index.py [ROOT]    (prints to stdout; ROOT defaults to the current directory)
"""

import argparse
import os
import re
import subprocess
import sys

FOLDERS = [
    ("src/core", "numbers, text and YAML input, parameter files, image input, statistics, enum names, valid ranges"),
    ("src/camera", "the camera: intrinsics and image size, ViSP camera files, projection, undistortion"),
    ("src/features", "marker detectors: the shared interface (image in, ordered reference points out), the factory, the markers' definitions"),
    ("src/features/color", "the colour-marker detector, its parameters and its layout"),
    ("src/features/linegrid", "the line-grid detectors (thin and thick lines), their parameters and their layout"),
    ("src/features/texture", "the textured-picture detector, its parameters and its layout"),
    ("src/features/apriltag", "the AprilTag detector, its parameters and its layout"),
    ("src/robot", "PA10 model, kinematics, Jacobians, limits"),
    ("src/control", "the servo task on vpServo, the robots it drives, joint-limit avoidance, prediction"),
    ("src/io", "CSV tables, ground truth, output folders, tagged images, frame sources, the option parser"),
    ("src/sim", "scene poses, marker plate and textures, backgrounds, renderer, degradations, motion files"),
    ("src/synth", "synthetic sequence specs, their views, renders and exact ground truth, sensitivity sweeps"),
    ("src/eval", "detection records, evaluation against ground truth"),
    ("src/loop", "the servo loop and its image sources, the closed loop and the tracking experiment on it, their logs and videos"),
    ("src/apps", "the vservo command line and the demo executables"),
    ("src/python", "the Python package vservo: its compiled part (pybind11 bindings)"),
    ("src/python/vservo", "the Python package's own files: its __init__, type stubs and marker"),
    ("bench", "benchmark binaries"),
    ("tests", "GoogleTest suite: its build, and the checks ctest runs besides it"),
    ("tests/support", "what the tests share: scratch folders, files, commands, the course data, rendered views"),
    ("tests/core", "tests of src/core"),
    ("tests/camera", "tests of src/camera"),
    ("tests/robot", "tests of src/robot"),
    ("tests/features", "tests of src/features: the detector interface, the factory, the markers' definitions"),
    ("tests/features/color", "tests of src/features/color"),
    ("tests/features/linegrid", "tests of src/features/linegrid"),
    ("tests/features/texture", "tests of src/features/texture"),
    ("tests/features/apriltag", "tests of src/features/apriltag"),
    ("tests/io", "tests of src/io"),
    ("tests/control", "tests of src/control"),
    ("tests/sim", "tests of src/sim"),
    ("tests/synth", "tests of src/synth"),
    ("tests/eval", "tests of src/eval"),
    ("tests/loop", "tests of src/loop"),
    ("tests/apps", "tests of the vservo commands and their shared options (src/apps)"),
    ("tests/reliability", "cross-cutting reliability tests: bad input, numbers, outputs, CSV cells, the soak run"),
    ("tests/fuzz", "fuzz targets and their replay driver"),
    ("tests/report", "tests of the report and documentation tools (Python unittest, run by ctest)"),
    ("tests/python", "tests of the Python package (pytest, run by ctest python_package)"),
    ("tests/consumer", "a separate project using the installed package (ctest package_consumer)"),
    ("examples", "short programs in the style of ViSP's tutorials, run by ctest"),
    ("examples/detect_marker", "the detection example, with the CMakeLists that builds it against an installed vservo"),
    ("examples/ibvs_free_camera", "the free-camera IBVS example, with its CMakeLists"),
    ("examples/pa10_closed_loop", "the PA10 closed-loop example, with its CMakeLists"),
    ("examples/viper850_closed_loop", "ViSP's simulated Viper 850 through the generic vpRobot adapter, with its CMakeLists"),
    ("examples/python", "the Python package's examples, run by ctest"),
    ("tools/plot", "the plot scripts the commands run, installed with them (run with /usr/bin/python3)"),
    ("tools/report", "the developer tools: table, doc and report generators (run with /usr/bin/python3)"),
    ("cmake", "the module function, package and data installation, options, dependency lookup"),
]

LICENCE_LINE = re.compile(r"\s*(#|//|/\*)\s*SPDX-License-Identifier:")

# A tracked folder holding one of these (or a CMakeLists.txt) is source and must be in FOLDERS.
SOURCE_EXTENSIONS = (".h", ".cpp", ".py", ".cmake")


def description(path):
    try:
        with open(path, encoding="utf-8") as f:
            # The licence comment (tools/report/spdx_headers.py) says nothing about the file.
            lines = [l.strip() for l in f.readlines()[:30] if not LICENCE_LINE.match(l)]
    except (OSError, UnicodeDecodeError):
        return ""
    if path.endswith(".py"):
        start = next((i for i, line in enumerate(lines) if line.startswith('"""')), None)
        if start is None:
            return ""
        paragraph = []
        for line in [lines[start][3:]] + lines[start + 1:]:
            text = line.split('"""')[0].strip()
            if text:
                paragraph.append(text)
            elif paragraph:
                break
            if '"""' in line:
                break
        return first_sentence(" ".join(paragraph))
    block = []
    for line in lines:
        if line.startswith("#") and not line.startswith("# "):
            if block:
                break
            continue  # preprocessor lines
        if line.startswith("//") or line.startswith("# "):
            block.append(line.lstrip("/# ").strip())
        elif block or line:
            break
    return first_sentence(" ".join(block))


def first_sentence(text):
    end = text.find(". ")
    return text[: end + 1] if end >= 0 else text


def tracked_files(root):
    out = subprocess.run(["git", "ls-files"], cwd=root, capture_output=True, text=True, check=True).stdout
    return out.split()


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("root", nargs="?", default=".", metavar="ROOT",
                        help="the repository (default: the current directory)")
    root = parser.parse_args().root
    files = tracked_files(root)
    listed = {folder for folder, _ in FOLDERS}
    # The top level's CMakeLists.txt and Makefile are docs/FILES.md's own subject, not a folder's.
    unlisted = sorted({os.path.dirname(f) for f in files if os.path.dirname(f) not in listed | {""} and (
        f.endswith(SOURCE_EXTENSIONS) or os.path.basename(f) == "CMakeLists.txt")})
    if unlisted:
        sys.exit(f"files_index.py: {', '.join(unlisted)}: source folders without a summary in FOLDERS "
                 f"({os.path.abspath(__file__)}): add them, or their files are left out")
    for folder, summary in FOLDERS:
        members = sorted(f for f in files if os.path.dirname(f) == folder)
        if not members:
            continue
        print(f"**{folder}/** — {summary}\n")
        # A header and its implementation are one entry, described by the header.
        stems = {}
        for f in members:
            stem, ext = os.path.splitext(f)
            key = stem if ext in (".h", ".cpp") else f
            stems.setdefault(key, []).append(f)
        for key in sorted(stems):
            group = sorted(stems[key], key=lambda f: not f.endswith(".h"))
            text = next((d for d in (description(os.path.join(root, f)) for f in group) if d), "")
            names = ", ".join(f"`{os.path.basename(f)}`" for f in group)
            print(f"- {names}" + (f": {text}" if text else ""))
        print()


if __name__ == "__main__":
    main()
