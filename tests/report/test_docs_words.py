# SPDX-License-Identifier: GPL-2.0-or-later
"""The docs speak to outside readers: no insider words in README.md or docs/.

"issue 2" (an issue number of the project's tracker), "the mission" (the project's brief) and
"course camera" (the default camera) mean nothing to a new user; docs/course.md, the one page
that explains the RoVi1 course, may use them. Case-insensitive; code blocks count too, since
they are copied from what the commands print. Run by ctest (`report_tools`).
"""

import glob
import os
import re
import unittest

SOURCE = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
INSIDER_WORDS = ["issue 2", "the mission", "course camera"]
ALLOWED = {os.path.join("docs", "course.md")}


def pages():
    paths = [os.path.join(SOURCE, "README.md")]
    paths += glob.glob(os.path.join(SOURCE, "docs", "**", "*.md"), recursive=True)
    return sorted(p for p in paths if os.path.relpath(p, SOURCE) not in ALLOWED)


def insider_words(path):
    """(line number, word) of every insider word in the file; a line break counts as a blank."""
    with open(path, encoding="utf-8") as f:
        lines = f.read().split("\n")
    found = []
    for number, line in enumerate(lines, start=1):
        # A phrase may be wrapped: the line joined with the start of the next.
        following = lines[number].split() if number < len(lines) else []
        text = line + " " + " ".join(following[:2])
        for word in INSIDER_WORDS:
            pattern = r"\b" + r"\s+".join(map(re.escape, word.split())) + r"\b"
            if any(m.start() < len(line) for m in re.finditer(pattern, text, re.IGNORECASE)):
                found.append((number, word))
    return found


class DocsWords(unittest.TestCase):
    def test_no_insider_word_outside_the_course_page(self):
        problems = [f"{os.path.relpath(path, SOURCE)}:{number}: '{word}'"
                    for path in pages() for number, word in insider_words(path)]
        self.assertEqual(problems, [], "say what it means instead (docs/course.md explains the course)")

    def test_the_check_finds_a_wrapped_phrase(self):
        import tempfile
        with tempfile.TemporaryDirectory() as tmp:
            page = os.path.join(tmp, "page.md")
            with open(page, "w", encoding="utf-8") as f:
                f.write("As given in Issue\n2, the course\ncamera sees it.\nThe missions are two.\n")
            self.assertEqual(insider_words(page), [(1, "issue 2"), (2, "course camera")])


if __name__ == "__main__":
    unittest.main()
