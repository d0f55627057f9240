#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-or-later
"""Runs the same vservo commands with two builds and compares every CSV they wrote.

usage: compare_builds.py --base BASE_VSERVO --new NEW_VSERVO --out DIR [--shared DIR]

The commands (each binary's outputs go to DIR/base/<run> and DIR/new/<run>, its console output
to DIR/<side>/<run>.log):
  synth          vservo synth --marker color --spec data/sequences/color_easy.yml
  detect-real    vservo detect --marker color on SHARED/real/marker_color (skipped without it)
  detect-synth   vservo detect --marker color on the frames the base build's synth run rendered,
                 so that both builds detect in the same images and it works without shared data
  track          vservo track --motion data/motions/fast.txt --points 3 --dt 0.1
  servo-color    vservo servo --marker color --motion data/motions/fast.txt --dt 0.05 --tau 0.003
  servo-texture  the same with --marker texture
  sweep          vservo sweep --motion data/motions/fast.txt --points 1,3

Every CSV is compared byte for byte, field by field as RFC 4180 records (the way vservo writes
them), after blanking the fields of the timing columns, which are measured and differ from run to
run: MEASURED_COLUMNS below. The columns that only look like timings are exact here and compared:
EXACT_COLUMNS (t is simulated time, dt the step, tau and tau_ms the delay given by --tau, which
every servo run here fixes; with --tau auto they would be measured). A column whose name looks
like a timing and is in neither list stops the script, so a new one is decided on, not blanked
or compared by accident.

Prints one line per file: identical, differs (with the first differing row, the header being
row 1, and column), or only in one build. Exit status 0 only when every file is identical.
"""

import argparse
import os
import re
import subprocess
import sys

SOURCE = os.path.abspath(os.path.join(os.path.dirname(__file__), os.pardir, os.pardir))
FAST = os.path.join(SOURCE, "data", "motions", "fast.txt")
SPEC = os.path.join(SOURCE, "data", "sequences", "color_easy.yml")

# Measured wall-clock times: detect's per-frame ms, servo's per-step detect_ms (steps.csv) and
# its mean_detect_ms (limits.csv).
MEASURED_COLUMNS = {"ms", "detect_ms", "mean_detect_ms"}
EXACT_COLUMNS = {"t", "dt", "tau", "tau_ms"}
TIMING_WORDS = {"ms", "s", "t", "dt", "tau", "time", "seconds", "sec", "elapsed", "duration"}

FIELD = re.compile(r'"(?:[^"]|"")*"|[^,"\r\n]*')
RECORD_END = re.compile(r"\r\n|\n|\r|\Z")


def runs(frames, shared):
    """(name, arguments with OUT for the run's output) of every run, in the order they run."""
    real = os.path.join(shared, "real", "marker_color")
    servo = ["servo", "--motion", FAST, "--dt", "0.05", "--tau", "0.003", "--out", "OUT"]
    return [
        ("synth", ["synth", "--marker", "color", "--spec", SPEC, "--out", "OUT"]),
        ("detect-real", ["detect", "--marker", "color", "--out", "OUT/detections.csv", real]
         if os.path.isdir(real) else None),
        ("detect-synth", ["detect", "--marker", "color", "--out", "OUT/detections.csv", frames]),
        ("track", ["track", "--motion", FAST, "--points", "3", "--dt", "0.1", "--out", "OUT"]),
        ("servo-color", servo[:1] + ["--marker", "color"] + servo[1:]),
        ("servo-texture", servo[:1] + ["--marker", "texture"] + servo[1:]),
        ("sweep", ["sweep", "--motion", FAST, "--points", "1,3", "--out", "OUT"]),
    ]


def run(binary, side_dir, name, arguments):
    """Runs one command into side_dir/name; exits naming it and its log when it fails."""
    out = os.path.join(side_dir, name)
    os.makedirs(out)
    log = out + ".log"
    with open(log, "w") as f:
        status = subprocess.run([binary] + [a.replace("OUT", out, 1) if a.startswith("OUT") else a
                                            for a in arguments], stdout=f, stderr=subprocess.STDOUT).returncode
    if status != 0:
        with open(log) as f:
            tail = f.read().strip().split("\n")[-1]
        sys.exit(f"compare_builds: {binary} {name} failed (exit status {status}; {log}): {tail}")


def records(path):
    """The records of a CSV file: each a list of its fields' raw text and, last, its line end."""
    with open(path, newline="", encoding="utf-8", errors="surrogateescape") as f:
        text = f.read()
    found, pos = [], 0
    while pos < len(text):
        fields = []
        while True:
            field = FIELD.match(text, pos)
            fields.append(field.group(0))
            pos = field.end()
            if not text.startswith(",", pos):
                break
            pos += 1
        end = RECORD_END.match(text, pos)
        if end is None:
            sys.exit(f"compare_builds: {path}:{len(found) + 1}: not a CSV record at '{text[pos:pos + 20]}'")
        fields.append(end.group(0))
        pos = end.end()
        found.append(fields)
    return found


def column_name(field):
    return field[1:-1].replace('""', '"') if field.startswith('"') else field


def measured_columns(path, header):
    """Indices of header's measured timing columns; exits on a timing-like column not decided on."""
    names = [column_name(f) for f in header[:-1]]
    for name in names:
        timing_like = set(re.split(r"[_\W]+", name.lower())) & TIMING_WORDS
        if timing_like and name not in MEASURED_COLUMNS | EXACT_COLUMNS:
            sys.exit(f"compare_builds: {path}: column '{name}' looks like a timing: add it to MEASURED_COLUMNS "
                     f"(blanked) or EXACT_COLUMNS (compared) in {os.path.abspath(__file__)}")
    return {i for i, name in enumerate(names) if name in MEASURED_COLUMNS}


def blanked(rows, measured):
    return [[("" if i in measured else f) for i, f in enumerate(row)] for row in rows]


def compare(base_path, new_path):
    """'identical', or 'differs: ...' naming the first differing row (the header is row 1) and column."""
    base, new = records(base_path), records(new_path)
    header = base[0] if base else []
    measured = measured_columns(base_path, header) | (measured_columns(new_path, new[0]) if new else set())
    base, new = blanked(base, measured), blanked(new, measured)
    names = [column_name(f) for f in header[:-1]]
    for row, (a, b) in enumerate(zip(base, new), start=1):
        for column, (x, y) in enumerate(zip(a[:-1], b[:-1])):
            if x != y:
                label = names[column] if column < len(names) else f"field {column + 1}"
                return f"differs: row {row}, column {label}: base {x!r}, new {y!r}"
        if len(a) != len(b):
            return f"differs: row {row}: {len(a) - 1} fields in base, {len(b) - 1} in new"
        if a[-1] != b[-1]:
            return f"differs: row {row}: line end {a[-1]!r} in base, {b[-1]!r} in new"
    if len(base) != len(new):
        return f"differs: {len(base)} rows in base, {len(new)} in new"
    return "identical"


def csv_files(folder):
    return {os.path.relpath(os.path.join(d, n), folder) for d, _, names in os.walk(folder) for n in names
            if n.endswith(".csv")}


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0], epilog=__doc__.split("\n\n", 1)[1],
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--base", required=True, metavar="BASE_VSERVO", help="the reference build's vservo")
    parser.add_argument("--new", required=True, metavar="NEW_VSERVO", help="the build to compare with it")
    parser.add_argument("--out", required=True, metavar="DIR", help="a new or empty folder for both builds' runs")
    parser.add_argument("--shared", default=os.path.join(SOURCE, os.pardir, "shared", "data"), metavar="DIR",
                        help="the course data, for detect-real (default: ../shared/data beside the repository)")
    args = parser.parse_args()
    for option, binary in (("--base", args.base), ("--new", args.new)):
        if not (os.path.isfile(binary) and os.access(binary, os.X_OK)):
            sys.exit(f"compare_builds: {option} {binary}: not an executable file")
    if os.path.exists(args.out) and (not os.path.isdir(args.out) or os.listdir(args.out)):
        sys.exit(f"compare_builds: --out {args.out}: exists and is not an empty folder")

    sides = {side: os.path.join(args.out, side) for side in ("base", "new")}
    frames = os.path.join(sides["base"], "synth")
    for name, arguments in runs(frames, args.shared):
        if arguments is None:
            print(f"{name}: skipped ({os.path.join(args.shared, 'real', 'marker_color')} not found)")
            continue
        for side, binary in (("base", args.base), ("new", args.new)):
            run(os.path.abspath(binary), sides[side], name, arguments)

    base_files, new_files = csv_files(sides["base"]), csv_files(sides["new"])
    same = True
    for name in sorted(base_files | new_files):
        if name not in new_files or name not in base_files:
            verdict = "only in " + ("base" if name in base_files else "new")
        else:
            verdict = compare(os.path.join(sides["base"], name), os.path.join(sides["new"], name))
        same = same and verdict == "identical"
        print(f"{name}: {verdict}")
    print(f"compare_builds: {len(base_files | new_files)} CSV files, "
          f"{'all identical' if same else 'not all identical'} (blanked: {', '.join(sorted(MEASURED_COLUMNS))})")
    sys.exit(0 if same else 1)


if __name__ == "__main__":
    main()
