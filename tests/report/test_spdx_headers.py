# SPDX-License-Identifier: GPL-2.0-or-later
"""Tests of tools/report/spdx_headers.py on a scratch git repository: --check lists the source
files without the licence line and fails, --apply adds it in each file's comment syntax after a
shebang or a %YAML directive, leaves data, Markdown and images alone, and --check then passes.
"""

import os
import subprocess
import sys
import tempfile
import unittest

SOURCE = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SCRIPT = os.path.join(SOURCE, "tools", "report", "spdx_headers.py")

FILES = {
    "src/a.h": "#pragma once\n// A header.\n",
    "src/a.cpp": "#include \"a.h\"\n",
    "tools/run.py": "#!/usr/bin/env python3\n\"\"\"A script.\"\"\"\n",
    "cmake/Module.cmake": "# A module.\n",
    "CMakeLists.txt": "project(x)\n",
    ".ci/run": "#!/usr/bin/env bash\necho\n",
    "config/ci.yml": "%YAML:1.0\nkey: 1\n",
    "cmake/x.map": "{ global: *; };\n",
    "README.md": "# x\n",
    "data/motions/fast.txt": "0 0 0\n",
    "data/config/color.yml": "%YAML:1.0\n",
    "cmake/list.txt": "a\n",
}

EXPECTED = {
    "src/a.h": "// SPDX-License-Identifier: GPL-2.0-or-later\n#pragma once\n// A header.\n",
    "src/a.cpp": "// SPDX-License-Identifier: GPL-2.0-or-later\n#include \"a.h\"\n",
    "tools/run.py": "#!/usr/bin/env python3\n# SPDX-License-Identifier: GPL-2.0-or-later\n\"\"\"A script.\"\"\"\n",
    "cmake/Module.cmake": "# SPDX-License-Identifier: GPL-2.0-or-later\n# A module.\n",
    "CMakeLists.txt": "# SPDX-License-Identifier: GPL-2.0-or-later\nproject(x)\n",
    ".ci/run": "#!/usr/bin/env bash\n# SPDX-License-Identifier: GPL-2.0-or-later\necho\n",
    "config/ci.yml": "%YAML:1.0\n# SPDX-License-Identifier: GPL-2.0-or-later\nkey: 1\n",
    "cmake/x.map": "/* SPDX-License-Identifier: GPL-2.0-or-later */\n{ global: *; };\n",
}


def run(root, action):
    return subprocess.run([sys.executable, SCRIPT, action, root], capture_output=True, text=True)


class SpdxHeaders(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.root = self.tmp.name
        for path, text in FILES.items():
            os.makedirs(os.path.join(self.root, os.path.dirname(path)), exist_ok=True)
            with open(os.path.join(self.root, path), "w") as f:
                f.write(text)
        os.chmod(os.path.join(self.root, ".ci/run"), 0o755)
        subprocess.run(["git", "init", "-q", self.root], check=True)
        subprocess.run(["git", "add", "."], cwd=self.root, check=True)

    def tearDown(self):
        self.tmp.cleanup()

    def read(self, path):
        with open(os.path.join(self.root, path)) as f:
            return f.read()

    def test_check_lists_the_source_files_without_the_line(self):
        result = run(self.root, "--check")
        self.assertEqual(result.returncode, 1)
        self.assertEqual(sorted(result.stdout.split()), sorted(EXPECTED))

    def test_apply_adds_it_in_each_syntax_and_check_then_passes(self):
        self.assertEqual(run(self.root, "--apply").returncode, 0)
        for path, text in EXPECTED.items():
            self.assertEqual(self.read(path), text, path)
        for path in set(FILES) - set(EXPECTED):
            self.assertEqual(self.read(path), FILES[path], path)
        self.assertTrue(os.access(os.path.join(self.root, ".ci/run"), os.X_OK))
        result = run(self.root, "--check")
        self.assertEqual(result.returncode, 0, result.stdout + result.stderr)
        self.assertEqual(result.stdout.strip(), "spdx_headers.py: every source file has the line "
                                                "'SPDX-License-Identifier: GPL-2.0-or-later'")

    def test_apply_twice_adds_it_once(self):
        run(self.root, "--apply")
        run(self.root, "--apply")
        self.assertEqual(self.read("src/a.cpp"), EXPECTED["src/a.cpp"])


if __name__ == "__main__":
    unittest.main()
