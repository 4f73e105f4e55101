#!/bin/bash
# deploy.sh TMPRL SOURCE_DIR WORK: tmprl deploy --quick on office-day writes its report with
# every section, its oracle and its claims, and tmp's must-hold claim holds, checked from
# episodes.csv itself; its oracle, regrets and lags agree with an independent recomputation, as
# the report's do on a deployment worked by hand; a config with a broken deployment section
# exits 2 and writes nothing.
set -u
tmprl=$1 src=$2 work=$3
py=/usr/bin/python3
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1

"$tmprl" deploy "$src/experiments/office-day.yaml" --quick --out dep --threads 2 > deploy.log 2>&1 ||
  { cat deploy.log; fail "deploy --quick"; }
for f in report.md oracle.csv claims.json episodes.csv deployment/cumulative-regret.png deployment/tmp-rl-t4-day.png \
  deployment/regret.csv deployment/figures.json \
  replays/tmp-rl.mp4 replays/tmp-rl.html; do
  [ -s "dep/$f" ] || fail "no dep/$f"
done
for section in "## Claims" "## The oracle" "## Regret and task time per day" "## Adaptation lag" \
  "## The plans through the day" "Wall time"; do
  grep -qF -- "$section" dep/report.md || fail "report.md lacks '$section'"
done
# Each agent's replays, linked from the report.
for link in "(replays/tmp-rl.mp4)" "(replays/tmp-rl.html)" "(replays/tmp.mp4)"; do
  grep -qF -- "$link" dep/report.md || fail "report.md does not link $link"
done
$py - dep <<'PY' || exit 1
import csv, json, sys
d = sys.argv[1]
rows = list(csv.DictReader(open(f"{d}/episodes.csv")))
assert {"day", "time_of_day"} <= set(rows[0]), rows[0].keys()
assert {r["agent"] for r in rows} == {"tmp", "tp-rl", "tmp-rl", "tmp-rl-t4"}
# tmp executes one plan all day, in every run: from the episodes, and as the report says.
for run in {r["run"] for r in rows}:
    plans = {r["plan"] for r in rows if r["agent"] == "tmp" and r["run"] == run}
    assert len(plans) == 1, (run, plans)
claims = json.load(open(f"{d}/claims.json"))
assert claims[0]["claim"].startswith("tmp executes the same plan all day") and claims[0]["holds"] is True, claims[0]
assert len(claims) == 4 and claims[3]["holds"] is None  # one day: day 5 against day 1 does not apply
oracle = list(csv.DictReader(open(f"{d}/oracle.csv")))
windows = {(o["from"], o["to"]) for o in oracle}
assert len(windows) == 11 and len(oracle) == 33, (len(windows), len(oracle))
for w in windows:
    assert sum(o["best"] == "1" for o in oracle if (o["from"], o["to"]) == w) == 1, w
# The class break makes the top door worse than it is at 09:00.
cost = {(o["from"], o["plan"].split()[0]): float(o["cost_mean"]) for o in oracle}
assert cost[("10:50", "approach(door_top)")] > cost[("08:30", "approach(door_top)")], cost
print("ok: report, oracle and claims; tmp kept one plan in every run")
PY
# The report's oracle, regrets and lags against a recomputation of their own, on this deployment
# and on one worked by hand (test/tools/check_deployment.py).
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
$py "$here/check_deployment.py" dep || fail "the deployment's figures disagree with the recomputation"
$py "$here/check_deployment.py" --hand "$here/../../tools/deployment_report.py" hand ||
  fail "the report disagrees with the hand-worked deployment"

# Results are never silently replaced: a second deploy into the folder refuses and changes nothing.
before=$(find dep -type f | sort | xargs md5sum)
out=$("$tmprl" deploy "$src/experiments/office-day.yaml" --quick --out dep 2>&1); rc=$?
[ $rc -eq 2 ] || fail "a second deploy exited $rc: $out"
case $out in *--resume*) ;; *) fail "a second deploy said: $out" ;; esac
[ "$(find dep -type f | sort | xargs md5sum)" = "$before" ] || fail "a refused deploy changed dep/"

# A broken deployment section: exit 2, a file:line:col error, and nothing written.
cat > bad.yaml <<YAML
world: office-day
deployment:
  day: {from: "18:00", to: "08:00"}
  tasks: [{from: start_area, to: target}]
YAML
out=$("$tmprl" deploy bad.yaml --quick --out bad 2>&1); rc=$?
[ $rc -eq 2 ] || fail "a bad deployment exited $rc: $out"
case $out in *"bad.yaml:3:8: error: the working day ends"*) ;; *) fail "bad deployment said: $out" ;; esac
[ ! -e bad ] || fail "a refused deployment wrote bad/"
out=$("$tmprl" deploy "$src/experiments/smoke.yaml" --out nodep 2>&1); rc=$?
[ $rc -eq 2 ] || fail "a config without deployment exited $rc"
echo "ok: bad deployments exit 2 and write nothing"
