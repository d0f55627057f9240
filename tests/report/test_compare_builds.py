# SPDX-License-Identifier: GPL-2.0-or-later
"""Tests of tools/report/compare_builds.py's comparison, on hand-made CSV files: the measured
timing columns are blanked and nothing else, the first difference is named by row and column,
and a timing-like column nobody decided on stops the script.

Run by ctest (`report_tools`) with Debian's /usr/bin/python3; ctest compare_builds runs the
whole script on the build compared with itself.
"""

import os
import sys
import tempfile
import unittest

SOURCE = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(SOURCE, "tools", "report"))

import compare_builds  # noqa: E402

STEPS = ("step,t,found,detect_ms,err_max_px,tau_ms\n"
         "0,0,1,0.57,0,3\n"
         "1,0.05,1,0.63,46.86212655,3\n")


class Compare(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()

    def tearDown(self):
        self.tmp.cleanup()

    def verdict(self, base, new):
        paths = []
        for name, text in (("base.csv", base), ("new.csv", new)):
            paths.append(os.path.join(self.tmp.name, name))
            with open(paths[-1], "w", newline="") as f:
                f.write(text)
        return compare_builds.compare(*paths)

    def test_measured_times_are_blanked_and_nothing_else(self):
        self.assertEqual(self.verdict(STEPS, STEPS.replace("0.57", "0.91").replace("0.63", "12.5")), "identical")
        self.assertEqual(self.verdict(STEPS, STEPS.replace("1,0.63", "0,0.63")),
                         "differs: row 3, column found: base '1', new '0'")
        # tau_ms is the --tau the runs fix, not a measurement.
        self.assertEqual(self.verdict(STEPS, STEPS.replace("46.86212655,3", "46.86212655,4")),
                         "differs: row 3, column tau_ms: base '3', new '4'")

    def test_the_first_difference_is_named(self):
        self.assertEqual(self.verdict(STEPS, STEPS.replace("46.86212655", "46.86212656")),
                         "differs: row 3, column err_max_px: base '46.86212655', new '46.86212656'")
        self.assertEqual(self.verdict(STEPS, STEPS.replace("err_max_px", "err_px")),
                         "differs: row 1, column err_max_px: base 'err_max_px', new 'err_px'")
        self.assertEqual(self.verdict(STEPS, STEPS + "2,0.1,1,0.6,40,3\n"), "differs: 3 rows in base, 4 in new")
        self.assertEqual(self.verdict(STEPS, STEPS.replace("\n", "\r\n")),
                         "differs: row 1: line end '\\n' in base, '\\r\\n' in new")
        self.assertEqual(self.verdict(STEPS, STEPS.replace("3\n", "3,\n", 1)),
                         "differs: row 2: 6 fields in base, 7 in new")

    def test_quoted_fields_are_one_field_byte_for_byte(self):
        detections = 'frame,found,ms,cx\n"a,b.png",1,0.5,10.25\n"say ""hi"".png",1,0.7,11\n'
        self.assertEqual(self.verdict(detections, detections.replace("0.7", "0.8")), "identical")
        self.assertEqual(self.verdict(detections, detections.replace('"a,b.png"', '"a,c.png"')),
                         "differs: row 2, column frame: base '\"a,b.png\"', new '\"a,c.png\"'")
        self.assertEqual(self.verdict(detections, detections.replace("10.25", "10.250")),
                         "differs: row 2, column cx: base '10.25', new '10.250'")

    def test_a_timing_like_column_nobody_decided_on_stops_the_script(self):
        with self.assertRaises(SystemExit) as stopped:
            self.verdict("frame,render_ms\na,1\n", "frame,render_ms\na,2\n")
        self.assertIn("column 'render_ms' looks like a timing", str(stopped.exception))

    def test_a_broken_record_is_named(self):
        with self.assertRaises(SystemExit) as stopped:
            self.verdict('a,b\n"x"y,1\n', 'a,b\n"x"y,1\n')
        self.assertIn("base.csv:2: not a CSV record", str(stopped.exception))


if __name__ == "__main__":
    unittest.main()
