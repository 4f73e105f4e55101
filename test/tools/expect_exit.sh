#!/bin/sh
# expect_exit.sh CODE PATTERN COMMAND...: passes when COMMAND exits with CODE and its combined
# output contains PATTERN (a fixed string).
code=$1; pattern=$2; shift 2
out=$("$@" 2>&1); rc=$?
printf '%s\n' "$out"
[ "$rc" -eq "$code" ] || { echo "expected exit $code, got $rc"; exit 1; }
printf '%s' "$out" | grep -qF -- "$pattern" || { echo "output lacks: $pattern"; exit 1; }
