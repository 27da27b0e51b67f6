#!/usr/bin/env python3
"""Fails when a function of the library, the CLI, the bindings or the benchmarks is longer than
LIMIT lines (tests are exempt): a long function is a list of phases that want names. A
definition starts at column 0 (or 2, a member in a class) and ends at its matching brace."""
import re
import subprocess
import sys

LIMIT = 120
ROOT = subprocess.check_output(["git", "rev-parse", "--show-toplevel"], text=True).strip()
START = re.compile(r"^(  )?[A-Za-z~][^;{}]*\(")
NOT_A_FUNCTION = re.compile(r"^(  )?(namespace|struct|class|enum|union|if|for|while|return|#)")


def long_functions(path):
    lines = open(f"{ROOT}/{path}", encoding="utf-8").read().split("\n")
    i = 0
    while i < len(lines):
        line = lines[i]
        if START.match(line) and not NOT_A_FUNCTION.match(line) and not line.rstrip().endswith(";"):
            j, opens = i, False
            while j < len(lines) and j < i + 12:  # the signature may wrap
                text = lines[j].rstrip()
                if text.endswith("{"):
                    opens = True
                    break
                if text.endswith(";") or text.endswith("}"):
                    break
                j += 1
            if opens:
                depth, k = 0, j
                while k < len(lines):
                    depth += lines[k].count("{") - lines[k].count("}")
                    if depth <= 0:
                        break
                    k += 1
                if k - i + 1 > LIMIT:
                    yield i + 1, k - i + 1, line.strip()
                i = k + 1
                continue
        i += 1


def main():
    files = subprocess.check_output(["git", "ls-files", "*.cc", "*.h"], cwd=ROOT, text=True).split()
    found = [(f, line, n, text) for f in files if not f.startswith("tests/")
             for line, n, text in long_functions(f)]
    for f, line, n, text in found:
        print(f"{f}:{line}: a function of {n} lines (at most {LIMIT}): {text[:60]}", file=sys.stderr)
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main())
