#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
# SPDX-FileCopyrightText: 2026 the jointcal developers
"""The per-option reference, docs/commands.md, drawn from each command's --help (ctest `docs.commands`).

Every command is found from the Subcommands section of its parent's --help, so a command added
later is listed without being named here.

usage: command_reference.py JOINTCAL SOURCE [--update]
  without --update: exit 1, with the first differing line, when docs/commands.md is not what the
  commands' --help say; with --update: rewrite it.
"""
import difflib
import re
import subprocess
import sys

HEADER = """# Command reference

Every command's options, as its `--help` prints them. Generated from the program by
`python3 tests/command_reference.py build/jointcal . --update`; the test `docs.commands` fails when
this page and the program disagree. What each command is for, with examples: the README and
docs/guide.md.
"""


def help_text(jointcal, command):
    p = subprocess.run([jointcal] + command + ["--help"], capture_output=True, text=True)
    if p.returncode != 0:
        sys.exit(f"jointcal {' '.join(command)} --help: exit status {p.returncode}")
    # The usage line names the program as it was called: written as `jointcal`.
    return re.sub(r"^Usage: \S*jointcal\b", "Usage: jointcal", p.stdout.rstrip(), flags=re.M)


def subcommands(text):
    """The names listed under `Subcommands:` in a --help text."""
    names, inside = [], False
    for line in text.splitlines():
        if line.strip() == "Subcommands:":
            inside = True
        elif inside and line.startswith("  ") and line.strip():
            names.append(line.split()[0])
        elif inside and line.strip():
            inside = False
    return names


def reference(jointcal):
    sections, queue = [], [[]]
    while queue:
        command = queue.pop(0)
        text = help_text(jointcal, command)
        sections.append(f"## `{' '.join(['jointcal'] + command)}`\n\n```\n{text}\n```\n")
        queue += [command + [name] for name in subcommands(text)]
    return HEADER + "\n" + "\n".join(sections)


def main():
    args = [a for a in sys.argv[1:] if not a.startswith("--")]
    if len(args) != 2:
        sys.exit(__doc__)
    jointcal, source = args
    page = f"{source}/docs/commands.md"
    text = reference(jointcal)
    if "--update" in sys.argv:
        with open(page, "w") as f:
            f.write(text)
        return
    try:
        with open(page) as f:
            old = f.read()
    except OSError as e:
        sys.exit(f"{page}: cannot read ({e.strerror}); write it with --update")
    if old != text:
        diff = list(difflib.unified_diff(old.splitlines(), text.splitlines(), "docs/commands.md", "--help", lineterm="", n=1))
        print("\n".join(diff[:40]))
        sys.exit(f"{page} differs from the commands' --help: rewrite it with "
                 f"`python3 tests/command_reference.py {jointcal} {source} --update`")


if __name__ == "__main__":
    main()
