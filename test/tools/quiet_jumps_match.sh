#!/bin/sh
# quiet_jumps_match.sh TMPRL CONFIG WORKDIR: runs CONFIG as written (its worlds jump over quiet
# time) and again with `quiet_jumps: false` (every step simulated), and passes when both give
# byte-identical episodes.csv, actions.csv and summary.json (docs/simulation.md, "Quiet time").
set -e
tmprl=$1; config=$2; work=$3
rm -rf "$work"; mkdir -p "$work"
sed -e '$a\' "$config" > "$work/stepped.yaml"
echo "quiet_jumps: false" >> "$work/stepped.yaml"
# The copy names its world as the original does: a name, or a path from the original's folder.
world=$(sed -n 's/^world: *//p' "$config")
case "$world" in */*) sed -i "s|^world: .*|world: $(cd "$(dirname "$config")" && realpath "$world")|" "$work/stepped.yaml" ;; esac
"$tmprl" experiment "$config" --out "$work/jumped" --threads 2
"$tmprl" experiment "$work/stepped.yaml" --out "$work/stepped" --threads 2
for f in episodes.csv actions.csv; do
  cmp "$work/jumped/$f" "$work/stepped/$f" || { echo "$f differs"; exit 1; }
done
# summary.json names its config file; everything else in it must agree.
grep -v '"config\|"source' "$work/jumped/summary.json" > "$work/a.json"
grep -v '"config\|"source' "$work/stepped/summary.json" > "$work/b.json"
cmp "$work/a.json" "$work/b.json" || { echo "summary.json differs"; exit 1; }
echo "the jumped and the stepped runs match"
