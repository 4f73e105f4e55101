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
build/bin/tmprl navigate office --from lobby --to printer --seed 1 --json \
  --trajectory "$out/navigate-office.csv" | tee "$out/navigate-office.json"
# The agents: on the office world, and on the slow-door world where learning pays. Each
# experiment draws its own maps (images/) and plots (*.png).
build/bin/tmprl experiment experiments/office.yaml --out "$out/office" --threads 2
build/bin/tmprl experiment experiments/smoke.yaml --out "$out/slow_door" --threads 2
build/bin/tmprl render office --trajectory "$out/navigate-office.csv=lobby to printer" --doors open \
  --out "$out/navigate-office.png"
build/bin/tmprl bench sim --out "$out/bench/sim.json"
build/bin/tmprl bench nav --out "$out/bench/nav.json"
build/bin/tmprl bench experiment --out "$out/bench/experiment.json"
build/bin/tmprl bench render --out "$out/bench/render.json"
echo "results written to $out/"
