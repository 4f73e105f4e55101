#!/usr/bin/env python3
"""check_mutants.py MUTANTS.TSV ROOT: every mutant of tools/mutate.sh names code that exists.

Each line is an id, a file, the text to find (which must occur exactly once in the file), its
replacement and the ctest regex of the tests that should catch it (docs/reliability.md). A
refactor that moves or rewrites the text leaves its mutant invalid, and the mutation check then
tests nothing there: this fails instead, naming each such mutant.
"""
import os
import sys


def problems(tsv, root):
    seen = set()
    for number, line in enumerate(open(tsv), 1):
        if line.startswith("#") or not line.strip():
            continue
        fields = line.rstrip("\n").split("\t")
        if len(fields) != 5 or not all(fields):
            yield f"{tsv}:{number}: expected 5 non-empty tab-separated fields"
            continue
        ident, path, find = fields[0], fields[1], fields[2].replace("\\n", "\n")
        if ident in seen:
            yield f"{tsv}:{number}: mutant '{ident}' is listed twice"
        seen.add(ident)
        file = os.path.join(root, path)
        if not os.path.isfile(file):
            yield f"{tsv}:{number}: mutant '{ident}': no file {path}"
            continue
        count = open(file, encoding="utf-8").read().count(find)
        if count != 1:
            yield f"{tsv}:{number}: mutant '{ident}': its text occurs {count} times in {path}, not once"


if __name__ == "__main__":
    found = list(problems(sys.argv[1], sys.argv[2]))
    for p in found:
        print(p)
    if found:
        sys.exit(1)
    print(f"ok: every mutant of {sys.argv[1]} names code that exists")
