#!/usr/bin/env bash
# deploy_weeks.sh TMPRL SOURCE OUT: two weeks on a traced world end to end (tmprl deploy --quick on
# test/data/traces/two_rooms_weeks.yaml): the deployment check recomputes the regrets from the
# dated oracle, the truth file's dates and the periodic learner's two claims; the claims are
# marked (true or false, not null); door_predictions.csv holds the held-out week.
set -euo pipefail
tmprl=$1 src=$2 out=$3
rm -rf "$out"
"$tmprl" deploy "$src/test/data/traces/two_rooms_weeks.yaml" --quick --threads 2 --out "$out" > /dev/null 2>&1
/usr/bin/python3 "$src/test/tools/check_deployment.py" "$out"
grep -q ",day$" <(head -1 "$out/oracle.csv") || { echo "weeks: the oracle has no day column"; exit 1; }
/usr/bin/python3 - "$out" <<'PY'
import csv, json, sys
out = sys.argv[1]
claims = {c["claim"][:20]: c for c in json.load(open(f"{out}/claims.json"))}
for key in ("in the last week (da", "predicting the doors"):
    assert key in claims and claims[key]["holds"] in (True, False), f"weeks: claim '{key}' is not marked: {claims.get(key)}"
rows = list(csv.DictReader(open(f"{out}/door_predictions.csv")))
assert rows and {int(r["day"]) for r in rows} == set(range(8, 15)), "weeks: the held-out week is days 8-14"
states = list(csv.DictReader(open(f"{out}/door_states.csv")))
assert len(states) == 14 * 4, f"weeks: {len(states)} truth rows, not 14 days x 4 samples"
print("weeks: both claims marked, the held-out week predicted")
PY
