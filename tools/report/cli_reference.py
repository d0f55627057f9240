#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-or-later
"""Markdown reference of the vservo command line, from the binary's own --help texts.

"""

import argparse
import subprocess
import sys


def help_text(binary, *args):
    result = subprocess.run([binary, *args, "--help"], capture_output=True, text=True)
    if result.returncode != 0:
        sys.exit(f"cli_reference: {' '.join([binary, *args, '--help'])} failed: {result.stderr.strip()}")
    return result.stdout.rstrip("\n")


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("binary", metavar="VSERVO_BINARY", help="the vservo executable")
    binary = parser.parse_args().binary
    overview = help_text(binary)
    commands = []
    listing = False
    for line in overview.splitlines():
        if line == "commands:":
            listing = True
        elif listing and line.startswith("  ") and not line.startswith("   "):  # deeper: a wrapped summary
            commands.append(line.split()[0])
    print("```\n" + overview + "\n```\n")
    for command in commands:
        print(f"#### `vservo {command}`\n\n```\n{help_text(binary, command)}\n```\n")


if __name__ == "__main__":
    main()
