#!/usr/bin/env python3
"""The house check (docs/architecture.md, "Keeping the house"): run before you stop; CI runs it.

  tools/house_check.py            sizes and the target graph; exit 1 on a breach
  tools/house_check.py --format   and clang-format-14 over every C++ file (tools/format.sh --check)
  tools/house_check.py --report   print the longest functions and files, breach or not

Three rules over the project's C++ sources (tests included; git ls-files, so nothing generated):
  - no function over 100 lines (universal-ctags' `end:` field; lambdas count on their own too),
    and a warning for each over 70;
  - no file over 600 lines;
  - the targets form a graph without cycles, and a target includes only the public headers of
    the targets it links (directly or through them): core <- world <- sim, render <- planning
    <- learning <- python, tools. The header folder tells the owner (tmprl/world/ is world's).
"""
import json
import os
import re
import subprocess
import sys
from collections import defaultdict

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
FUNCTION_LIMIT, FUNCTION_WARN, FILE_LIMIT = 100, 70, 600

# Each project target: its folder, and the public include folder whose headers it owns.
TARGETS = {
    "core": ("core", "tmprl"),  # tmprl/*.hpp directly under include/tmprl
    "world": ("sim/world", "tmprl/world"),
    "sim": ("sim/physics", "tmprl/sim"),
    "render": ("sim/render", "tmprl/render"),
    "planning": ("planning", "tmprl/planning"),
    "learning": ("learning", "tmprl/learning"),
    "python": ("python", None),
    "tools": ("tools", None),
}


def tracked(patterns):
    out = subprocess.run(["git", "ls-files", *patterns], cwd=ROOT, capture_output=True, text=True, check=True)
    return [f for f in out.stdout.split("\n") if f]


def function_sizes(files):
    """(lines, file, first line, name) of every function ctags finds."""
    cmd = ["ctags", "--fields=+ne", "--kinds-C++=f", "--output-format=json", "-o", "-", *files]
    try:
        out = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True, check=True).stdout
    except FileNotFoundError:
        sys.exit("house: universal-ctags is missing (tools/install-deps.sh installs it)")
    sizes = []
    for line in out.split("\n"):
        if not line.startswith("{"):
            continue
        tag = json.loads(line)
        if "end" not in tag:
            continue
        name = tag["name"]
        if name.startswith("__anon"):
            name = "a lambda in " + tag.get("scope", "?").split("::")[-1]
        elif "scope" in tag and tag.get("scopeKind") in ("class", "struct"):
            name = tag["scope"].split("::")[-1] + "::" + name
        sizes.append((tag["end"] - tag["line"] + 1, tag["path"], tag["line"], name))
    return sorted(sizes, reverse=True)


def declared_links():
    """target -> the project targets its CMakeLists links (tmprl::NAME), from every CMakeLists."""
    links = defaultdict(set)
    for target, (folder, _) in TARGETS.items():
        for dirpath, _, names in os.walk(os.path.join(ROOT, folder)):
            if "CMakeLists.txt" not in names:
                continue
            text = open(os.path.join(dirpath, "CMakeLists.txt")).read()
            for call in re.findall(r"target_link_libraries\s*\(([^)]*)\)", text, re.S):
                for dep in re.findall(r"tmprl::(\w+)", call):
                    if dep in TARGETS and dep != target:
                        links[target].add(dep)
    return links


def cycles(links):
    """Every cycle of the graph, each as a list of targets."""
    found, state = [], {}

    def visit(node, stack):
        state[node] = "open"
        stack.append(node)
        for nxt in sorted(links.get(node, ())):
            if state.get(nxt) == "open":
                found.append(stack[stack.index(nxt):] + [nxt])
            elif nxt not in state:
                visit(nxt, stack)
        stack.pop()
        state[node] = "done"

    for node in sorted(TARGETS):
        if node not in state:
            visit(node, [])
    return found


def reachable(links, start):
    seen, todo = set(), [start]
    while todo:
        for nxt in links.get(todo.pop(), ()):
            if nxt not in seen:
                seen.add(nxt)
                todo.append(nxt)
    return seen


def owner_of_header(path):
    """The target whose public header `#include "PATH"` names, or None (a private or outside header)."""
    parts = path.split("/")
    if parts[0] != "tmprl":
        return None
    if len(parts) == 2:
        return "core"
    for target, (_, include) in TARGETS.items():
        if include and include.count("/") == 1 and include.split("/")[1] == parts[1]:
            return target
    return None


def include_breaches(links):
    """Includes of a target's headers from a target that does not link it."""
    breaches = []
    for target, (folder, _) in TARGETS.items():
        allowed = reachable(links, target) | {target}
        for f in tracked([f"{folder}/*.cpp", f"{folder}/*.hpp"]):
            for n, line in enumerate(open(os.path.join(ROOT, f)), 1):
                m = re.match(r'\s*#\s*include\s*[<"]([^>"]+)[>"]', line)
                if not m:
                    continue
                owner = owner_of_header(m.group(1))
                if owner and owner not in allowed:
                    breaches.append(f"{f}:{n}: {target} includes {m.group(1)}, but does not link tmprl::{owner}")
    return breaches


def main(argv):
    report = "--report" in argv
    files = tracked(["*.cpp", "*.hpp", "*.h", "*.cc"])
    errors, warnings = [], []

    sizes = function_sizes(files)
    for n, path, line, name in sizes:
        if n > FUNCTION_LIMIT:
            errors.append(f"{path}:{line}: {name} has {n} lines (at most {FUNCTION_LIMIT})")
        elif n > FUNCTION_WARN:
            warnings.append(f"{path}:{line}: {name} has {n} lines (keep new ones under {FUNCTION_WARN})")
    file_lines = sorted(((sum(1 for _ in open(os.path.join(ROOT, f))), f) for f in files), reverse=True)
    for n, f in file_lines:
        if n > FILE_LIMIT:
            errors.append(f"{f}: {n} lines (at most {FILE_LIMIT})")

    links = declared_links()
    for c in cycles(links):
        errors.append("targets link in a cycle: " + " -> ".join(c))
    errors += include_breaches(links)

    for w in warnings:
        print("house: warning: " + w)
    for e in errors:
        print("house: error: " + e, file=sys.stderr)
    if report:
        print("longest functions:")
        for n, path, line, name in sizes[:10]:
            print(f"  {n:4d}  {path}:{line} {name}")
        print("longest files:")
        for n, f in file_lines[:5]:
            print(f"  {n:4d}  {f}")
    print(f"house: {len(files)} C++ files, {len(sizes)} functions (longest {sizes[0][0] if sizes else 0} lines), "
          f"longest file {file_lines[0][0] if file_lines else 0} lines, {len(links)} targets linking; "
          f"{len(errors)} error(s), {len(warnings)} warning(s)")
    rc = 1 if errors else 0
    if "--format" in argv:
        rc |= subprocess.run(["bash", os.path.join(ROOT, "tools", "format.sh"), "--check"]).returncode
    return rc


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
