#!/usr/bin/env python3
"""The documentation's promises, checked against the files and the program:
- README.md is short (under 200 lines), keeps the two commands and links every page of docs/;
- every subcommand and every option that `propopt ... --help` lists is named in docs/cli.md.
Usage: check_docs.py ROOT PROPOPT"""
import pathlib
import re
import subprocess
import sys


def help_text(propopt, path):
    return subprocess.run([propopt, *path, "--help"], capture_output=True, text=True, check=True).stdout


def subcommands(text):
    """The names listed under "Subcommands:" of one help text."""
    names, inside = [], False
    for line in text.splitlines():
        if line.startswith("Subcommands:"):
            inside = True
        elif inside and re.match(r"^  [a-z]", line):
            names.append(line.split()[0])
        elif inside and line and not line.startswith(" "):
            inside = False
    return names


def options(text):
    return sorted(set(re.findall(r"^\s+(?:-[a-zA-Z],)?(--[A-Za-z0-9][A-Za-z0-9-]*)", text, re.M)) - {"--help"})


def main():
    root, propopt = pathlib.Path(sys.argv[1]), sys.argv[2]
    problems = []
    readme = (root / "README.md").read_text()
    if readme.count("\n") >= 200:
        problems.append("README.md has %d lines (the limit is 199)" % readme.count("\n"))
    for command in ("./scripts/reproduce.sh", "./scripts/test.sh", "./scripts/build.sh"):
        if command not in readme:
            problems.append("README.md does not give the command " + command)
    for page in sorted((root / "docs").glob("*.md")):
        if "docs/" + page.name not in readme:
            problems.append("README.md does not link docs/" + page.name)
    cli = (root / "docs" / "cli.md").read_text()
    stack = [[]]
    while stack:
        path = stack.pop()
        text = help_text(propopt, path)
        for name in subcommands(text):
            stack.append(path + [name])
            if not re.search(r"propopt %s\b" % re.escape(" ".join(path + [name])), cli):
                problems.append("docs/cli.md does not name the subcommand `propopt %s`" % " ".join(path + [name]))
        for option in options(text):
            if not re.search(re.escape(option) + r"(?![A-Za-z0-9-])", cli):
                problems.append("docs/cli.md does not name %s of `propopt %s`" % (option, " ".join(path)))
    for p in problems:
        print("docs: " + p)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
