# SPDX-License-Identifier: GPL-2.0-or-later
"""Tests of tools/report/files_index.py (the generator of docs/FILES.md's file list) on a small
git repository made here: descriptions are the first sentences of header comments and docstrings,
and a source folder the generator does not know is an error, not a silent omission.

Run by ctest (`report_tools`) with Debian's /usr/bin/python3.
"""

import os
import subprocess
import sys
import tempfile
import unittest

SOURCE = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SCRIPT = os.path.join(SOURCE, "tools", "report", "files_index.py")

FILES = {
    "src/features/Disc.h": "#pragma once\n// A disc of the plate. Its centre is sub-pixel.\n\nstruct Disc {};\n",
    "src/features/Disc.cpp": "// Not read: the header describes the pair.\n",
    "tools/report/table.py": '#!/usr/bin/env python3\n"""One Markdown table of the runs, one row per\nrun. Then details.\n\nusage: table.py\n"""\n',
}


class FilesIndex(unittest.TestCase):
    def index(self, files):
        with tempfile.TemporaryDirectory() as root:
            for name, text in files.items():
                os.makedirs(os.path.join(root, os.path.dirname(name)), exist_ok=True)
                with open(os.path.join(root, name), "w") as f:
                    f.write(text)
            subprocess.run(["git", "init", "-q", root], check=True)
            subprocess.run(["git", "add", "."], cwd=root, check=True)
            return subprocess.run([sys.executable, SCRIPT, root], capture_output=True, text=True)

    def test_each_entry_is_the_first_sentence_of_its_description(self):
        result = self.index(FILES)
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertIn("- `Disc.h`, `Disc.cpp`: A disc of the plate.\n", result.stdout)
        self.assertIn("- `table.py`: One Markdown table of the runs, one row per run.\n", result.stdout)

    def test_a_source_folder_without_a_summary_is_an_error(self):
        result = self.index(dict(FILES, **{"src/newmodule/Clock.h": "// A clock.\n"}))
        self.assertNotEqual(result.returncode, 0)
        self.assertIn("files_index.py: src/newmodule: source folders without a summary in FOLDERS", result.stderr)


if __name__ == "__main__":
    unittest.main()
