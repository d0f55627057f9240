#!/usr/bin/env python3
"""Builds out/report/REPORT.md from the prose templates in docs/report/*.md.

usage: make_report.py --templates DIR --results DIR --out DIR
       make_report.py --check-templates DIR

Templates are Markdown with placeholders that only the run's own results fill:
  {{table:NAME}}             the Markdown file RESULTS/tables/NAME.md
  {{value:NAME}}             the value of NAME in RESULTS/values.csv (columns name,value)
  {{figure:PATH|caption}}    the PNG RESULTS/PATH, copied to OUT/figures/, as an image
The report fails (exit 1) when a placeholder cannot be filled or a figure is missing, so a
report with a hole or a stale number is never written. It prints the prose word count
(templates without placeholders, tables and code), which must be 2000-4000.
"""

import argparse
import csv
import os
import re
import shutil
import sys

PLACEHOLDER = re.compile(r"\{\{(table|value|figure):([^}|]+)(?:\|([^}]*))?\}\}")
ANY_BRACES = re.compile(r"\{\{.*?\}\}")
WORDS_MIN, WORDS_MAX = 2000, 4000


def templates_in(directory):
    names = sorted(n for n in os.listdir(directory) if n.endswith(".md"))
    if not names:
        raise SystemExit(f"make_report: no templates (*.md) in {directory}")
    return [(n, open(os.path.join(directory, n)).read()) for n in names]


def prose_words(text):
    """Words a reader reads as prose: no placeholders, tables, code blocks or image links."""
    text = re.sub(r"```.*?```", " ", text, flags=re.S)
    text = PLACEHOLDER.sub(" ", text)
    lines = [l for l in text.splitlines() if not l.lstrip().startswith("|")]
    return len(re.findall(r"[A-Za-z0-9][A-Za-z0-9'’.,;:()\-/%]*", "\n".join(lines)))


def unknown_placeholders(text):
    known = {m.group(0) for m in PLACEHOLDER.finditer(text)}
    return [p for p in ANY_BRACES.findall(text) if p not in known]


def check_templates(directory):
    problems = []
    words = 0
    for name, text in templates_in(directory):
        words += prose_words(text)
        problems += [f"{name}: malformed placeholder {p}" for p in unknown_placeholders(text)]
    if not WORDS_MIN <= words <= WORDS_MAX:
        problems.append(f"prose has {words} words, expected {WORDS_MIN}-{WORDS_MAX}")
    return words, problems


def load_values(results):
    path = os.path.join(results, "values.csv")
    if not os.path.exists(path):
        return {}
    with open(path, newline="") as f:
        return {row["name"]: row["value"] for row in csv.DictReader(f)}


def fill(text, results, out, values, problems, source):
    def replace(match):
        kind, name, caption = match.group(1), match.group(2).strip(), (match.group(3) or "").strip()
        if kind == "table":
            path = os.path.join(results, "tables", name + ".md")
            if not os.path.exists(path):
                problems.append(f"{source}: table {name} was not produced ({path})")
                return match.group(0)
            return open(path).read().rstrip("\n")
        if kind == "value":
            if name not in values:
                problems.append(f"{source}: value {name} was not produced (values.csv)")
                return match.group(0)
            return values[name]
        path = os.path.join(results, name)
        if not os.path.exists(path):
            problems.append(f"{source}: figure {name} was not produced")
            return match.group(0)
        target = os.path.join("figures", name.replace("/", "__"))
        os.makedirs(os.path.join(out, "figures"), exist_ok=True)
        shutil.copyfile(path, os.path.join(out, target))
        return f"![{caption}]({target})"

    return PLACEHOLDER.sub(replace, text)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--templates")
    parser.add_argument("--results")
    parser.add_argument("--out")
    parser.add_argument("--check-templates", metavar="DIR")
    args = parser.parse_args()
    if args.check_templates:
        words, problems = check_templates(args.check_templates)
        for p in problems:
            print(f"make_report: {p}", file=sys.stderr)
        print(f"templates: {words} words of prose")
        sys.exit(1 if problems else 0)
    if not (args.templates and args.results and args.out):
        parser.error("--templates, --results and --out are required")
    words, problems = check_templates(args.templates)
    values = load_values(args.results)
    os.makedirs(args.out, exist_ok=True)
    parts = [fill(text, args.results, args.out, values, problems, name) for name, text in templates_in(args.templates)]
    report = "\n\n".join(parts)
    problems += [f"unfilled placeholder {p}" for p in ANY_BRACES.findall(report)]
    for figure in re.findall(r"!\[[^\]]*\]\(([^)]+)\)", report):
        if not os.path.exists(os.path.join(args.out, figure)):
            problems.append(f"figure {figure} is referenced but missing")
    if problems:
        for p in problems:
            print(f"make_report: {p}", file=sys.stderr)
        sys.exit(1)
    partial = os.path.join(args.out, "REPORT.md.partial")
    with open(partial, "w") as f:
        f.write(report + "\n")
    os.replace(partial, os.path.join(args.out, "REPORT.md"))
    print(f"wrote {os.path.join(args.out, 'REPORT.md')}: {words} words of prose")


if __name__ == "__main__":
    main()
