#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-or-later
"""CSV of a GoogleTest run from its JSON output (--gtest_output=json:FILE).

Columns: suite,test,result,time_ms (result: passed, failed or skipped). Exits 1 when a test
failed, after writing the file, so a broken check never reaches the report silently.
"""

import argparse
import csv
import json
import sys


def result_of(test):
    if test.get("failures"):
        return "failed"
    if test.get("result") == "SKIPPED" or test.get("status") == "NOTRUN":
        return "skipped"
    return "passed"


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("results", metavar="RESULTS.json", help="GoogleTest JSON output")
    parser.add_argument("out", metavar="OUT.csv", help="CSV to write")
    args = parser.parse_args()
    with open(args.results) as f:
        results = json.load(f)
    rows = []
    for suite in results["testsuites"]:
        for test in suite["testsuite"]:
            rows.append([suite["name"], test["name"], result_of(test), float(test["time"].rstrip("s")) * 1e3])
    with open(args.out, "w", newline="") as f:
        writer = csv.writer(f)
        writer.writerow(["suite", "test", "result", "time_ms"])
        writer.writerows(rows)
    failed = [f"{s}.{t}" for s, t, r, _ in rows if r == "failed"]
    if failed:
        sys.exit(f"gtest_table: failed: {', '.join(failed)}")


if __name__ == "__main__":
    main()
