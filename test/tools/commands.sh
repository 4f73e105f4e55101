#!/bin/bash
# commands.sh TMPRL SOURCE_DIR WORK: behaviours of the program that no other test covers.
# tmprl plan's exits and options; navigate --json's fields on a static world; import-ros
# --start; a rendered PNG that shows the world and the drive; reproduce --world bwi-3ne --quick.
set -u
tmprl=$1 src=$2 work=$3
py=/usr/bin/python3
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1

# plan: the best plan, --first (fewest actions), --rho, --bound, --horizon, clingo, and errors.
expect 0 "quality -12.004, 3 actions (native backend)" "$tmprl" plan small --from west_end --to room_b
expect 0 "3 actions (clingo backend)" "$tmprl" plan small --from west_end --to room_b --backend clingo
printf 'near(door_b),in(corridor)\topen_door(door_b)\t-1000\n' > rho.tsv
expect 0 "go_through(door_ab)" "$tmprl" plan small --from west_end --to room_b --rho rho.tsv
expect 3 "no plan beats the bound" "$tmprl" plan small --from west_end --to room_b --bound 0
expect 2 "no plan reaches the goal within 2 actions" "$tmprl" plan small --from west_end --to room_b --horizon 2
expect 2 "unknown landmark 'nowhere'" "$tmprl" plan small --from nowhere --to room_b
expect 2 "unknown region 'attic'" "$tmprl" plan small --from west_end --to attic
printf 'garbage\n' > bad.tsv
expect 2 "bad.tsv:1:1: error: unknown state key 'garbage'" "$tmprl" plan small --from west_end --to room_b --rho bad.tsv
first=$("$tmprl" plan small --from west_end --to room_b --first --rho rho.tsv | tail -1)
case $first in *"3 actions"*) ;; *) fail "--first did not give the fewest actions: $first" ;; esac

# navigate --json on a static world: every field, and values that agree with the trajectory.
"$tmprl" navigate small --from west_end --to desk_b --doors open --seed 2 --json --trajectory t.csv > nav.json ||
  fail "navigate small"
$py - nav.json t.csv <<'PY' || exit 1
import csv, json, sys
j = json.load(open(sys.argv[1]))
for k in ["world", "from", "to", "seed", "outcome", "sim_time_s", "start_time_s", "path_length_m",
          "distance_driven_m", "replans", "plan_status", "final_pose", "blocked_door", "contact_time_s",
          "time_of_day", "person_contacts"]:
    assert k in j, k
assert j["outcome"] == "reached" and j["world"] == "small" and j["seed"] == 2, j
rows = list(csv.DictReader(open(sys.argv[2])))
assert abs(float(rows[-1]["t"]) - j["sim_time_s"]) < 0.06, (rows[-1]["t"], j["sim_time_s"])
assert abs(float(rows[-1]["x"]) - j["final_pose"][0]) < 1e-3, (rows[-1], j["final_pose"])
assert j["path_length_m"] <= j["distance_driven_m"] + 0.5, j
assert j["person_contacts"] == {"robot_moving": 0, "robot_stopped": 0, "total": 0}
PY

# A rendered PNG shows the world and the drive: walls dark, floor light, and the drive, coloured
# pixels that the same picture without it lacks.
"$tmprl" render small --trajectory t.csv=drive --doors open --out drive.png > /dev/null || fail "render"
"$tmprl" render small --doors open --out empty.png > /dev/null || fail "render without a drive"
$py - drive.png empty.png <<'PY' || exit 1
import sys
import matplotlib.image as mpimg
img = mpimg.imread(sys.argv[1])[:, :, :3]
bare = mpimg.imread(sys.argv[2])[:, :, :3]
h, w, _ = img.shape
assert (w, h) == (1024, 768), (w, h)
dark = (img.sum(axis=2) < 0.6).mean()
light = (img.sum(axis=2) > 2.4).mean()
assert dark > 0.0003 and light > 0.3, (dark, light)
changed = (abs(img - bare).sum(axis=2) > 0.3)
saturated = (img.max(axis=2) - img.min(axis=2)) > 0.25
drive = (changed & saturated).mean()
assert drive > 0.001, f"the drive covers {drive:.5f} of the picture"
PY

# import-ros --start: the written world starts at the named landmark.
m="$src/worlds/maps/bwi-3ne"
expect 0 "" "$tmprl" import-ros "$m/3ne.yaml" --doors "$m/doors.yaml" --locations "$m/locations.yaml" \
  --objects "$m/objects.yaml" --start o3_402 --out imported.yaml
grep -qx "start: {landmark: o3_402}" imported.yaml || fail "import-ros --start: $(grep '^start' imported.yaml)"
expect 0 "start: (-9.60, 18.55" "$tmprl" check imported.yaml
expect 2 "o3_nowhere" "$tmprl" import-ros "$m/3ne.yaml" --doors "$m/doors.yaml" --locations "$m/locations.yaml" \
  --objects "$m/objects.yaml" --start o3_nowhere --out never.yaml
[ ! -e never.yaml ] || fail "a refused import wrote never.yaml"

# reproduce on the real floor, quick: the report and every claim marked.
"$tmprl" reproduce --world bwi-3ne --quick --out paper3ne --threads 2 > reproduce.log 2>&1 ||
  { tail -5 reproduce.log; fail "reproduce --world bwi-3ne"; }
grep -q "bwi-3ne" paper3ne/report.md || fail "the report does not name the floor"
n_claims=$(grep -cE "\*\*(holds|does not hold)\*\*" paper3ne/report.md)
[ "$n_claims" -ge 4 ] || fail "the report marks $n_claims claims"
echo "ok: plan, navigate --json, render, import-ros --start and reproduce --world bwi-3ne"
