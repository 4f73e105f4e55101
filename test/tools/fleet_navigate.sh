#!/bin/sh
# fleet_navigate.sh TMPRL WORKDIR: a fleet's navigation from the command line (docs/fleet.md):
# in office-fleet, alpha drives from the start area to the printer while beta drives from the
# printer to the start area; both reach, beta (robot 1) gives way, nobody moving touches anybody;
# the recording holds every robot, and the replay page and video are drawn from it; the same seed
# gives the same recording, byte for byte; a robot the fleet does not have is exit 2.
set -e
tmprl=$1; work=$2
rm -rf "$work"; mkdir -p "$work"
"$tmprl" navigate office-fleet --to printer --also beta=start_area --doors open --seed 2 --json \
  --record "$work/fleet.rec" > "$work/fleet.json"
"$tmprl" navigate office-fleet --to printer --also beta=start_area --doors open --seed 2 --json \
  --record "$work/again.rec" > /dev/null
cmp "$work/fleet.rec" "$work/again.rec"
/usr/bin/python3 - "$work/fleet.json" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
robots = {r["robot"]: r for r in j["robots"]}
assert set(robots) == {"alpha", "beta"}, robots
assert all(r["outcome"] == "reached" for r in robots.values()), robots
assert robots["alpha"]["gave_way"] == 0 and robots["beta"]["gave_way"] >= 1, robots
assert j["robot_touches_by_a_moving_robot"] == 0, j
PY
zcat "$work/fleet.rec" | head -1 | grep -q '"fleet":\[{"name":"alpha"'
zcat "$work/fleet.rec" | sed -n 2p | grep -q '"others":'
"$tmprl" replay "$work/fleet.rec" --html "$work/fleet.html" --video "$work/fleet.mp4" > /dev/null
test -s "$work/fleet.html" && test -s "$work/fleet.mp4"
set +e
"$tmprl" navigate office-fleet --to printer --also delta=kitchen > /dev/null 2>&1
code=$?
set -e
test "$code" = 2 || { echo "an unknown robot gave exit $code, not 2"; exit 1; }
echo "the fleet navigated, gave way and was recorded"
