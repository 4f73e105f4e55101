#!/usr/bin/env bash
# traces.sh OUT TMPRL SOURCE: the trace generator's corpus (tools/make_door_traces.py) passes the
# project's own reader: a world whose door follows each generated trace checks; the truth file
# names every door and the calendar's first day.
set -euo pipefail
out=$1 tmprl=$2 src=$3
rm -rf "$out" && mkdir -p "$out"
/usr/bin/python3 "$src/tools/make_door_traces.py" --out "$out" --weeks 2 --period 300 --seed 3 --names a,b > /dev/null
for door in a b; do
  sed "s|open_time: {trace: weekday_hours.txt, mean: 5, stddev: 1}|open_time: {trace: $out/$door.txt, mean: 5, stddev: 1}|" \
    "$src/test/data/traces/two_rooms_traced.yaml" > "$out/world-$door.yaml"
  grep -q "$out/$door.txt" "$out/world-$door.yaml" || { echo "traces: the world does not name $door.txt"; exit 1; }
  "$tmprl" check "$out/world-$door.yaml" | grep -q "driven by $door.txt" || { echo "traces: $door.txt did not check"; exit 1; }
done
python3 -c "import json,sys; t=json.load(open(sys.argv[1])); assert t['weekday_of_start']=='Monday' and set(t['doors'])=={'a','b'}" "$out/truth.json"
echo "traces: generated traces check"
