#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-or-later
"""Fills the report templates with the figures and tables of one `make report` run.

usage: make_report.py --data DIR --templates DIR --out FILE.md [--optional PATH ...] [--words MIN-MAX]

The templates (TEMPLATES/*.md, in name order) are prose with placeholders; every number,
table and figure comes from the files the run wrote under DATA:

  {{value FILE | FILTER | EXPR | FORMAT}}   one number or word from a CSV file
      FILTER: `*` (every row) or `column=value, column=value` (numbers compare as numbers,
              `column=` matches an empty cell)
      EXPR:   a column (exactly one row must match, its cell not empty), `count`, or
              sum/min/max/mean/median(column); to count rows that may be none, sum a 0/1 column
      FORMAT: a Python format spec such as `.1f` or `d` (optional)
  {{table FILE | FILTER | Header=FORMAT; Header=FORMAT; ...}}
      a Markdown table, one line per matching row; FORMAT is a Python format string over the
      row's cells, e.g. `{success}/{trusted}` or `{median_err_px:.3f}` (empty cells: —)
  {{include FILE}}                            a Markdown file the run wrote
  {{figure FILE | CAPTION}}                   a PNG, copied to figures/ beside the report
  {{if PATH}} / {{else}} / {{end}}            on lines of their own: the first branch when
                                              DATA/PATH exists; PATH must be one of the run's
                                              --optional outputs, so a misspelled path is an
                                              error, not the else branch

Anything wrong (a missing file, a selection of no row, a non-finite number, an empty cell,
an unknown placeholder) stops the generator with TEMPLATE:LINE and the reason. Beside the
report it writes REPORT.sources.json: for each line of the report, the template line it came
from and the spans filled from the run, which tools/report/check_report.py reads. It prints the prose
word count (text of the templates outside placeholders, tables, code blocks and headings) and,
with --words, fails when it is outside the range.
"""

import argparse
import csv
import json
import math
import os
import re
import shutil
import statistics
import sys

PLACEHOLDER = re.compile(r"\{\{(.*?)\}\}(?!\})")
CONDITION = re.compile(r"^\{\{(if [^}]+|else|end)\}\}\s*$")
AGGREGATES = {
    "sum": sum,
    "min": min,
    "max": max,
    "mean": statistics.fmean,
    "median": statistics.median,
}


class TemplateError(Exception):
    pass


def as_number(text):
    try:
        return float(text)
    except (TypeError, ValueError):
        return None


def finite_or_text(value, where):
    """`value` unless it is a number that is not finite (nan, inf), which no report may print."""
    number = as_number(value) if isinstance(value, str) else value
    if isinstance(number, float) and not math.isfinite(number):
        raise TemplateError(f"{where} is {value}, not a finite number")
    return value


def cell_value(text):
    """A cell for str.format: whole numbers as int, other numbers as float, the rest as text."""
    if re.fullmatch(r"[+-]?\d+", text or ""):
        return int(text)
    number = as_number(text)
    return text if number is None else number


def cells_match(cell, wanted):
    a, b = as_number(cell), as_number(wanted)
    if a is not None and b is not None:
        return math.isclose(a, b, rel_tol=1e-9, abs_tol=1e-12)
    return cell == wanted


class RunData:
    """The files of one run, read once each."""

    def __init__(self, root):
        self.root = root
        self.tables = {}

    def path(self, name):
        path = os.path.join(self.root, name)
        if not os.path.exists(path):
            raise TemplateError(f"{path} does not exist (the run did not write it)")
        return path

    def rows(self, name):
        if name not in self.tables:
            with open(self.path(name), newline="") as f:
                self.tables[name] = list(csv.DictReader(f))
        return self.tables[name]

    def select(self, name, condition):
        """The rows matching `condition`; never none (a count, sum or table of no row says nothing)."""
        rows = self.rows(name)
        if not rows:
            raise TemplateError(f"{name} has no rows")
        if condition.strip() == "*":
            return rows
        wanted = []
        for term in condition.split(","):
            if "=" not in term:
                raise TemplateError(f"filter term '{term.strip()}' is not column=value")
            column, value = (part.strip() for part in term.split("=", 1))
            if rows and column not in rows[0]:
                raise TemplateError(f"{name} has no column '{column}' (columns: {', '.join(rows[0])})")
            wanted.append((column, value))
        selected = [r for r in rows if all(cells_match(r[c], v) for c, v in wanted)]
        if not selected:
            raise TemplateError(f"no row of {name} matches {condition.strip()}")
        return selected


def formatted(value, spec, where):
    finite_or_text(value, where)
    if value == "":
        raise TemplateError(f"{where} is empty")
    if not spec:
        return str(value)
    number = as_number(value)
    if number is None:
        raise TemplateError(f"'{value}' is not a number, cannot format it as {spec}")
    if spec.endswith("d"):
        if number != int(number):
            raise TemplateError(f"{number} is not a whole number (format {spec})")
        number = int(number)
    return format(number, spec)


def value_placeholder(data, arguments):
    parts = [p.strip() for p in arguments.split("|")]
    if len(parts) not in (3, 4):
        raise TemplateError("value needs FILE | FILTER | EXPR [| FORMAT]")
    name, condition, expression = parts[:3]
    spec = parts[3] if len(parts) == 4 else ""
    rows = data.select(name, condition)
    if expression == "count":
        return formatted(len(rows), spec or "d", "the count")
    aggregate = re.fullmatch(r"(\w+)\((\w+)\)", expression)
    if aggregate:
        function, column = aggregate.groups()
        if function not in AGGREGATES:
            raise TemplateError(f"unknown aggregate '{function}' (known: count, {', '.join(AGGREGATES)})")
        if column not in rows[0]:
            raise TemplateError(f"{name} has no column '{column}'")
        values = [as_number(r.get(column)) for r in rows]
        if any(v is None for v in values):
            raise TemplateError(f"column '{column}' of {name} has a non-numeric cell in the selected rows")
        for v in values:
            finite_or_text(v, f"a cell of column '{column}' of {name} in the selected rows")
        return formatted(AGGREGATES[function](values), spec, f"{expression} over {name}")
    if len(rows) != 1:
        raise TemplateError(f"{len(rows)} rows of {name} match {condition}: narrow the filter or aggregate")
    if expression not in rows[0]:
        raise TemplateError(f"{name} has no column '{expression}'")
    return formatted(rows[0][expression], spec, f"column '{expression}' of {name} in the row {condition}")


def table_placeholder(data, arguments):
    parts = [p.strip() for p in arguments.split("|", 2)]
    if len(parts) != 3:
        raise TemplateError("table needs FILE | FILTER | Header=FORMAT; ...")
    name, condition, spec = parts
    columns = []
    for column in spec.split(";"):
        if "=" not in column:
            raise TemplateError(f"table column '{column.strip()}' is not Header=FORMAT")
        header, pattern = column.split("=", 1)
        columns.append((header.strip(), pattern.strip()))
    lines = ["| " + " | ".join(h for h, _ in columns) + " |", "|" + "---|" * len(columns)]
    for row in data.select(name, condition):
        values = {k: cell_value(v) for k, v in row.items()}
        cells = []
        for _, pattern in columns:
            used = re.findall(r"\{(\w+)", pattern)
            missing = [c for c in used if c not in values]
            if missing:
                raise TemplateError(f"{name} has no column '{missing[0]}'")
            if any(values[c] == "" for c in used):
                cells.append("—")
                continue
            for c in used:
                finite_or_text(values[c], f"column '{c}' of {name} line {data.rows(name).index(row) + 2}")
            try:
                cells.append(pattern.format(**values))
            except (ValueError, TypeError) as error:
                raise TemplateError(f"cannot format {pattern} with {name} line {data.rows(name).index(row) + 2}: {error}")
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines)


class Figures:
    """Copies each figure once into OUT_DIR/figures under a name made from its run path."""

    def __init__(self, data, out_dir):
        self.data = data
        self.out_dir = out_dir

    def place(self, arguments):
        parts = [p.strip() for p in arguments.split("|", 1)]
        if len(parts) != 2 or not parts[1]:
            raise TemplateError("figure needs FILE | CAPTION")
        source = self.data.path(parts[0])
        target = os.path.join("figures", parts[0].replace("/", "_"))
        os.makedirs(os.path.join(self.out_dir, "figures"), exist_ok=True)
        shutil.copyfile(source, os.path.join(self.out_dir, target))
        return f"![{parts[1]}]({target})"


def expand(text, data, figures):
    """`text` with its placeholders filled, and the (start, end) spans of the filled parts."""

    def fill(match):
        kind, _, arguments = match.group(1).strip().partition(" ")
        if kind == "value":
            return value_placeholder(data, arguments)
        if kind == "table":
            return table_placeholder(data, arguments)
        if kind == "include":
            with open(data.path(arguments.strip())) as f:
                return f.read().strip()
        if kind == "figure":
            return figures.place(arguments)
        raise TemplateError(f"unknown placeholder '{kind}' (value, table, include, figure, if/else/end)")

    pieces, spans, end = [], [], 0
    for match in PLACEHOLDER.finditer(text):
        pieces.append(text[end:match.start()])
        start = sum(len(p) for p in pieces)
        pieces.append(fill(match))
        spans.append((start, start + len(pieces[-1])))
        end = match.end()
    pieces.append(text[end:])
    return "".join(pieces), spans


def split_lines(text, spans):
    """(line, spans within the line) for each line of `text`."""
    lines, offset = [], 0
    for line in text.split("\n"):
        inside = [(max(a, offset) - offset, min(b, offset + len(line)) - offset) for a, b in spans
                  if a < offset + len(line) and b > offset]
        lines.append((line, inside))
        offset += len(line) + 1
    return lines


def choose_branches(lines, exists, optional=None):
    """The (line number, text) pairs of the branches that apply; exists(PATH) decides an {{if}}.
    With `optional` (the run's outputs that may be missing), an {{if}} on any other path is an error."""
    kept, state = [], None  # state: None outside a condition, else [condition holds, in else, line of the if]
    for number, line in lines:
        condition = CONDITION.match(line)
        if condition:
            word = condition.group(1)
            if word.startswith("if "):
                path = word[3:].strip()
                if state is not None:
                    raise TemplateError(f"{number}: nested {{{{if}}}} is not supported")
                if optional is not None and os.path.normpath(path) not in map(os.path.normpath, optional):
                    raise TemplateError(f"{number}: {{{{if {path}}}}}: {path} is not an output the run may leave out "
                                        f"(make_report.py --optional: {', '.join(optional) or 'none'})")
                state = [exists(path), False, number]
            elif state is None:
                raise TemplateError(f"{number}: {{{{{word}}}}} without {{{{if}}}}")
            elif word == "else":
                state[1] = True
            else:
                state = None
            continue
        if state is None or state[0] != state[1]:
            kept.append((number, line))
    if state is not None:
        raise TemplateError(f"{state[2]}: {{{{if}}}} without {{{{end}}}}")
    return kept


def prose_words(lines):
    """Words of the prose: outside placeholders, tables, code blocks, headings and figures."""
    count, in_code = 0, False
    for _, line in lines:
        if line.startswith("```"):
            in_code = not in_code
            continue
        stripped = line.strip()
        if in_code or stripped.startswith(("|", "#", "<!--")):
            continue
        count += len(re.findall(r"[A-Za-zÀ-ÿ][\w'’-]*", PLACEHOLDER.sub(" ", stripped)))
    return count


def render(data_root, template_dir, out_path, optional=()):
    """The report's text, its prose word count and, for each of its lines, where it came from:
    {"template": path, "line": number (null for the blank line between templates), "filled": [[start, end], ...]}."""
    data = RunData(data_root)
    figures = Figures(data, os.path.dirname(os.path.abspath(out_path)))
    names = sorted(n for n in os.listdir(template_dir) if n.endswith(".md"))
    if not names:
        raise TemplateError(f"no *.md template in {template_dir}")
    lines, sources, words = [], [], 0
    for name in names:
        path = os.path.join(template_dir, name)
        with open(path) as f:
            numbered = list(enumerate(f.read().split("\n"), start=1))
        try:
            kept = choose_branches(numbered, lambda name: os.path.exists(os.path.join(data_root, name)), optional)
        except TemplateError as error:
            raise TemplateError(f"{path}:{error}")
        words += prose_words(kept)
        for number, line in kept:
            try:
                text, spans = expand(line, data, figures)
            except TemplateError as error:
                raise TemplateError(f"{path}:{number}: {error}")
            for piece, filled in split_lines(text, spans):
                lines.append(piece)
                sources.append({"template": os.path.abspath(path), "line": number, "filled": filled})
        lines.append("")
        sources.append({"template": os.path.abspath(path), "line": None, "filled": []})
    while lines and not lines[-1].strip():
        lines.pop()
        sources.pop()
    return "\n".join(lines) + "\n", words, sources


def sources_path(report_path):
    """Where the report's sources (render()'s third result) are written: REPORT.sources.json beside REPORT.md."""
    return os.path.splitext(report_path)[0] + ".sources.json"


def write_atomically(path, text):
    temporary = path + ".partial"
    with open(temporary, "w") as f:
        f.write(text)
    os.replace(temporary, path)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--data", required=True, help="the run's output directory")
    parser.add_argument("--templates", required=True, help="folder of the *.md templates")
    parser.add_argument("--out", required=True, help="the report to write (figures go beside it)")
    parser.add_argument("--optional", action="append", default=[], metavar="PATH",
                        help="an output the run may leave out (a path under DATA); {{if}} may test only these")
    parser.add_argument("--words", help="allowed prose word count, MIN-MAX")
    args = parser.parse_args()
    try:
        text, words, sources = render(args.data, args.templates, args.out, args.optional)
    except TemplateError as error:
        sys.exit(f"make_report: {error}")
    write_atomically(sources_path(args.out), json.dumps(sources, indent=0) + "\n")
    write_atomically(args.out, text)
    print(f"make_report: wrote {args.out} ({words} words of prose)")
    if args.words:
        low, high = (int(v) for v in args.words.split("-"))
        if not low <= words <= high:
            sys.exit(f"make_report: {words} words of prose, outside {low}-{high}")


if __name__ == "__main__":
    main()
