#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-or-later
"""Checks a generated report: no placeholder left unfilled, every referenced figure present,
no empty table cell, no value filled from the run that is "nan" or "inf", and every number either
filled from the run or typed in the template line the report's line came from
(REPORT.sources.json, written by tools/report/make_report.py beside the report, says which spans
were filled and from which line).

A filled value is a filled span of one word (a value placeholder) or a word of a filled table
row; prose, typed in a template or included from a Markdown file the run wrote (docs/FILES.md,
which describes these very checks), may name NaN and infinities.

Exit status 0 when the report is complete; otherwise one line per problem (line number and
what is wrong) and exit status 1.
"""

import argparse
import json
import os
import re
import sys

from make_report import PLACEHOLDER, sources_path

IMAGE = re.compile(r"!\[[^\]]*\]\(([^)\s]+)\)")
NUMBER = re.compile(r"(?<![\w.])[-+−]?\d+(?:[.,]\d+)*(?:[eE][-+]?\d+)?")
NOT_FINITE = re.compile(r"[-+−]?(?:nan|inf|infinity)", re.IGNORECASE)
CELL_SEPARATOR = re.compile(r"(?<!\\)\|")


def unfilled_text(line, filled):
    """`line` with its filled spans blanked."""
    for start, end in filled:
        line = line[:start] + " " * (end - start) + line[end:]
    return line


class Templates:
    """Template lines by (path, line number), each read once, with placeholders blanked."""

    def __init__(self):
        self.files = {}

    def literal(self, path, number):
        if path not in self.files:
            with open(path) as f:
                self.files[path] = f.read().split("\n")
        return PLACEHOLDER.sub(" ", self.files[path][number - 1])


def filled_values(line, filled):
    """The words of a report line filled from the run as values: a filled span of one word (a
    value placeholder), and every word of a table row's filled spans (a table holds values, an
    included page's prose does not)."""
    table = line.lstrip().startswith("|")
    values = []
    for start, end in filled:
        words = [w.strip(".,;:()`*") for w in re.split(r"[\s|]+", line[start:end]) if w]
        if table or len(words) == 1:
            values += words
    return values


def empty_cells(line):
    """True when a Markdown table row has a cell with nothing in it."""
    if not line.lstrip().startswith("|"):
        return False
    cells = CELL_SEPARATOR.split(line.strip())[1:-1]
    return any(not cell.strip() for cell in cells)


def number_problems(path, lines, sources):
    """Numbers of the report that were neither filled from the run nor typed in their template line."""
    found, templates = [], Templates()
    for number, (line, source) in enumerate(zip(lines, sources), start=1):
        typed = unfilled_text(line, source["filled"])
        allowed = NUMBER.findall(templates.literal(source["template"], source["line"])) if source["line"] else []
        for value in NUMBER.findall(typed):
            if value in allowed:
                allowed.remove(value)
                continue
            origin = f"{source['template']}:{source['line']}" if source["line"] else "no template line"
            found.append(f"{path}:{number}: {value} was not filled from the run and is not typed in {origin}")
    return found


def problems(path):
    found = []
    base = os.path.dirname(os.path.abspath(path))
    with open(path) as f:
        lines = f.read().split("\n")
    if lines and lines[-1] == "":
        lines.pop()
    for number, line in enumerate(lines, start=1):
        if "{{" in line or "}}" in line:
            found.append(f"{path}:{number}: unfilled placeholder: {line.strip()}")
        for target in IMAGE.findall(line):
            if not os.path.isfile(os.path.join(base, target)):
                found.append(f"{path}:{number}: figure {target} does not exist")
        if empty_cells(line):
            found.append(f"{path}:{number}: empty table cell: {line.strip()}")
    if not os.path.isfile(sources_path(path)):
        return found + [f"{path}: {sources_path(path)} is missing (make_report.py writes it beside the report)"]
    with open(sources_path(path)) as f:
        sources = json.load(f)
    if len(sources) != len(lines):
        return found + [f"{path}: {len(lines)} lines but {len(sources)} in {sources_path(path)}: "
                        f"edited after make_report.py?"]
    for number, (line, source) in enumerate(zip(lines, sources), start=1):
        for value in filled_values(line, source["filled"]):
            if NOT_FINITE.fullmatch(value):
                found.append(f"{path}:{number}: '{value}', filled from the run, is not a finite number")
    return found + number_problems(path, lines, sources)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("report", metavar="REPORT.md", help="the generated report")
    args = parser.parse_args()
    found = problems(args.report)
    for problem in found:
        print(problem, file=sys.stderr)
    if found:
        sys.exit(1)
    print(f"check_report: {args.report}: every placeholder filled, every figure present, every number from the run "
          f"or its template, none of them nan or inf, no empty cell")


if __name__ == "__main__":
    main()
