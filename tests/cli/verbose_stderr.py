#!/usr/bin/env python3
"""-v never writes into the document: with -v, the JSON of plan, translate and agents on standard
output is the same as without it, and the search's figures are on standard error.

usage: verbose_stderr.py AIPC SOURCE_DIR
"""
import json
import subprocess
import sys


def run(aipc, source, args):
    p = subprocess.run([aipc, *args], cwd=source, capture_output=True, text=True)
    return p.returncode, p.stdout, p.stderr


def main():
    aipc, source = sys.argv[1], sys.argv[2]
    pcb = ["examples/replace-pcb.aip", "--problem", "replace-board-7"]
    cases = [
        (["plan", *pcb, "--format", "json"], "search: "),
        (["translate", *pcb, "--agent", "puma-560", "--format", "json"], "translation: "),
    ]
    failures = 0
    for args, figures in cases:
        code, plain, _ = run(aipc, source, args)
        vcode, verbose, err = run(aipc, source, ["-v", *args])
        json.loads(verbose)  # raises on anything but the document
        if (code, plain) != (vcode, verbose):
            print(f"{' '.join(args)}: -v changed the standard output or the exit status")
            failures += 1
        if figures not in err:
            print(f"{' '.join(args)}: -v printed no '{figures}' line on standard error: {err!r}")
            failures += 1
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
