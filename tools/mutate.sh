#!/usr/bin/env bash
# tools/mutate.sh [--changed BASE] [ID...]: the mutation check (docs/reliability.md). Applies each
# mutant of tools/mutants.tsv in turn (a flipped comparison, an off-by-one, a dropped term, a
# changed constant, an early return) to the source, rebuilds build/ incrementally, runs the tests
# named for it, and restores the source. A mutant is killed when its tests fail, survives when
# they pass, and is invalid when the mutated code does not build. Writes build/mutate-report.md
# (each mutant, its result, the tests that killed it, its seconds) and prints the score,
# killed / (killed + survived). A manual run, like tools/fuzz.sh.
#   ID...           only those mutants
#   --changed BASE  only the mutants of files that differ from git revision BASE (committed or
#                   not): the check of one change, to run before you stop
set -uo pipefail
cd "$(dirname "$0")/.."
[ -d build ] || { echo "mutate: build/ first (tools/quickstart.sh test)"; exit 2; }
report=build/mutate-report.md
list=tools/mutants.tsv
changed="" base=""
if [ "${1:-}" = "--changed" ]; then
  [ $# -ge 2 ] || { echo "mutate: --changed needs a git revision"; exit 2; }
  git rev-parse --verify --quiet "$2^{commit}" > /dev/null || { echo "mutate: unknown revision '$2'"; exit 2; }
  base=$(git rev-parse --short "$2")
  changed=$( (git diff --name-only "$2"; git ls-files --others --exclude-standard) | sort -u)
  shift 2
fi
killed=0 survived=0 invalid=0
survivors=()
started=$SECONDS
{
  echo "# Mutation check, $(date -u +%Y-%m-%d) at $(git rev-parse --short HEAD 2>/dev/null || echo unknown)"
  echo
  echo "| mutant | file | result | killed by | seconds |"
  echo "|---|---|---|---|---|"
} > "$report"

apply() {  # apply FILE FIND REPLACE: exactly one occurrence, or exit 3
  /usr/bin/python3 - "$@" <<'PY'
import sys
path, find, repl = sys.argv[1], sys.argv[2].replace("\\n", "\n"), sys.argv[3].replace("\\n", "\n")
text = open(path).read()
n = text.count(find)
if n != 1:
    print(f"mutate: {path}: the text to find occurs {n} times", file=sys.stderr)
    sys.exit(3)
open(path, "w").write(text.replace(find, repl))
PY
}

failed_tests() {  # the names ctest lists as failed, comma-separated
  sed -n '/The following tests FAILED/,$p' build/.mutate-test.log |
    sed -nE 's/^[[:space:]]*[0-9]+ - ([^ ]+) .*/\1/p' | paste -sd, - | sed 's/,/, /g'
}

while IFS=$'\t' read -r id file find repl tests <&3; do
  case $id in ''|'#'*) continue ;; esac
  if [ $# -gt 0 ] && ! printf '%s\n' "$@" | grep -qx -- "$id"; then continue; fi
  if [ -n "$changed" ] && ! grep -qx -- "$file" <<< "$changed"; then continue; fi
  t0=$SECONDS by=""
  if [ -z "$tests" ]; then  # read collapses empty tab-separated fields: none may be empty
    echo "| $id | $file | invalid (a field is empty; write a replacement such as a comment) | | |" >> "$report"
    invalid=$((invalid + 1))
    continue
  fi
  cp "$file" "build/.mutate-backup"
  if ! apply "$file" "$find" "$repl"; then
    echo "| $id | $file | not applied (text not found once) | | |" >> "$report"
    invalid=$((invalid + 1))
    continue
  fi
  if ! cmake --build build -j2 > build/.mutate-build.log 2>&1; then
    result=invalid
    invalid=$((invalid + 1))
  elif ctest --test-dir build -R "$tests" -j2 --timeout 300 > build/.mutate-test.log 2>&1; then
    if grep -q "No tests were found" build/.mutate-test.log; then
      result="invalid (no test matches)"
      invalid=$((invalid + 1))
    else
      result=SURVIVED
      survived=$((survived + 1))
      survivors+=("$id")
    fi
  else
    result=killed
    by=$(failed_tests)
    killed=$((killed + 1))
  fi
  cp "build/.mutate-backup" "$file"
  echo "mutate: $id: $result${by:+ by $by} ($((SECONDS - t0)) s)"
  echo "| $id | $file | $result | ${by:-\`$tests\`} | $((SECONDS - t0)) |" >> "$report"
done 3< "$list"
rm -f build/.mutate-backup
cmake --build build -j2 > /dev/null 2>&1 || echo "mutate: warning: the restored tree does not build"
applied=$((killed + survived))
score=$(awk -v k="$killed" -v a="$applied" 'BEGIN { printf "%.1f", a ? 100 * k / a : 0 }')
minutes=$(awk -v s=$((SECONDS - started)) 'BEGIN { printf "%.1f", s / 60 }')
{
  echo
  echo "Killed $killed of $applied applied mutants: **$score %** (target 95 %); $invalid invalid;" \
    "$minutes minutes${base:+ (the mutants of the files changed since $base)}."
  [ ${#survivors[@]} -eq 0 ] || echo "Survivors: ${survivors[*]}."
} >> "$report"
echo "mutate: killed $killed of $applied ($score %), $invalid invalid, $minutes min; report in $report"
[ ${#survivors[@]} -eq 0 ] || echo "mutate: survivors: ${survivors[*]}"
