"""Tests of the report generator (tools/make_report.py) and checker (tools/check_report.py).

Run by ctest (`report_tools`) with Debian's /usr/bin/python3. The generator is checked on a
small hand-made run directory whose values are known, then the project's own templates are
checked for syntax and length without running any experiment.
"""

import os
import re
import subprocess
import sys
import tempfile
import unittest

SOURCE = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
TOOLS = os.path.join(SOURCE, "tools")
sys.path.insert(0, TOOLS)

import check_report  # noqa: E402
import make_report  # noqa: E402

RUNS_CSV = """marker,motion,dt,rms_err_px,lost_frames,note
color,fast,0.05,14.25,0,
color,fast,0.10,14.5,0,
texture,fast,0.05,20,2,slow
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
        write(os.path.join(self.data, "loop", "table.md"), "| a |\n|---|\n| 1 |\n")
        write(os.path.join(self.data, "loop", "error.png"), PNG, "wb")

    def tearDown(self):
        self.tmp.cleanup()

    def render(self, template):
        write(os.path.join(self.templates, "10_only.md"), template)
        text, words = make_report.render(self.data, self.templates, self.out)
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
        }
        for template, reason in cases.items():
            with self.subTest(template=template):
                with self.assertRaises(make_report.TemplateError) as raised:
                    self.render("prose\n" + template + "\n")
                self.assertIn(reason, str(raised.exception))
                if "{{if" not in template:
                    self.assertIn("10_only.md:2:", str(raised.exception))


class Checker(unittest.TestCase):
    def test_leftover_placeholder_and_missing_figure_are_reported(self):
        with tempfile.TemporaryDirectory() as root:
            write(os.path.join(root, "figures", "ok.png"), PNG, "wb")
            good = os.path.join(root, "good.md")
            write(good, "text ![fine](figures/ok.png)\n")
            self.assertEqual(check_report.problems(good), [])
            bad = os.path.join(root, "bad.md")
            write(bad, "left {{value x | * | count}}\n![gone](figures/gone.png)\n")
            found = check_report.problems(bad)
            self.assertEqual(len(found), 2)
            self.assertIn("bad.md:1: unfilled placeholder", found[0])
            self.assertIn("bad.md:2: figure figures/gone.png does not exist", found[1])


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

    def test_prose_is_2000_to_4000_words_with_and_without_the_course_data(self):
        for course_data in (True, False):
            words = sum(make_report.prose_words(make_report.choose_branches(lines, lambda path: course_data))
                        for _, lines in self.template_lines())
            with self.subTest(course_data=course_data):
                self.assertGreaterEqual(words, 2000)
                self.assertLessEqual(words, 4000)


class CommandLine(unittest.TestCase):
    def test_generator_exits_non_zero_with_one_line_on_a_bad_template(self):
        with tempfile.TemporaryDirectory() as root:
            write(os.path.join(root, "t", "a.md"), "{{value nothing.csv | * | count}}\n")
            result = subprocess.run([sys.executable, os.path.join(TOOLS, "make_report.py"), "--data", root,
                                     "--templates", os.path.join(root, "t"), "--out", os.path.join(root, "r.md")],
                                    capture_output=True, text=True)
            self.assertNotEqual(result.returncode, 0)
            self.assertEqual(len(result.stderr.strip().split("\n")), 1)
            self.assertIn("a.md:1:", result.stderr)
            self.assertFalse(os.path.exists(os.path.join(root, "r.md")))


if __name__ == "__main__":
    unittest.main()
