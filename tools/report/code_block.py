#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-or-later
"""Prints a source file as a fenced Markdown code block, for a generated block of the docs.

The language of the fence comes from the file's extension (cpp for .cpp and .h, cmake for
CMakeLists.txt and .cmake, otherwise none). The file's licence line (its first line when that
is the SPDX identifier) is left out: the page shows the code, LICENSE the terms. A missing or
unreadable file is an error naming it, so `make readme` never shows a stale copy of code that is gone.
"""

import argparse
import os
import sys

LANGUAGES = {".cpp": "cpp", ".h": "cpp", ".cmake": "cmake", ".py": "python", ".sh": "sh"}
SPDX_MARK = "SPDX-License-Identifier:"


def language(path):
    name = os.path.basename(path)
    if name == "CMakeLists.txt":
        return "cmake"
    return LANGUAGES.get(os.path.splitext(name)[1], "")


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("path", metavar="FILE", help="the source file to show, relative to the repository root")
    path = parser.parse_args().path
    if not os.path.isfile(path):
        sys.exit(f"code_block: {path}: no such file (the block shows this file; create it or change the block's command)")
    try:
        with open(path, encoding="utf-8") as f:
            text = f.read()
    except (OSError, UnicodeDecodeError) as error:
        sys.exit(f"code_block: {path}: cannot be read as UTF-8 text: {error}")
    first, _, rest = text.partition("\n")
    if SPDX_MARK in first:
        text = rest
    fence = "```"
    while fence in text:
        fence += "`"
    print(f"{fence}{language(path)}\n{text.rstrip()}\n{fence}")


if __name__ == "__main__":
    main()
