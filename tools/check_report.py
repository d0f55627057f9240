#!/usr/bin/env python3
"""Checks a generated report: no placeholder left unfilled, every referenced figure present.

Exit status 0 when the report is complete; otherwise one line per problem (line number and
what is wrong) and exit status 1.
"""

import argparse
import os
import re
import sys

IMAGE = re.compile(r"!\[[^\]]*\]\(([^)\s]+)\)")


def problems(path):
    found = []
    base = os.path.dirname(os.path.abspath(path))
    with open(path) as f:
        for number, line in enumerate(f, start=1):
            if "{{" in line or "}}" in line:
                found.append(f"{path}:{number}: unfilled placeholder: {line.strip()}")
            for target in IMAGE.findall(line):
                if not os.path.isfile(os.path.join(base, target)):
                    found.append(f"{path}:{number}: figure {target} does not exist")
    return found


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("report", metavar="REPORT.md", help="the generated report")
    args = parser.parse_args()
    found = problems(args.report)
    for problem in found:
        print(problem, file=sys.stderr)
    if found:
        sys.exit(1)
    print(f"check_report: {args.report}: every placeholder filled, every figure present")


if __name__ == "__main__":
    main()
