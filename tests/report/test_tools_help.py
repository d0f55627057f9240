# SPDX-License-Identifier: GPL-2.0-or-later
"""The scripts of tools/: each answers --help, tools/plot is what the commands run, nothing is unused.

Every script that runs as a command answers --help (exit status 0 and a usage line on standard
output, without touching any file); tools/plot holds the plot scripts the commands run and the
modules they import, nothing else (it is installed); every script of tools/report is run by the
Makefile, a docs page, a test or CMake, or imported by another tool.
"""

import glob
import os
import re
import subprocess
import sys
import unittest

SOURCE = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
PLOT = os.path.join(SOURCE, "tools", "plot")
REPORT = os.path.join(SOURCE, "tools", "report")
IMPORT = re.compile(r"^(?:from (\w+) import|import (\w+))", re.M)


def scripts(folder):
    return sorted(glob.glob(os.path.join(folder, "*.py")))


def text(path):
    with open(path, encoding="utf-8") as f:
        return f.read()


def commands():
    for path in scripts(PLOT) + scripts(REPORT):
        if 'if __name__ == "__main__":' in text(path):
            yield path


def imported_modules(paths):
    return {a or b for path in paths for a, b in IMPORT.findall(text(path))}


def project_files(*patterns):
    return [path for pattern in patterns for path in glob.glob(os.path.join(SOURCE, pattern), recursive=True)]


class ToolsHelp(unittest.TestCase):
    def test_every_command_answers_help(self):
        found = list(commands())
        self.assertGreater(len(found), 10)
        for path in found:
            with self.subTest(tool=os.path.relpath(path, SOURCE)):
                result = subprocess.run([sys.executable, path, "--help"], capture_output=True, text=True,
                                        cwd=os.path.dirname(path), timeout=60)
                self.assertEqual(result.returncode, 0, result.stderr)
                self.assertTrue(result.stdout.startswith("usage: " + os.path.basename(path)), result.stdout[:200])


class ToolsLayout(unittest.TestCase):
    def test_plot_holds_the_scripts_the_commands_run_and_the_modules_they_import(self):
        called = {name for path in project_files("src/**/*.cpp")
                  for name in re.findall(r'run_plot_script\("(\w+\.py)"', text(path))}
        self.assertGreaterEqual(len(called), 5, "src/ names fewer plot scripts than expected: moved?")
        plot_scripts = [os.path.join(PLOT, name) for name in sorted(called)]
        for path in plot_scripts:
            self.assertTrue(os.path.isfile(path), f"a command runs {os.path.basename(path)}, not in tools/plot")
        wanted = {os.path.basename(p) for p in plot_scripts} | {m + ".py" for m in imported_modules(plot_scripts)}
        present = {os.path.basename(p) for p in scripts(PLOT)}
        self.assertEqual(present - wanted, set(), "tools/plot is installed: developer tools go to tools/report")

    def test_every_report_tool_is_run_or_imported(self):
        users = project_files("Makefile", "README.md", "docs/*.md", "tests/**/*.py", "tests/**/*.txt",
                              "tests/**/*.cmake", "cmake/*.cmake", ".ci/run")
        named = "\n".join(text(path) for path in users)
        imported = imported_modules(scripts(REPORT))
        for path in scripts(REPORT):
            name = os.path.basename(path)
            with self.subTest(tool=name):
                self.assertTrue(f"tools/report/{name}" in named or name[:-3] in imported,
                                f"nothing runs or imports tools/report/{name}: wire it or remove it")


if __name__ == "__main__":
    unittest.main()
