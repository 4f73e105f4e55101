#!/bin/bash
# day_world.sh TMPRL SOURCE_DIR WORK: the day world from the command line. check lists its people,
# crowds and door windows; navigate --json reports the clock and the person contacts; episode
# --at and an experiment's time_of_day move when episodes happen (and so what they cost); an
# experiment on it is byte-identical with 1 and 2 threads, people files included; render draws
# the people at a moment; bench crowd prints its keys.
set -u
tmprl=$1 src=$2 work=$3
py=/usr/bin/python3
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1

# check: what is in the day.
"$tmprl" check "$src/worlds/office-day.yaml" > check.txt || fail "check office-day"
for want in "crowds: 1" "class_break      30 people in 8 regions" "10:50-11:10, 12:50-13:10, 14:50-15:10" \
  "12:00-13:00 opens after N(90 s, 30 s)" "17:30-24:00 never opens" "people: 2" "visitor"; do
  grep -qF -- "$want" check.txt || fail "check lacks '$want'"
done

# The real floor's day: class breaks in its main corridor, l3_414b's doors by the time of day.
"$tmprl" check "$src/worlds/bwi-3ne-day.yaml" > check3ne.txt || fail "check bwi-3ne-day"
for want in "class_break      15 people in 1 regions" "l3_400" "17:30-24:00 never opens" "walker"; do
  grep -qF -- "$want" check3ne.txt || fail "check of bwi-3ne-day lacks '$want'"
done

# navigate --json: the start's time of day and the contacts, counted by who moved.
"$tmprl" navigate "$src/worlds/office-day.yaml" --from start_area --to door_top@corridor_n8 --doors closed \
  --time-of-day 10:55 --seed 3 --json > nav.json || fail "navigate at 10:55 did not reach"
$py - nav.json <<'PY' || exit 1
import json, sys
j = json.load(open(sys.argv[1]))
assert j["time_of_day"] == "10:55:00", j["time_of_day"]
c = j["person_contacts"]
assert c["total"] == c["robot_moving"] + c["robot_stopped"], c
assert c["robot_moving"] == 0, c
assert j["outcome"] == "reached", j["outcome"]
PY
out=$("$tmprl" navigate office-day --to door_top@corridor_n8 --at 9:61 2>&1); rc=$?
[ $rc -eq 2 ] || fail "navigate --at 9:61 exited $rc"
case $out in *"--time-of-day takes a time of day"*) ;; *) fail "navigate --at 9:61 said: $out" ;; esac

# An experiment in the class break: 1 and 2 threads give the same bytes, people files included.
cat > day.yaml <<YAML
world: $src/worlds/office-day.yaml
agents: [tmp, tmp-rl]
runs: 2
episodes: 2
seed: 5
time_of_day: "10:52"
tasks:
  - {name: to_n8, from: start_area, to: corridor_n8}
YAML
sed 's/"10:52"/"09:00"/' day.yaml > morning.yaml
"$tmprl" experiment day.yaml --out one --threads 1 > /dev/null 2>&1 || fail "experiment, 1 thread"
"$tmprl" experiment day.yaml --out two --threads 2 > /dev/null 2>&1 || fail "experiment, 2 threads"
"$tmprl" experiment morning.yaml --out morning --threads 2 > /dev/null 2>&1 || fail "experiment at 09:00"
for f in episodes.csv actions.csv; do cmp -s one/$f two/$f || fail "$f differs between 1 and 2 threads"; done
diff -r one/trajectories two/trajectories > /dev/null || fail "trajectories differ between 1 and 2 threads"
n=$(ls one/trajectories/*-people.csv 2>/dev/null | wc -l)
[ "$n" -gt 0 ] || fail "no people files beside the drives"
[ "$(ls one/trajectories | wc -l)" -eq $((2 * n)) ] || fail "not one people file per drive"
cmp -s one/episodes.csv morning/episodes.csv && fail "the class break and 09:00 cost the same"
$py - one/trajectories/job0000-tmp-run000-ep0000-people.csv <<'PY' || exit 1
import csv, sys, collections
rows = list(csv.DictReader(open(sys.argv[1])))
at = collections.Counter(r["t"] for r in rows)
assert max(at.values()) >= 20, "fewer than 20 people at any moment of the class break: %d" % max(at.values())
assert {"t", "name", "x", "y", "radius"} <= set(rows[0]), rows[0]
PY

# episode --at: the config it runs says when.
"$tmprl" episode "$src/worlds/office-day.yaml" --from start_area --to corridor_n8 --agent tmp --episodes 1 \
  --time-of-day 14:55 --out ep > /dev/null 2>&1 || fail "episode --at 14:55"
grep -qF 'time_of_day: "14:55"' ep/config.yaml || fail "episode --at is not in its config"
out=$("$tmprl" episode office-day --from start_area --to corridor_n8 --at 25:00 --out ep25 2>&1); rc=$?
[ $rc -eq 2 ] || fail "episode --at 25:00 exited $rc"
[ ! -e ep25 ] || fail "episode --at 25:00 wrote its folder"

# render: the people at a moment change the map, and not the same way at another moment.
traj=one/trajectories/job0000-tmp-run000-ep0000.csv
people=${traj%.csv}-people.csv
"$tmprl" render office-day --trajectory "$traj" --out bare.png > /dev/null || fail "render without people"
"$tmprl" render office-day --trajectory "$traj" --people "$people" --at 30 --out at30.png > /dev/null \
  || fail "render --people"
"$tmprl" render office-day --trajectory "$traj" --people "$people" --at 60 --out at60.png > /dev/null \
  || fail "render --people at 60"
"$tmprl" render office-day --trajectory "$traj" --people "$people" --at 30 --perspective --out p30.png \
  > /dev/null || fail "render --people --perspective"
cmp -s bare.png at30.png && fail "the people did not change the map"
cmp -s at30.png at60.png && fail "the people stood still for 30 s"

# bench crowd: its keys, on a short drive.
"$tmprl" bench crowd --scale 0.05 --out crowd.json > crowd-stdout.json || fail "bench crowd"
$py - crowd-stdout.json <<'PY' || exit 1
import json, sys
j = json.load(open(sys.argv[1]))
for k in ("rtf", "people", "person_step_us", "person_contacts"):
    assert k in j, k
assert j["people"] >= 30, j["people"]
assert j["rtf"] > 0 and j["person_step_us"] >= 0
PY
echo "day world: ok"
