# Sourced by the command-line tests: fail MESSAGE ends the test; expect CODE PATTERN COMMAND...
# runs COMMAND and checks its exit code and that its output (stdout and stderr) holds PATTERN.
fail() { echo "FAIL: $*"; exit 1; }
expect() {
  local code=$1 pattern=$2; shift 2
  out=$("$@" 2>&1); rc=$?
  [ "$rc" -eq "$code" ] || fail "expected exit $code, got $rc from: $* -- $out"
  grep -qF -- "$pattern" <<< "$out" || fail "no '$pattern' in the output of: $* -- $out"
}
