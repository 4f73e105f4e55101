#!/bin/bash
# fleet_deploy.sh TMPRL SOURCE_DIR WORK: tmprl deploy --quick on office-fleet (three robots, each
# way of learning) writes fleet.csv, summary.json's fleet measures, the report's fleet section
# and its two claims, the no-touch one holding; its measures, lags and claims agree with an
# independent recomputation (check_deployment.py); every robot works and both learners run.
set -u
tmprl=$1 src=$2 work=$3
py=/usr/bin/python3
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1

"$tmprl" deploy "$src/experiments/office-fleet.yaml" --quick --out dep --threads 2 > deploy.log 2>&1 ||
  { cat deploy.log; fail "deploy --quick"; }
for f in report.md oracle.csv claims.json episodes.csv fleet.csv deployment/fleet.png deployment/figures.json; do
  [ -s "dep/$f" ] || fail "no dep/$f"
done
for section in "## The fleet" "single-robot oracle, which ignores the other robots" "makespan (s)" \
  "mean lag (episodes per robot)"; do
  grep -qF -- "$section" dep/report.md || fail "report.md lacks '$section'"
done
$py "$src/test/tools/check_deployment.py" dep || fail "the fleet's figures disagree with the recomputation"
$py - dep <<'PY' || exit 1
import csv, json, sys
d = sys.argv[1]
claims = {c["claim"]: c for c in json.load(open(f"{d}/claims.json"))}
touch = claims["no robot-robot contact is made by a moving robot (must hold)"]
assert touch["holds"] is True, touch
shared = [c for k, c in claims.items() if k.startswith("a fleet of tmp-rl-shared adapts")]
assert len(shared) == 1 and shared[0]["holds"] in (True, False), shared
rows = list(csv.DictReader(open(f"{d}/fleet.csv")))
robots = {(r["agent"], r["robot"]) for r in rows}
assert robots == {(a, r) for a in ("tmp-rl", "tmp-rl-shared") for r in ("alpha", "beta", "gamma")}, robots
assert {r["learner"] for r in rows if r["agent"] == "tmp-rl-shared"} == {"0"}
assert sum(int(r["synergies"]) for r in rows) > 0, "no door was found opened by another robot"
print(f"ok: {len(rows)} fleet episodes; shared-learning claim {shared[0]['holds']}")
PY
echo "ok: the fleet's quick deployment"
