#!/usr/bin/env bash
# Fuzzes the loaders with libFuzzer under ASan and UBSan.
#   tools/fuzz.sh [SECONDS [TARGET...]]   build the fuzz programs into build-fuzz/ (clang,
#                              TMPRL_FUZZ=ON) and run each target (default: all three) for
#                              SECONDS (default 600), two at a time
# Targets (fuzz/targets.hpp): world files, experiment configs, map_server images. Each starts
# from the seed corpus in test/data/fuzz/TARGET/ (worlds/, experiments/, the broken corpora).
# Crashes, leaks and hangs land in build-fuzz/artifacts/TARGET/; copy each into
# test/data/fuzz/TARGET/ so that the regression test (FuzzRegressions.*) replays it forever.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-600}
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(world config occupancy_map)
bash tools/install-deps.sh
need=()
command -v clang++ >/dev/null || need+=(clang)
dpkg-query -W -f='${Status}' libclang-rt-14-dev 2>/dev/null | grep -q "install ok installed" || need+=(libclang-rt-14-dev)
if [ ${#need[@]} -gt 0 ]; then
  sudo=""; [ "$(id -u)" -eq 0 ] || sudo=sudo
  $sudo env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${need[@]}"
fi
CC=clang CXX=clang++ cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DTMPRL_FUZZ=ON -DTMPRL_BUILD_TESTS=OFF
cmake --build build-fuzz -j2 --target fuzz_world fuzz_config fuzz_occupancy_map
export ASAN_OPTIONS="detect_leaks=1"
export LSAN_OPTIONS="suppressions=$PWD/tools/sanitizers/lsan.supp"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
run() {
  local t=$1
  mkdir -p "build-fuzz/corpus/$t" "build-fuzz/artifacts/$t"
  cp -n test/data/fuzz/"$t"/* "build-fuzz/corpus/$t/" 2>/dev/null || true
  build-fuzz/bin/fuzz_"$t" "build-fuzz/corpus/$t" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
    -max_len=16384 -print_final_stats=1 -artifact_prefix="build-fuzz/artifacts/$t/" > "build-fuzz/fuzz_$t.log" 2>&1 \
    || echo "fuzz: $t stopped with a finding; see build-fuzz/fuzz_$t.log" >&2
  echo "fuzz: $t: $(grep -E 'stat::number_of_executed_units' "build-fuzz/fuzz_$t.log" | awk '{print $2}') executions, " \
       "$(find "build-fuzz/artifacts/$t" -type f | wc -l) findings"
}
# Two at a time, on two cores.
for ((i = 0; i < ${#targets[@]}; i += 2)); do
  run "${targets[i]}" &
  [ $((i + 1)) -lt ${#targets[@]} ] && run "${targets[i + 1]}" &
  wait
done
