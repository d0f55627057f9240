# SPDX-License-Identifier: GPL-2.0-or-later
"""tools/report/code_block.py: a source file as a fenced block, without its licence line.

The page shows the code and LICENSE the terms: a first line with the SPDX identifier is left
out, every other line is kept as it is, and a fence longer than any run of backticks in the
file is chosen. Run by ctest (`report_tools`).
"""

import os
import subprocess
import sys
import tempfile
import unittest

SOURCE = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
TOOL = os.path.join(SOURCE, "tools", "report", "code_block.py")


def code_block(name, text):
    with tempfile.TemporaryDirectory() as folder:
        path = os.path.join(folder, name)
        with open(path, "w", encoding="utf-8") as f:
            f.write(text)
        return subprocess.run([sys.executable, TOOL, path], capture_output=True, text=True, check=True).stdout


class CodeBlock(unittest.TestCase):
    def test_the_licence_line_is_left_out(self):
        text = "// SPDX-License-Identifier: GPL-2.0-or-later\n// What it does.\nint main() {}\n"
        self.assertEqual(code_block("a.cpp", text), "```cpp\n// What it does.\nint main() {}\n```\n")

    def test_a_file_without_it_is_shown_whole(self):
        text = "# Builds it.\n# SPDX-License-Identifier: here only as text\nproject(x)\n"
        self.assertEqual(code_block("CMakeLists.txt", text), "```cmake\n" + text + "```\n")

    def test_the_fence_is_longer_than_any_backticks_inside(self):
        text = 'print("```")\n'
        self.assertEqual(code_block("a.py", text), '````python\nprint("```")\n````\n')


if __name__ == "__main__":
    unittest.main()
