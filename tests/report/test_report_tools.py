# SPDX-License-Identifier: GPL-2.0-or-later
"""Tests of the report generator (tools/report/make_report.py) and checker (tools/report/check_report.py).

Run by ctest (`report_tools`) with Debian's /usr/bin/python3. The generator is checked on a
small hand-made run directory whose values are known, then the project's own templates are
checked for syntax and length without running any experiment.
"""

import json
import os
import re
import subprocess
import sys
import tempfile
import unittest

SOURCE = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
TOOLS = os.path.join(SOURCE, "tools", "report")
sys.path.insert(0, TOOLS)

import check_report  # noqa: E402
import make_report  # noqa: E402

RUNS_CSV = """marker,motion,dt,rms_err_px,lost_frames,note
color,fast,0.05,14.25,0,
color,fast,0.10,14.5,0,
texture,fast,0.05,20,2,slow
"""

# What a broken run writes: a NaN, an infinity, a row of nothing.
BAD_CSV = """marker,err_px,ms
color,nan,1.5
texture,2.5,inf
apriltag,,
"""

# A 1x1 PNG: the generator copies figures, it does not decode them.
PNG = bytes.fromhex("89504e470d0a1a0a0000000d4948445200000001000000010806000000"
                    "1f15c4890000000d49444154789c6360000002000154a24f5d0000000049454e44ae426082")


def write(path, text, mode="w"):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, mode) as f:
        f.write(text)


class Generator(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        root = self.tmp.name
        self.data = os.path.join(root, "data")
        self.templates = os.path.join(root, "templates")
        self.out = os.path.join(root, "report", "REPORT.md")
        os.makedirs(os.path.dirname(self.out))
        write(os.path.join(self.data, "loop", "runs.csv"), RUNS_CSV)
        write(os.path.join(self.data, "loop", "bad.csv"), BAD_CSV)
        write(os.path.join(self.data, "loop", "empty.csv"), "marker,err_px\n")
        write(os.path.join(self.data, "loop", "table.md"), "| a |\n|---|\n| 1 |\n")
        write(os.path.join(self.data, "loop", "error.png"), PNG, "wb")

    def tearDown(self):
        self.tmp.cleanup()

    def render(self, template, optional=("loop/missing.csv", "loop/runs.csv")):
        write(os.path.join(self.templates, "10_only.md"), template)
        text, words, _ = make_report.render(self.data, self.templates, self.out, optional)
        return text, words

    def test_values_select_rows_numerically_and_aggregate(self):
        text, _ = self.render(
            "a {{value loop/runs.csv | marker=color, dt=0.1 | rms_err_px | .1f}} "
            "b {{value loop/runs.csv | marker=color | max(rms_err_px) | .2f}} "
            "c {{value loop/runs.csv | * | count}} "
            "d {{value loop/runs.csv | note= | sum(lost_frames) | d}} "
            "e {{value loop/runs.csv | marker=texture | note}}\n")
        self.assertEqual(text.strip(), "a 14.5 b 14.50 c 3 d 0 e slow")

    def test_table_formats_each_matching_row(self):
        text, _ = self.render("{{table loop/runs.csv | motion=fast | Marker={marker}; RMS={rms_err_px:.1f}; "
                              "Lost={lost_frames}; Note={note}}}\n")
        self.assertEqual(text.strip().split("\n"), [
            "| Marker | RMS | Lost | Note |", "|---|---|---|---|",
            "| color | 14.2 | 0 | — |", "| color | 14.5 | 0 | — |", "| texture | 20.0 | 2 | slow |"])

    def test_include_figure_and_conditions(self):
        text, _ = self.render("{{include loop/table.md}}\n{{figure loop/error.png | the error}}\n"
                              "{{if loop/runs.csv}}\nyes\n{{else}}\nno\n{{end}}\n"
                              "{{if loop/missing.csv}}\nshown\n{{end}}\n")
        self.assertIn("| 1 |", text)
        self.assertIn("![the error](figures/loop_error.png)", text)
        self.assertTrue(os.path.isfile(os.path.join(os.path.dirname(self.out), "figures", "loop_error.png")))
        self.assertIn("yes", text)
        self.assertNotIn("no", text.split())
        self.assertNotIn("shown", text)

    def test_prose_words_leave_out_placeholders_tables_code_and_headings(self):
        _, words = self.render("# A heading\nOne two {{value loop/runs.csv | * | count}} three.\n"
                               "| not | prose |\n```\nnot prose\n```\nfour\n")
        self.assertEqual(words, 4)

    def test_problems_name_template_line_and_cause(self):
        cases = {
            "{{value loop/none.csv | * | count}}": "does not exist",
            "{{value loop/runs.csv | marker=apriltag | rms_err_px}}": "no row",
            "{{value loop/runs.csv | marker=color | rms_err_px}}": "2 rows",
            "{{value loop/runs.csv | marker=color, dt=0.05 | speed}}": "no column 'speed'",
            "{{value loop/runs.csv | marker=texture | marker | .1f}}": "not a number",
            "{{value loop/runs.csv | * | mode(dt)}}": "unknown aggregate",
            "{{figure loop/none.png | x}}": "does not exist",
            "{{plot loop/runs.csv}}": "unknown placeholder",
            "{{if loop/runs.csv}}\nno end": "without {{end}}",
            # A NaN or an infinity, read or aggregated, printed or formatted.
            "{{value loop/bad.csv | marker=color | err_px}}": "nan, not a finite number",
            "{{value loop/bad.csv | marker=color | err_px | .2f}}": "nan, not a finite number",
            "{{value loop/bad.csv | marker=texture | ms}}": "inf, not a finite number",
            "{{value loop/bad.csv | marker=color | max(err_px) | .1f}}": "not a finite number",
            "{{value loop/bad.csv | marker=color | min(err_px) | .1f}}": "not a finite number",
            "{{value loop/bad.csv | marker=texture | sum(ms) | .1f}}": "not a finite number",
            "{{table loop/bad.csv | marker=color | E={err_px:.1f}}}": "loop/bad.csv line 2",
            "{{table loop/bad.csv | * | T={ms}}}": "inf, not a finite number",
            # An empty cell, and a selection of no row for every aggregate, count included.
            "{{value loop/bad.csv | marker=apriltag | ms}}": "is empty",
            "{{value loop/runs.csv | marker=apriltag | count}}": "no row",
            "{{value loop/runs.csv | marker=apriltag | sum(lost_frames)}}": "no row",
            "{{value loop/empty.csv | * | count}}": "has no rows",
            "{{value loop/empty.csv | * | max(err_px)}}": "has no rows",
            "{{table loop/empty.csv | * | M={marker}}}": "has no rows",
            # An {{if}} on a path the run never writes (misspelled): an error, not the else branch.
            "{{if loop/runs.cvs}}\nyes\n{{else}}\nno\n{{end}}": "not an output the run may leave out",
        }
        for template, reason in cases.items():
            with self.subTest(template=template):
                with self.assertRaises(make_report.TemplateError) as raised:
                    self.render("prose\n" + template + "\n")
                self.assertIn(reason, str(raised.exception))
                self.assertIn("10_only.md:2:", str(raised.exception))

    def test_an_if_may_test_only_the_outputs_declared_optional(self):
        text, _ = self.render("{{if loop/runs.csv}}\nyes\n{{end}}\n", optional=["loop/runs.csv"])
        self.assertEqual(text.strip(), "yes")
        for path in ("loop", "loop/runs.cvs", "loops/runs.csv"):
            with self.subTest(path=path), self.assertRaises(make_report.TemplateError):
                self.render(f"{{{{if {path}}}}}\nyes\n{{{{end}}}}\n", optional=["loop/runs.csv"])

    def test_sources_name_each_lines_template_line_and_filled_spans(self):
        write(os.path.join(self.templates, "10_only.md"),
              "Section 2: {{value loop/runs.csv | * | count}} runs\n{{include loop/table.md}}\n")
        text, _, sources = make_report.render(self.data, self.templates, self.out)
        lines = text.split("\n")[:-1]
        self.assertEqual(lines[0], "Section 2: 3 runs")
        self.assertEqual(len(sources), len(lines))
        self.assertEqual(sources[0]["line"], 1)
        self.assertTrue(sources[0]["template"].endswith("10_only.md"))
        self.assertEqual(sources[0]["filled"], [(11, 12)])
        self.assertEqual([s["line"] for s in sources[1:4]], [2, 2, 2])
        self.assertEqual(sources[3]["filled"], [(0, len("| 1 |"))])


class Checker(unittest.TestCase):
    """check_report on reports make_report wrote from a small run, then spoilt by hand."""

    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        root = self.tmp.name
        self.data, self.templates = os.path.join(root, "data"), os.path.join(root, "templates")
        self.report = os.path.join(root, "report", "REPORT.md")
        os.makedirs(os.path.dirname(self.report))
        write(os.path.join(self.data, "loop", "runs.csv"), RUNS_CSV)
        write(os.path.join(self.data, "loop", "error.png"), PNG, "wb")
        write(os.path.join(self.data, "loop", "table.md"), "| a | b |\n|---|---|\n| 1 | 2.5 |\n")
        write(os.path.join(self.templates, "10_a.md"),
              "# 1 Runs\nSection 2 lists {{value loop/runs.csv | * | count}} runs at 5 px.\n"
              "{{figure loop/error.png | the error}}\n{{include loop/table.md}}\n")
        write(os.path.join(self.templates, "20_b.md"), "RMS {{value loop/runs.csv | marker=texture | rms_err_px}} px.\n"
              "Slower {{value loop/runs.csv | marker=color, dt=0.10 | rms_err_px}} px.\n")

    def tearDown(self):
        self.tmp.cleanup()

    def generate(self):
        text, _, sources = make_report.render(self.data, self.templates, self.report)
        write(self.report, text)
        write(make_report.sources_path(self.report), json.dumps(sources))
        return text

    def spoil(self, old, new):
        text = self.generate()
        self.assertIn(old, text)
        write(self.report, text.replace(old, new, 1))
        return check_report.problems(self.report)

    def test_a_generated_report_passes(self):
        self.generate()
        self.assertEqual(check_report.problems(self.report), [])

    def test_leftover_placeholder_and_missing_figure_are_reported(self):
        found = self.spoil("![the error](figures/loop_error.png)", "![gone](figures/gone.png) {{value x | * | count}}")
        self.assertEqual(len(found), 2)
        self.assertIn("REPORT.md:3: unfilled placeholder", found[0])
        self.assertIn("REPORT.md:3: figure figures/gone.png does not exist", found[1])

    def test_a_number_neither_filled_nor_typed_in_the_template_is_reported(self):
        found = self.spoil("at 5 px", "at 6 px")
        self.assertEqual(len(found), 1)
        self.assertIn("REPORT.md:2: 6 was not filled from the run and is not typed in ", found[0])
        self.assertIn("10_a.md:2", found[0])
        self.assertEqual(len(self.spoil("RMS 20 px.", "RMS 20 px, 3 runs.")), 1)

    def test_filled_nan_inf_and_empty_cells_are_reported(self):
        # Spoilt in place, the same length, so that the filled spans of REPORT.sources.json still
        # cover them: a filled value, a cell of an included table.
        for old, new, reason in (("Slower 14.5 px", "Slower -inf px", "REPORT.md:10: '-inf', filled from the run, is not"),
                                 ("| 1 | 2.5 |", "| 1 | nan |", "REPORT.md:6: 'nan', filled from the run, is not"),
                                 ("| 1 | 2.5 |", "| 1 | Inf |", "REPORT.md:6: 'Inf', filled from the run, is not"),
                                 ("| 1 | 2.5 |", "| 1 |     |", "REPORT.md:6: empty table cell")):
            with self.subTest(new=new):
                found = self.spoil(old, new)
                self.assertTrue(any(reason in problem for problem in found), found)

    def test_prose_may_name_nan_and_infinities(self):
        # The report's own prose describes these checks (docs/FILES.md, included): words, not values.
        write(os.path.join(self.data, "FILES.md"), "stops when a value holds a NaN, an infinity or `inf`;\n"
              "no `nan`, `inf` or empty table cell is left\n")
        write(os.path.join(self.templates, "30_c.md"), "No NaN, -inf or infinity is typed here.\n{{include FILES.md}}\n")
        self.assertIn("holds a NaN, an infinity", self.generate())
        self.assertEqual(check_report.problems(self.report), [])

    def test_a_report_without_its_sources_or_with_lines_added_is_reported(self):
        self.generate()
        os.remove(make_report.sources_path(self.report))
        self.assertIn("REPORT.sources.json is missing", check_report.problems(self.report)[0])
        self.assertIn("edited after make_report.py", self.spoil("RMS 20 px.", "RMS 20 px.\nmore")[0])


class ProjectTemplates(unittest.TestCase):
    """docs/report as committed: every placeholder well-formed, prose within the word limits."""

    KINDS = {"value": (3, 4), "table": (3, 3), "include": (1, 1), "figure": (2, 2)}

    def template_lines(self):
        folder = os.path.join(SOURCE, "docs", "report")
        for name in sorted(os.listdir(folder)):
            if name.endswith(".md"):
                with open(os.path.join(folder, name)) as f:
                    yield name, list(enumerate(f.read().split("\n"), start=1))

    def test_placeholders_are_well_formed(self):
        for name, lines in self.template_lines():
            make_report.choose_branches(lines, lambda path: True)  # balanced if/else/end
            for number, line in lines:
                for body in make_report.PLACEHOLDER.findall(line):
                    kind, _, arguments = body.strip().partition(" ")
                    if kind in ("if", "else", "end"):
                        continue
                    with self.subTest(where=f"{name}:{number}"):
                        self.assertIn(kind, self.KINDS)
                        parts = 1 if kind == "include" else len(arguments.split("|", 2 if kind == "table" else 3))
                        low, high = self.KINDS[kind]
                        self.assertTrue(low <= parts <= high, f"{kind} with {parts} parts: {body}")
                        self.assertFalse(re.search(r"\.\./|^/", arguments.strip()), "paths are relative to the run")

    def test_every_if_tests_an_output_the_makefile_declares_optional(self):
        with open(os.path.join(SOURCE, "Makefile")) as f:
            optional = re.findall(r"--optional (\S+)", f.read())
        self.assertTrue(optional, "the Makefile's make_report.py call declares no --optional output")
        for name, lines in self.template_lines():
            with self.subTest(template=name):
                make_report.choose_branches(lines, lambda path: True, optional)

    def test_prose_is_2000_to_4000_words_with_and_without_the_course_data(self):
        for course_data in (True, False):
            words = sum(make_report.prose_words(make_report.choose_branches(lines, lambda path: course_data))
                        for _, lines in self.template_lines())
            with self.subTest(course_data=course_data):
                self.assertGreaterEqual(words, 2000)
                self.assertLessEqual(words, 4000)


class CommandLine(unittest.TestCase):
    def run_generator(self, root, template, *options):
        write(os.path.join(root, "t", "a.md"), template)
        return subprocess.run([sys.executable, os.path.join(TOOLS, "make_report.py"), "--data", root,
                               "--templates", os.path.join(root, "t"), "--out", os.path.join(root, "r.md"), *options],
                              capture_output=True, text=True)

    def test_generator_exits_non_zero_with_one_line_on_a_bad_template(self):
        with tempfile.TemporaryDirectory() as root:
            for template in ("{{value nothing.csv | * | count}}\n", "{{if detection/detecton.csv}}\nx\n{{end}}\n"):
                with self.subTest(template=template):
                    result = self.run_generator(root, template, "--optional", "detection/detection.csv")
                    self.assertNotEqual(result.returncode, 0)
                    self.assertEqual(len(result.stderr.strip().split("\n")), 1)
                    self.assertIn("a.md:1:", result.stderr)
                    self.assertFalse(os.path.exists(os.path.join(root, "r.md")))
                    self.assertFalse(os.path.exists(os.path.join(root, "r.sources.json")))

    def test_generator_writes_the_report_and_its_sources_and_the_checker_accepts_them(self):
        with tempfile.TemporaryDirectory() as root:
            write(os.path.join(root, "runs.csv"), RUNS_CSV)
            result = self.run_generator(root, "{{value runs.csv | * | count}} runs\n")
            self.assertEqual(result.returncode, 0, result.stderr)
            with open(os.path.join(root, "r.md")) as f:
                self.assertEqual(f.read(), "3 runs\n")
            self.assertTrue(os.path.isfile(os.path.join(root, "r.sources.json")))
            checked = subprocess.run([sys.executable, os.path.join(TOOLS, "check_report.py"), os.path.join(root, "r.md")],
                                     capture_output=True, text=True)
            self.assertEqual(checked.returncode, 0, checked.stderr)


if __name__ == "__main__":
    unittest.main()
