#!/usr/bin/env bash
# kill_resume.sh TMPRL SOURCE WORKDIR: an experiment killed mid-run (SIGINT and SIGKILL, on
# events: once k jobs have finished, or while a job's part file is being written) leaves a
# results folder that `--resume` completes to exactly the uninterrupted result: episodes.csv,
# actions.csv and summary.json byte-identical. Every kill is checked to have landed mid-run:
# some jobs finished, not all (0 < done < 18), and the exit was 130 (SIGINT) or 137 (SIGKILL).
set -euo pipefail
set -m  # job control: background jobs get SIGINT like a foreground one, instead of ignoring it
tmprl=$(realpath "$1"); src=$(realpath "$2"); work=$3
rm -rf "$work"; mkdir -p "$work"
sed -e 's/^runs: .*/runs: 6/' -e 's/^episodes: .*/episodes: 40/' "$src/experiments/smoke.yaml" > "$work/config.yaml"
"$tmprl" experiment "$work/config.yaml" --out "$work/whole" --threads 2 > /dev/null 2>&1
total=18
# Trials: signal, jobs finished before the kill, and whether to wait until an unfinished job's
# part file holds episodes (a kill while the part is being written).
i=0
for trial in INT:2:0 KILL:5:0 INT:3:1 KILL:9:1; do
  IFS=: read -r sig after mid_part <<< "$trial"
  out="$work/run$i"
  "$tmprl" experiment "$work/config.yaml" --out "$out" --threads 2 > "$out.log" 2>&1 &
  pid=$!
  count_done() { { find "$out/parts" -name '*.done' 2>/dev/null || true; } | wc -l; }
  # A job part under way: its episodes file has a header and at least 3 rows, and no .done.
  part_under_way() {
    for f in "$out"/parts/*.episodes.csv; do
      [ -f "$f" ] || continue
      [ -f "${f%.episodes.csv}.done" ] && continue
      [ "$(wc -l < "$f")" -ge 4 ] && return 0
    done
    return 1
  }
  while [ "$(count_done)" -lt "$after" ] || { [ "$mid_part" = 1 ] && ! part_under_way; }; do
    kill -0 "$pid" 2>/dev/null || { echo "FAIL: the run ended before its kill event ($trial)"; exit 1; }
    sleep 0.01
  done
  kill -s "$sig" "$pid"
  set +e; wait "$pid" 2>/dev/null; rc=$?; set -e
  want=$([ "$sig" = INT ] && echo 130 || echo 137)
  [ "$rc" -eq "$want" ] || { echo "FAIL: SIG$sig gave exit $rc, not $want ($(tail -1 "$out.log"))"; exit 1; }
  done_jobs=$(count_done)
  if [ "$done_jobs" -le 0 ] || [ "$done_jobs" -ge "$total" ]; then
    echo "FAIL: SIG$sig did not land mid-run: $done_jobs of $total jobs were done"; exit 1
  fi
  "$tmprl" experiment "$work/config.yaml" --out "$out" --threads 2 --resume > "$out.resume.log" 2>&1
  for f in episodes.csv actions.csv summary.json; do
    cmp "$work/whole/$f" "$out/$f" || { echo "FAIL: SIG$sig after $after jobs: $f differs"; exit 1; }
  done
  echo "ok: SIG$sig after $after finished jobs$([ "$mid_part" = 1 ] && echo ", a part under way") (exit $rc, $done_jobs of $total done), resumed to the uninterrupted result"
  i=$((i + 1))
done
