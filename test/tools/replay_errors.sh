#!/usr/bin/env bash
# replay_errors.sh TMPRL DIR: tmprl replay refuses a missing, a truncated and a foreign
# recording with a clear error and exit 2, and leaves no output file behind.
set -uo pipefail
tmprl=$1 dir=$2
rm -rf "$dir" && mkdir -p "$dir"
fail() { echo "FAIL: $*"; exit 1; }
"$tmprl" navigate office --to kitchen --record "$dir/whole.rec" > /dev/null || fail "navigate --record"
head -c "$(( $(stat -c %s "$dir/whole.rec") / 2 ))" "$dir/whole.rec" > "$dir/truncated.rec"   # cut mid-stream
zcat "$dir/whole.rec" | head -n 40 > "$dir/unended.rec"   # whole lines, but no end line
printf 'name: not a recording\n' > "$dir/foreign.rec"
: > "$dir/empty.rec"
printf '{"format": "rosbag-json", "version": 1}\n' > "$dir/other.rec"
check() {  # check CASE EXPECTED-MESSAGE
  out=$("$tmprl" replay "$dir/$1.rec" --html "$dir/$1.html" 2>&1); rc=$?
  [ "$rc" -eq 2 ] || fail "$1: exit $rc, not 2 ($out)"
  printf '%s' "$out" | grep -qF -- "$2" || fail "$1: '$out' lacks '$2'"
  [ ! -e "$dir/$1.html" ] && [ ! -e "$dir/$1.html.part" ] || fail "$1: an output file was left behind"
  echo "ok: $1: $out"
}
check missing "cannot read the recording"
check truncated "error: the recording is truncated or damaged"
check unended "unended.rec:40:1: error: the recording is truncated"
check foreign "foreign.rec:1:1: error: not a JSON object"
check empty "empty.rec:1:1: error: an empty file"
check other "other.rec:1:1: error: not a tmprl recording"
"$tmprl" replay "$dir/whole.rec" --html "$dir/whole.html" > /dev/null || fail "a whole recording"
[ -s "$dir/whole.html" ] || fail "no page for a whole recording"
echo "ok: replay refuses bad recordings"
