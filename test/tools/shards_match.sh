#!/bin/sh
# shards_match.sh TMPRL CONFIG WORKDIR: runs CONFIG whole, then as two shards merged, and
# passes when both give byte-identical episodes.csv, actions.csv and summary.json.
set -e
tmprl=$1; config=$2; work=$3
rm -rf "$work"; mkdir -p "$work"
"$tmprl" experiment "$config" --out "$work/whole" --threads 2
"$tmprl" experiment "$config" --out "$work/s0" --shard 0/2
"$tmprl" experiment "$config" --out "$work/s1" --shard 1/2
"$tmprl" merge "$work/s0" "$work/s1" --out "$work/merged"
for f in episodes.csv actions.csv summary.json; do
  cmp "$work/whole/$f" "$work/merged/$f" || { echo "$f differs"; exit 1; }
done
echo "shards merged match the whole run"
