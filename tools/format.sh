#!/usr/bin/env bash
# clang-format-14 over every C++ file of the project, against the repo's .clang-format.
#   tools/format.sh          reformat in place
#   tools/format.sh --check  list the files that differ and exit 1 if any does (CI runs this)
set -euo pipefail
cd "$(dirname "$0")/.."
command -v clang-format-14 >/dev/null || { echo "format: clang-format-14 is missing (tools/install-deps.sh)" >&2; exit 2; }
mapfile -t files < <(git ls-files '*.cpp' '*.hpp' '*.h' '*.cc')
if [ "${1:-}" = --check ]; then
  bad=()
  for f in "${files[@]}"; do clang-format-14 --dry-run -Werror "$f" >/dev/null 2>&1 || bad+=("$f"); done
  if [ ${#bad[@]} -gt 0 ]; then
    printf 'format: %s differs from .clang-format\n' "${bad[@]}" >&2
    echo "format: run tools/format.sh to fix ${#bad[@]} file(s)" >&2
    exit 1
  fi
  echo "format: all ${#files[@]} C++ files match .clang-format"
else
  clang-format-14 -i "${files[@]}"
fi
