#!/usr/bin/env bash
# slurm_cluster.sh TMPRL SOURCE WORKDIR: `tmprl slurm` on a real one-node Slurm cluster
# (tools/slurm/local-cluster.sh, started here and stopped afterwards unless it was running).
#   1. smoke.yaml as a 3-task array plus merge gives byte-identical files to one unsharded run;
#   2. a longer config with one task killed mid-run: the merge is cancelled, the task is
#      resubmitted alone, resumes, and the merge gives the unsharded result again;
#   3. merge refuses a mismatched shard and an incomplete set, and writes nothing.
set -euo pipefail
tmprl=$(realpath "$1"); src=$(realpath "$2"); work=$3
rm -rf "$work"; mkdir -p "$work"; work=$(realpath "$work")
cluster="$src/tools/slurm/local-cluster.sh"
export TMPRL_SLURM_DIR=${TMPRL_SLURM_DIR:-/tmp/tmprl-slurm}
export SLURM_CONF=$TMPRL_SLURM_DIR/slurm.conf

started=0
if ! { [ -f "$TMPRL_SLURM_DIR/slurmctld.pid" ] && kill -0 "$(cat "$TMPRL_SLURM_DIR/slurmctld.pid")" 2>/dev/null; }; then
  started=1
fi
"$cluster" start
[ "$started" = 1 ] && trap '"$cluster" stop' EXIT

fail() { echo "FAIL: $*"; exit 1; }
wait_gone() {  # wait_gone JOB...: until squeue lists none of them
  for _ in $(seq 1 240); do
    [ -z "$(squeue -h -j "$(IFS=,; echo "$*")" 2>/dev/null)" ] && return 0
    sleep 0.5
  done
  squeue; fail "jobs $* still queued after 120 s"
}
ids() { tail -1 "$1/slurm/jobs.txt"; }  # "array A tasks T merge M"
same() {  # same DIR_A DIR_B: the files one run writes are byte-identical
  for f in episodes.csv actions.csv summary.json config.yaml; do
    cmp "$1/$f" "$2/$f" || fail "$f differs between $1 and $2"
  done
}

# 1. The whole array.
"$tmprl" experiment "$src/experiments/smoke.yaml" --out "$work/whole" --threads 2 > /dev/null 2>&1
"$tmprl" slurm "$src/experiments/smoke.yaml" --out "$work/array" --shards 3 --submit
read -r _ a _ _ _ m <<< "$(ids "$work/array")"
wait_gone "$a" "$m"
same "$work/whole" "$work/array"
echo "ok: a 3-task array merged gives the unsharded result"

# 2. One task killed mid-run, then resubmitted alone.
sed -e 's/^runs: .*/runs: 6/' -e 's/^episodes: .*/episodes: 60/' "$src/experiments/smoke.yaml" > "$work/long.yaml"
"$tmprl" experiment "$work/long.yaml" --out "$work/long-whole" --threads 2 > /dev/null 2>&1
"$tmprl" slurm "$work/long.yaml" --out "$work/long" --shards 3 --submit --hold
read -r _ a _ _ _ m <<< "$(ids "$work/long")"
scontrol release "${a}_2"
parts="$work/long/shards/2/parts"
for _ in $(seq 1 240); do
  [ -d "$parts" ] && [ "$(find "$parts" -name '*.done' | wc -l)" -ge 1 ] && break
  sleep 0.1
done
scancel --signal=KILL "${a}_2"
scancel "${a}_2"
done_before=$(find "$parts" -name '*.done' | wc -l)
[ "$done_before" -ge 1 ] && [ "$done_before" -lt 6 ] || fail "task 2 was not killed mid-run ($done_before of 6 jobs done)"
scontrol release "${a}_[0-1]"
wait_gone "$a" "$m"
[ ! -e "$work/long/episodes.csv" ] || fail "the merge ran although a task was killed"
"$tmprl" slurm "$work/long.yaml" --out "$work/long" --shards 3 --submit --tasks 2
read -r _ a2 _ _ _ m2 <<< "$(ids "$work/long")"
wait_gone "$a2" "$m2"
grep -q "already done" "$work/long/slurm/logs/task-2.out" || fail "the resubmitted task did not resume"
same "$work/long-whole" "$work/long"
echo "ok: killed after $done_before of 6 jobs, resubmitted alone, merged to the unsharded result"

# 3. Refusals.
set +e
out=$("$tmprl" merge "$work/array/shards/0" "$work/array/shards/1" "$work/long/shards/2" --out "$work/mixed" 2>&1); rc=$?
set -e
[ "$rc" -ne 0 ] && grep -q "refusing to merge: .* holds a different experiment config" <<< "$out" || fail "mismatched shard: $out"
[ ! -e "$work/mixed/episodes.csv" ] || fail "a refused merge wrote episodes.csv"
set +e
out=$("$tmprl" merge "$work/array/shards/0" "$work/array/shards/1" --out "$work/partial" 2>&1); rc=$?
set -e
[ "$rc" -ne 0 ] && grep -q "refusing to merge: 2 of 6 jobs are finished in none of the folders" <<< "$out" || fail "incomplete set: $out"
[ ! -e "$work/partial/episodes.csv" ] || fail "a refused merge wrote episodes.csv"
echo "ok: mismatched and incomplete shard sets are refused"
