#!/usr/bin/env bash
# cli_habits.sh TMPRL SOURCE WORKDIR: results are never silently replaced, --version, and every
# documented exit code (0, 1, 2, 3, 130) from a real command.
set -uo pipefail
tmprl=$(realpath "$1"); src=$(realpath "$2"); work=$3
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
rm -rf "$work"; mkdir -p "$work"; cd "$work" || exit 1
smoke="$src/experiments/smoke.yaml"

# A second run into the same folder refuses, naming --resume and --force, and changes nothing.
expect 0 "30 episodes" "$tmprl" experiment "$smoke" --out r
echo "my notes" > r/notes.txt
before=$(find r -type f | sort | xargs md5sum)
expect 2 "--resume" "$tmprl" experiment "$smoke" --out r
grep -qF -- "--force" <<< "$out" || fail "the refusal does not name --force: $out"
[ "$(find r -type f | sort | xargs md5sum)" = "$before" ] || fail "a refused run changed the folder"
echo "ok: the same config is refused with --resume and --force named, the folder byte-identical"

# Another config: refused, saying how the configs differ.
sed 's/^seed: .*/seed: 99/' "$smoke" > other.yaml
expect 2 "seed: 7 in the folder, 99 now" "$tmprl" experiment other.yaml --out r
expect 2 "--resume cannot go on" "$tmprl" experiment other.yaml --out r --resume
[ "$(find r -type f | sort | xargs md5sum)" = "$before" ] || fail "a refused run changed the folder"
echo "ok: a different config is refused with its difference named"

# --force replaces the results once the new ones are complete; the user's file survives.
expect 0 "30 episodes" "$tmprl" experiment other.yaml --out r --force
grep -q "^seed: 99" r/config.yaml || fail "--force did not replace config.yaml"
[ "$(cat r/notes.txt)" = "my notes" ] || fail "--force touched the user's file"
[ ! -e r/.tmprl-staging ] || fail "--force left its staging folder"
"$tmprl" experiment other.yaml --out fresh > /dev/null 2>&1 || fail "a fresh run failed"
for f in episodes.csv actions.csv; do cmp -s r/$f fresh/$f || fail "--force results differ from a fresh run: $f"; done
expect 2 "exclude each other" "$tmprl" experiment other.yaml --out r --resume --force
echo "ok: --force replaced the results as a fresh run writes them, and kept notes.txt"

# merge, episode and reproduce refuse in the same way.
expect 0 "merged" "$tmprl" merge r --out m
expect 2 "--force" "$tmprl" merge r --out m
expect 0 "reward" "$tmprl" episode slow_door --agent tmp --from west_end --to room_b --episodes 1 --out e
expect 2 "already holds the results of this run" "$tmprl" episode slow_door --agent tmp --from west_end --to room_b --episodes 1 --out e
expect 2 "episodes: 1 in the folder, 2 now" "$tmprl" episode slow_door --agent tmp --from west_end --to room_b --episodes 2 --out e
mkdir -p p && printf '# tmprl reproduce\nworld: office\nquick: true\n' > p/reproduce.yaml
expect 2 "quick: true in the folder, false now" "$tmprl" reproduce --out p
echo "ok: merge, episode and reproduce refuse too"

# --version, and the build recorded in the results.
expect 0 "revision" "$tmprl" --version
for lib in tmprl bullet ompl clingo; do grep -q "^$lib " <<< "$out" || fail "--version lacks $lib: $out"; done
version=$(sed -n 's/^tmprl //p' <<< "$out")
/usr/bin/python3 - "$version" r/summary.json r/timing.json <<'PY' || fail "summary.json or timing.json lacks the build"
import json, sys
for f in sys.argv[2:]:
    b = json.load(open(f))["build"]
    assert b["tmprl"] == sys.argv[1] and b["revision"] and b["bullet"] and b["ompl"], (f, b)
PY
echo "ok: --version prints $version and the libraries; summary.json and timing.json record the build"

# Every exit code.
expect 0 "regions" "$tmprl" check office
expect 1 "cannot" "$tmprl" navigate small --from west_end --to desk_b --trajectory /proc/tmprl/drive.csv
expect 2 "error: door 'door' does not sit in a wall" "$tmprl" check "$src/test/data/broken_worlds/06_door_not_in_wall.yaml"
expect 2 "Run with --help" "$tmprl" navigate small --no-such-option
expect 3 "outcome: no_path" "$tmprl" navigate small --from west_end --to desk_a --doors closed
expect 0 "Exit codes:" "$tmprl" --help
sed -e 's/^runs: .*/runs: 6/' -e 's/^episodes: .*/episodes: 40/' "$smoke" > long.yaml
"$tmprl" experiment long.yaml --out killed --threads 1 > killed.log 2>&1 &
pid=$!
# Wait for the first finished job (an event, not a time), then interrupt.
while [ -z "$(find killed/parts -name '*.done' 2>/dev/null)" ]; do
  kill -0 "$pid" 2>/dev/null || fail "the run ended before its first job was done"
  sleep 0.05
done
kill -INT "$pid"
wait "$pid"; rc=$?
[ "$rc" -eq 130 ] || fail "SIGINT mid-run gave exit $rc: $(cat killed.log)"
grep -qF -- "--resume" killed.log || fail "the interrupted run does not suggest --resume"
done_jobs=$(find killed/parts -name '*.done' | wc -l)
[ "$done_jobs" -gt 0 ] && [ "$done_jobs" -lt 18 ] || fail "the interrupt did not land mid-run ($done_jobs of 18 jobs)"
echo "ok: exit codes 0, 1, 2, 3 and 130 ($done_jobs of 18 jobs finished when interrupted)"
