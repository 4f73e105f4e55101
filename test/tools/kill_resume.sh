#!/usr/bin/env bash
# kill_resume.sh TMPRL SOURCE WORKDIR: an experiment killed at random moments (SIGINT and
# SIGKILL, moments drawn from a fixed seed) leaves a results folder that `--resume` completes
# to exactly the uninterrupted result: episodes.csv, actions.csv and summary.json byte-identical.
set -euo pipefail
set -m  # job control: background jobs get SIGINT like a foreground one, instead of ignoring it
tmprl=$(realpath "$1"); src=$(realpath "$2"); work=$3
rm -rf "$work"; mkdir -p "$work"
sed -e 's/^runs: .*/runs: 6/' -e 's/^episodes: .*/episodes: 40/' "$src/experiments/smoke.yaml" > "$work/config.yaml"
"$tmprl" experiment "$work/config.yaml" --out "$work/whole" --threads 2 > /dev/null 2>&1
whole_s=$(python3 -c "import json; print(json.load(open('$work/whole/timing.json'))['wall_seconds'])")
# Kill moments: uniform over the uninterrupted run's wall time, from a fixed seed.
moments=$(awk -v s="$whole_s" 'BEGIN { srand(2026); for (i = 0; i < 4; i++) printf "%.2f ", 0.1 + rand() * s * 0.9 }')
i=0
for at in $moments; do
  sig=$([ $((i % 2)) -eq 0 ] && echo INT || echo KILL)
  out="$work/run$i"
  "$tmprl" experiment "$work/config.yaml" --out "$out" --threads 2 > "$out.log" 2>&1 &
  pid=$!
  sleep "$at"
  kill -s "$sig" "$pid" 2>/dev/null || true
  set +e; wait "$pid" 2>/dev/null; rc=$?; set -e
  if [ "$sig" = INT ] && [ "$rc" -ne 130 ] && [ "$rc" -ne 0 ]; then echo "FAIL: SIGINT gave exit $rc"; exit 1; fi
  # (killed early, the folder may not exist yet: --resume then starts from nothing)
  done_jobs=$({ find "$out/parts" -name '*.done' 2>/dev/null || true; } | wc -l)
  "$tmprl" experiment "$work/config.yaml" --out "$out" --threads 2 --resume > "$out.resume.log" 2>&1
  for f in episodes.csv actions.csv summary.json; do
    cmp "$work/whole/$f" "$out/$f" || { echo "FAIL: SIG$sig at $at s: $f differs"; exit 1; }
  done
  echo "ok: SIG$sig at $at s (exit $rc, $done_jobs of 18 jobs finished), resumed to the uninterrupted result"
  i=$((i + 1))
done
