#!/usr/bin/env bash
# The README's two set-up commands on a fresh Debian 12 machine.
#   tools/quickstart.sh run    install, build (Release) and run the main job into results/
#   tools/quickstart.sh test   install, build (Release) and run every test
set -euo pipefail
cd "$(dirname "$0")/.."

mode=${1:-}
case "$mode" in run|test) ;; *) echo "usage: $0 run|test" >&2; exit 64 ;; esac

bash tools/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j2

if [ "$mode" = test ]; then
  ctest --test-dir build --output-on-failure -j2
  exit 0
fi

out=${TMPRL_RESULTS:-results}
mkdir -p "$out"
build/bin/tmprl check office | tee "$out/office-check.txt"
build/bin/tmprl navigate office --from start_area --to mail_room --seed 1 --json \
  --trajectory "$out/navigate-office.csv" | tee "$out/navigate-office.json"
# Each run replaces the results of the previous one (--force: once the new ones are complete).
# The paper, reduced to about a minute: Table 2, the three agents, transfer, report.md.
build/bin/tmprl reproduce --quick --out "$out/paper" --force
# The same on the paper's real floor, BWI 3NE (a ROS map with BWI's doors and regions).
build/bin/tmprl reproduce --world bwi-3ne --quick --out "$out/paper-bwi-3ne" --force
# The slow-door world, where learning pays off quickly; it draws its own maps and plots.
build/bin/tmprl experiment experiments/smoke.yaml --out "$out/slow_door" --force
build/bin/tmprl render office --trajectory "$out/navigate-office.csv=start_area to mail_room" --doors open \
  --out "$out/navigate-office.png"
build/bin/tmprl bench sim --out "$out/bench/sim.json"
build/bin/tmprl bench nav --out "$out/bench/nav.json"
build/bin/tmprl bench wait --out "$out/bench/wait.json"
build/bin/tmprl bench experiment --out "$out/bench/experiment.json"
build/bin/tmprl bench render --out "$out/bench/render.json"
build/bin/tmprl bench realmap --out "$out/bench/realmap.json"
build/bin/tmprl bench crowd --out "$out/bench/crowd.json"
build/bin/tmprl bench fleet --out "$out/bench/fleet.json"
build/bin/tmprl bench segmentation --out "$out/bench/segmentation.json"
# Any building from its map: a real BWI floor imported from its SLAM map alone, drawn and checked.
build/bin/tmprl import-ros worlds/maps/bwi-floors/1/1.yaml --out "$out/floor1/world.yaml" --picture "$out/floor1/world.png"
build/bin/tmprl check "$out/floor1/world.yaml" > "$out/floor1/check.txt"
# A fleet: the office's day with three robots (docs/fleet.md), checked and drawn, each robot in its colour.
build/bin/tmprl check office-fleet > "$out/office-fleet-check.txt"
build/bin/tmprl render office-fleet --out "$out/office-fleet.png"
# The day: a class break in the office's north corridor, drawn with its people.
build/bin/tmprl navigate office-day --from start_area --to door_top@corridor_n8 --doors closed --time-of-day 10:52 \
  --seed 1 --json --trajectory "$out/class-break.csv" --people "$out/class-break-people.csv" | tee "$out/class-break.json"
build/bin/tmprl render office-day --trajectory "$out/class-break.csv=class break" --people "$out/class-break-people.csv" \
  --at 60 --out "$out/class-break.png"
# A working day in the office's day: the four agents against the oracle (docs/deployment.md).
build/bin/tmprl deploy experiments/office-day.yaml --quick --out "$out/deployment" --force
# Three robots through one working day, each task to the robot free first, learning alone and
# with one learner for the fleet: conflicts, synergies and the fleet's claims (docs/fleet.md).
build/bin/tmprl deploy experiments/office-fleet.yaml --quick --out "$out/fleet-deployment" --force
# From Python, when the module was built: Python's episode rate against C++'s; NavVectorEnv's
# steps per second; and a lidar policy learned by evolution strategies against a random one and
# the Navigator on held-out goals (docs/python.md, "Motion level").
if [ -f build/python/tmprl/__init__.py ]; then
  PYTHONPATH=build/python /usr/bin/python3 -m tmprl.bench --out "$out/bench/python.json"
  PYTHONPATH=build/python /usr/bin/python3 -m tmprl.bench nav --out "$out/bench/python-nav.json"
  PYTHONPATH=build/python /usr/bin/python3 examples/python/learn_to_navigate.py --quiet --out "$out/learn-to-navigate.json"
fi
echo "results written to $out/"
