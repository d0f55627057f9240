#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-or-later
"""Runs every real-data test (a GoogleTest case of tests/**/test_*.cpp that uses VSERVO_REQUIRE_SHARED)
against fake copies of ../shared/data and checks that none of them passes or skips quietly:

  absent         no data folder: every test skips; with VSERVO_REQUIRE_SHARED_DATA=1 every test fails
  empty          an empty data folder: every test fails naming a path in it
  headers_only   the ground-truth CSVs hold their header line only: every test fails naming a path in it
  empty_folders  the frame folders hold no frame: every test fails naming a path in it

The last two are made from the real ../shared/data (its frames, ground truth and marker
artwork by symbolic link; nothing else, so tests of the motion files fail there too). Without
the real data they are left out: exit status 77 (ctest: skipped), or a failure when
VSERVO_REQUIRE_SHARED_DATA=1.

usage: fake_shared_data.py VSERVO_TESTS_BINARY
"""

import glob
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile

TESTS = os.path.dirname(os.path.abspath(__file__))
SOURCE = os.path.dirname(TESTS)
TEST_CASE = re.compile(r"^TEST(?:_F|_P)?\((\w+),\s*(\w+)\)", re.M)
SKIPPED = 77


def real_data_tests():
    """Suite.Name of every test whose body uses VSERVO_REQUIRE_SHARED."""
    found = []
    for path in sorted(glob.glob(os.path.join(TESTS, "**", "test_*.cpp"), recursive=True)):
        with open(path) as f:
            text = f.read()
        starts = list(TEST_CASE.finditer(text))
        for k, match in enumerate(starts):
            body = text[match.end():starts[k + 1].start() if k + 1 < len(starts) else len(text)]
            if "VSERVO_REQUIRE_SHARED(" in body:
                found.append(f"{match.group(1)}.{match.group(2)}")
    return found


def real_data_dir():
    """The rule of tests/support/SharedData.h: $VSERVO_SHARED_DATA when set and not empty, else ../shared/data."""
    return os.environ.get("VSERVO_SHARED_DATA") or os.path.join(os.path.dirname(SOURCE), "shared", "data")


def hollow_copy(real, fake, hollow_ground_truth):
    """real/ and markers/ of `real` in `fake`: ground-truth CSVs cut to their header line, or
    frame folders emptied; everything else linked."""
    os.makedirs(os.path.join(fake, "real", "ground_truth"))
    os.symlink(os.path.join(real, "markers"), os.path.join(fake, "markers"))
    for entry in sorted(os.listdir(os.path.join(real, "real"))):
        source, target = os.path.join(real, "real", entry), os.path.join(fake, "real", entry)
        if entry == "ground_truth":
            for csv in os.listdir(source):
                if not hollow_ground_truth:
                    os.symlink(os.path.join(source, csv), os.path.join(target, csv))
                    continue
                with open(os.path.join(source, csv)) as f, open(os.path.join(target, csv), "w") as out:
                    out.write(f.readline())
        elif os.path.isdir(source) and not hollow_ground_truth:
            os.makedirs(target)
        else:
            os.symlink(source, target)


def run_tests(binary, tests, data, required, scratch):
    """{Suite.Name: (result, [failure messages])} of running `tests` with VSERVO_SHARED_DATA=data."""
    report = os.path.join(scratch, "result.json")
    if os.path.exists(report):
        os.remove(report)
    env = dict(os.environ, VSERVO_SHARED_DATA=data)
    env.pop("VSERVO_REQUIRE_SHARED_DATA", None)
    if required:
        env["VSERVO_REQUIRE_SHARED_DATA"] = "1"
    subprocess.run([binary, "--gtest_filter=" + ":".join(tests), "--gtest_output=json:" + report], env=env,
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=False)
    with open(report) as f:
        suites = json.load(f)["testsuites"]
    return {f"{suite['name']}.{case['name']}": (case.get("result", ""), [x["failure"] for x in case.get("failures", [])])
            for suite in suites for case in suite["testsuite"]}


def problems_of(variant, results, tests, expect):
    """Lines naming every test that did not behave as `expect` says: 'skip' or a text its failure names."""
    found = []
    for test in tests:
        if test not in results:
            found.append(f"{variant}: {test} did not run")
            continue
        result, failures = results[test]
        if expect == "skip":
            if result != "SKIPPED" or failures:
                found.append(f"{variant}: {test} did not skip ({result}; {' '.join(failures)[:300]})")
        elif not failures:
            found.append(f"{variant}: {test} did not fail ({result})")
        elif not any(expect in failure for failure in failures):
            found.append(f"{variant}: {test} failed without naming {expect}: {failures[0][:300]}")
    return found


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    binary = sys.argv[1]
    tests = real_data_tests()
    if len(tests) < 10:
        sys.exit(f"fake_shared_data: only {len(tests)} real-data tests found in {TESTS}: {tests}")
    required = os.environ.get("VSERVO_REQUIRE_SHARED_DATA") == "1"
    scratch = os.path.join(tempfile.gettempdir(), "vservo-fake_shared_data")
    shutil.rmtree(scratch, ignore_errors=True)
    os.makedirs(os.path.join(scratch, "empty"))
    absent, empty = os.path.join(scratch, "absent"), os.path.join(scratch, "empty")
    problems = problems_of("absent", run_tests(binary, tests, absent, False, scratch), tests, "skip")
    problems += problems_of("absent, required", run_tests(binary, tests, absent, True, scratch), tests,
                            "VSERVO_REQUIRE_SHARED_DATA=1")
    problems += problems_of("empty", run_tests(binary, tests, empty, False, scratch), tests, empty)
    real = real_data_dir()
    with_real_data = os.path.isdir(os.path.join(real, "real"))
    if with_real_data:
        for variant, hollow_ground_truth in (("headers_only", True), ("empty_folders", False)):
            fake = os.path.join(scratch, variant)
            hollow_copy(real, fake, hollow_ground_truth)
            problems += problems_of(variant, run_tests(binary, tests, fake, False, scratch), tests, fake)
    for problem in problems:
        print(problem)
    variants = "absent, empty" + (", headers_only, empty_folders" if with_real_data else "")
    if problems:
        sys.exit(f"fake_shared_data: {len(problems)} real-data tests passed or skipped quietly ({variants})")
    print(f"fake_shared_data: {len(tests)} real-data tests, each skipped without the data, failed when it was "
          f"required, and failed naming what is missing against every fake ({variants})")
    if not with_real_data:
        print(f"fake_shared_data: {real}/real not found: headers_only and empty_folders not run")
        sys.exit(1 if required else SKIPPED)


if __name__ == "__main__":
    main()
