#!/usr/bin/env python3
"""Runs a program that drives CONMIN and prints, on one stream, the CONMIN report and one
"CALL,<calls.csv row>" record per request; compares the report lines with a legacy printout and
the CALL rows with a legacy calls.csv of reference/conmin-legacy, both exactly (text equality),
and reports the first difference. Exit 0 identical, 1 different, 2 bad usage or a failed run.

  compare_legacy_run.py [--stdin TEXT] [--printout FILE] --calls FILE -- PROGRAM [ARGS...]
  compare_legacy_run.py [--stdin TEXT] --expect-exit N --expect-text TEXT -- PROGRAM [ARGS...]
    (bad input: the program must stop with exit code N and print TEXT)
"""
import argparse
import subprocess
import sys


def first_difference(label, got, want):
    for k, (g, w) in enumerate(zip(got, want)):
        if g != w:
            return f"{label} line {k + 1} differs:\n  got:  {g!r}\n  want: {w!r}"
    if len(got) != len(want):
        return f"{label}: {len(got)} lines, the reference has {len(want)}"
    return None


def read_lines(text):
    """The lines of a text, without the empty string after its final newline."""
    lines = text.split("\n")
    if lines and lines[-1] == "":
        lines.pop()
    return lines


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--stdin", default="")
    p.add_argument("--printout")
    p.add_argument("--calls")
    p.add_argument("--expect-exit", type=int)
    p.add_argument("--expect-text")
    p.add_argument("command", nargs=argparse.REMAINDER)
    a = p.parse_args()
    command = a.command[1:] if a.command[:1] == ["--"] else a.command
    if not command:
        print("no program given", file=sys.stderr)
        return 2
    run = subprocess.run(command, input=a.stdin, capture_output=True, text=True)
    if a.expect_exit is not None:
        ok = run.returncode == a.expect_exit and a.expect_text in run.stdout + run.stderr
        print(f"exit code {run.returncode}, output:\n{run.stdout}{run.stderr}")
        return 0 if ok else 1
    if not a.calls:
        print("--calls is required", file=sys.stderr)
        return 2
    if run.returncode != 0:
        print(f"{command[0]} failed with exit code {run.returncode}:\n{run.stderr}")
        return 2
    lines = read_lines(run.stdout)
    calls = [l[len("CALL,"):] for l in lines if l.startswith("CALL,")]
    report = [l for l in lines if not l.startswith("CALL,")]
    with open(a.calls) as f:
        want_calls = read_lines(f.read())[1:]
    problems = [first_difference("calls", calls, want_calls)]
    if a.printout:
        with open(a.printout) as f:
            want_report = read_lines(f.read())
        # A printout written by `propopt conmin` ends with propopt's own VERDICT block, two blank
        # lines after the legacy text; the legacy program prints only the legacy text.
        for i, line in enumerate(want_report):
            if line.startswith("     VERDICT (propopt:") and i >= 2 and want_report[i - 2:i] == ["", ""]:
                want_report = want_report[:i - 2]
                break
        problems.append(first_difference("printout", report, want_report))
    problems = [x for x in problems if x]
    for x in problems:
        print(x)
    if not problems:
        print(f"identical: {len(calls)} requests" +
              (f", {len(report)} report lines" if a.printout else ""))
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
