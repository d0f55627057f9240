# SPDX-License-Identifier: GPL-2.0-or-later
"""README.md is short and links every docs page; every relative link of the docs resolves.

A link is `[text](target)` or `![alt](target)` outside code; a target without a scheme must
name an existing file or folder (relative to the page), and its `#anchor`, if any, a heading of
the Markdown page it names, with the anchors GitHub derives from headings. Run by ctest
(`report_tools`) with Debian's /usr/bin/python3.
"""

import glob
import os
import re
import unittest

SOURCE = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
README_MAX_LINES = 200

LINK = re.compile(r"!?\[[^\]]*\]\(([^)\s]+)(?:\s+\"[^\"]*\")?\)")
CODE_SPAN = re.compile(r"`+[^`]*`+")
HEADING = re.compile(r"^#{1,6}\s+(.*?)\s*#*\s*$")


def prose_lines(path):
    """(line number, text) of the lines outside fenced code blocks, inline code removed."""
    fenced = False
    with open(path, encoding="utf-8") as f:
        for number, line in enumerate(f, start=1):
            if line.lstrip().startswith("```"):
                fenced = not fenced
                continue
            if not fenced:
                yield number, CODE_SPAN.sub("", line.rstrip("\n"))


def slug(heading):
    """GitHub's anchor of a heading: lower case, punctuation dropped, spaces as hyphens."""
    text = re.sub(r"!?\[([^\]]*)\]\([^)]*\)", r"\1", heading).replace("`", "").lower()
    return re.sub(r"\s", "-", re.sub(r"[^\w\- ]", "", text))


def anchors(path):
    seen = {}
    found = set()
    fenced = False
    with open(path, encoding="utf-8") as f:
        for line in f:
            if line.lstrip().startswith("```"):
                fenced = not fenced
                continue
            match = None if fenced else HEADING.match(line)
            if match:
                base = slug(match.group(1))
                count = seen.get(base, 0)
                seen[base] = count + 1
                found.add(base if count == 0 else f"{base}-{count}")
    return found


def pages():
    return [os.path.join(SOURCE, "README.md")] + sorted(glob.glob(os.path.join(SOURCE, "docs", "*.md")))


def broken_links(path):
    problems = []
    for number, line in prose_lines(path):
        for target in LINK.findall(line):
            if re.match(r"^[a-z][a-z0-9+.-]*:", target):
                continue  # http:, https:, mailto:
            file_part, _, anchor = target.partition("#")
            resolved = os.path.normpath(os.path.join(os.path.dirname(path), file_part)) if file_part else path
            where = f"{os.path.relpath(path, SOURCE)}:{number}: {target}"
            if not os.path.exists(resolved):
                problems.append(f"{where}: no such file")
            elif anchor and (not resolved.endswith(".md") or anchor not in anchors(resolved)):
                problems.append(f"{where}: no heading with the anchor #{anchor}")
    return problems


class DocsLinks(unittest.TestCase):
    def test_readme_is_short(self):
        with open(os.path.join(SOURCE, "README.md"), encoding="utf-8") as f:
            lines = f.read().count("\n")
        self.assertLessEqual(lines, README_MAX_LINES, "README.md: move the detail to docs/")

    def test_every_relative_link_resolves(self):
        self.assertGreater(len(pages()), 5)
        problems = [p for page in pages() for p in broken_links(page)]
        self.assertEqual(problems, [], "\n".join(problems))

    def test_readme_links_every_docs_page(self):
        readme = os.path.join(SOURCE, "README.md")
        linked = {os.path.normpath(os.path.join(SOURCE, target.partition("#")[0]))
                  for _, line in prose_lines(readme) for target in LINK.findall(line)}
        unlinked = [os.path.relpath(page, SOURCE) for page in pages()[1:] if page not in linked]
        self.assertEqual(unlinked, [], "README.md: link these docs pages")

    def test_the_checker_finds_a_broken_link_and_a_missing_anchor(self):
        import tempfile
        with tempfile.TemporaryDirectory() as directory:
            page = os.path.join(directory, "page.md")
            with open(page, "w", encoding="utf-8") as f:
                f.write("# A `code` title\n\n[ok](#a-code-title) [bad](#nowhere) [gone](missing.md)\n"
                        "`[in code](missing.md)`\n```\n[fenced](missing.md)\n```\n[web](https://example.org)\n")
            problems = broken_links(page)
        self.assertEqual(len(problems), 2, problems)
        self.assertIn("#nowhere", problems[0])
        self.assertIn("missing.md: no such file", problems[1])


if __name__ == "__main__":
    unittest.main()
