"""Every script in tools/ that runs as a command answers --help: exit status 0 and a usage
line on standard output, without touching any file."""

import os
import subprocess
import sys
import unittest

SOURCE = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
TOOLS = os.path.join(SOURCE, "tools")


def commands():
    for name in sorted(os.listdir(TOOLS)):
        path = os.path.join(TOOLS, name)
        if name.endswith(".py"):
            with open(path) as f:
                if 'if __name__ == "__main__":' in f.read():
                    yield path


class ToolsHelp(unittest.TestCase):
    def test_every_command_answers_help(self):
        found = list(commands())
        self.assertGreater(len(found), 10)
        for path in found:
            with self.subTest(tool=os.path.basename(path)):
                result = subprocess.run([sys.executable, path, "--help"], capture_output=True, text=True,
                                        cwd=TOOLS, timeout=60)
                self.assertEqual(result.returncode, 0, result.stderr)
                self.assertTrue(result.stdout.startswith("usage: " + os.path.basename(path)), result.stdout[:200])


if __name__ == "__main__":
    unittest.main()
