#!/bin/sh
# fresh.sh DIR COMMAND...: removes DIR, then runs COMMAND (tests whose output folder must start
# empty, since tmprl refuses to write over results).
rm -rf "$1"
shift
exec "$@"
