#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-or-later
"""Checks or adds the licence line `SPDX-License-Identifier: GPL-2.0-or-later` at the top of every
source file git tracks, in the file's own comment syntax (`// ` for C++, `# ` for Python, CMake,
Makefile, shell, YAML and the Dockerfile, `/* */` for the linker version script).

The line goes first, after a first line that must stay first (a shebang, YAML's `%YAML`
directive). Not source, so left alone: the shipped data (data/: motions, detector parameters,
sequence specs, read by the programs as they are), the fuzz corpus (its bytes are the test),
images, CSV, other .txt files (lists read by CMake and the sanitizer), ignore files, LICENSE
itself, and Markdown: the docs are documentation, and a licence line would show in every page.

usage: spdx_headers.py --check [ROOT]   lists the files without the line; exit 1 if any
       spdx_headers.py --apply [ROOT]   adds the line where it is missing
"""

import argparse
import os
import subprocess
import sys

IDENTIFIER = "SPDX-License-Identifier: GPL-2.0-or-later"

# Comment syntax by file name, then by extension; a file matching neither is not source.
BY_NAME = {"CMakeLists.txt": ("# ", ""), "Makefile": ("# ", ""), "Dockerfile": ("# ", "")}
BY_EXTENSION = {
    ".cpp": ("// ", ""), ".h": ("// ", ""), ".h.in": ("// ", ""),
    ".py": ("# ", ""), ".cmake": ("# ", ""), ".cmake.in": ("# ", ""), ".sh": ("# ", ""),
    ".yml": ("# ", ""), ".yaml": ("# ", ""), ".map": ("/* ", " */"),
}
SKIPPED_FOLDERS = ("data/", "tests/fuzz/corpus/")
# A file without an extension that is a script: its shebang says so.
SHEBANG = "#!"
KEPT_FIRST = (SHEBANG, "%YAML")


def comment_syntax(root, path):
    """(prefix, suffix) of the licence comment for a tracked file, or None if it is not source."""
    if path.startswith(SKIPPED_FOLDERS):
        return None
    name = os.path.basename(path)
    if name in BY_NAME:
        return BY_NAME[name]
    for extension in sorted(BY_EXTENSION, key=len, reverse=True):
        if name.endswith(extension):
            return BY_EXTENSION[extension]
    if "." not in name and first_line(os.path.join(root, path)).startswith(SHEBANG):
        return ("# ", "")
    return None


def first_line(path):
    try:
        with open(path, encoding="utf-8") as f:
            return f.readline()
    except (OSError, UnicodeDecodeError):
        return ""


def licence_line(syntax):
    prefix, suffix = syntax
    return f"{prefix}{IDENTIFIER}{suffix}"


def insertion_index(lines):
    return 1 if lines and lines[0].startswith(KEPT_FIRST) else 0


def has_licence_line(lines, syntax):
    index = insertion_index(lines)
    return index < len(lines) and lines[index].rstrip("\r\n") == licence_line(syntax)


def read_lines(path):
    with open(path, encoding="utf-8", newline="") as f:
        return f.read().splitlines(keepends=True)


def source_files(root):
    out = subprocess.run(["git", "ls-files", "-z"], cwd=root, capture_output=True, text=True, check=True).stdout
    files = []
    for path in sorted(p for p in out.split("\0") if p):
        syntax = comment_syntax(root, path)
        if syntax and os.path.isfile(os.path.join(root, path)):
            files.append((path, syntax))
    return files


def missing(root):
    return [(path, syntax) for path, syntax in source_files(root)
            if not has_licence_line(read_lines(os.path.join(root, path)), syntax)]


def apply(root, path, syntax):
    full = os.path.join(root, path)
    lines = read_lines(full)
    newline = "\r\n" if lines and lines[0].endswith("\r\n") else "\n"
    index = insertion_index(lines)
    if index and not lines[0].endswith(("\n", "\r")):
        lines[0] += newline
    lines.insert(index, licence_line(syntax) + newline)
    mode = os.stat(full).st_mode
    with open(full, "w", encoding="utf-8", newline="") as f:
        f.write("".join(lines))
    os.chmod(full, mode)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    action = parser.add_mutually_exclusive_group(required=True)
    action.add_argument("--check", action="store_true", help="list the source files without the line; exit 1 if any")
    action.add_argument("--apply", action="store_true", help="add the line to the source files without it")
    parser.add_argument("root", nargs="?", default=".", metavar="ROOT",
                        help="the repository (default: the current directory)")
    arguments = parser.parse_args()
    without = missing(arguments.root)
    if arguments.apply:
        for path, syntax in without:
            apply(arguments.root, path, syntax)
        print(f"spdx_headers.py: added the licence line to {len(without)} files")
        return 0
    for path, _ in without:
        print(path)
    if without:
        print(f"spdx_headers.py: {len(without)} source files without the line '{IDENTIFIER}' "
              f"(add it with: {os.path.relpath(__file__, arguments.root)} --apply)", file=sys.stderr)
        return 1
    print(f"spdx_headers.py: every source file has the line '{IDENTIFIER}'")
    return 0


if __name__ == "__main__":
    sys.exit(main())
