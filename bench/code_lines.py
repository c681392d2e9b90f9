#!/usr/bin/env python3
"""Code lines of C files: lines with something left after the comments
and the blanks are taken away.

    python3 bench/code_lines.py [--rev REV] FILE...

--rev reads the files as they are at commit REV (git show); a file that
is not there counts 0.  Prints each file's count and the total.
"""
import argparse
import re
import subprocess
import sys

COMMENT = re.compile(r"/\*.*?\*/|//[^\n]*", re.S)


def code_lines(text):
    # keep the line breaks of block comments, so that lines stay lines
    text = COMMENT.sub(lambda m: "\n" * m.group(0).count("\n"), text)
    return sum(1 for line in text.splitlines() if line.strip())


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--rev")
    ap.add_argument("files", nargs="+")
    args = ap.parse_args()
    total = 0
    for f in args.files:
        if args.rev:
            r = subprocess.run(["git", "show", "%s:%s" % (args.rev, f)],
                               capture_output=True, text=True)
            text = r.stdout if r.returncode == 0 else ""
        else:
            try:
                text = open(f, encoding="utf-8").read()
            except FileNotFoundError:
                text = ""
        n = code_lines(text)
        total += n
        print("%6d %s" % (n, f))
    print("%6d total" % total)
    return 0


if __name__ == "__main__":
    sys.exit(main())
