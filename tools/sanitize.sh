#!/usr/bin/env bash
# Builds with AddressSanitizer and UBSan (TMPRL_SANITIZE) into build-asan/ and runs tests under
# them: any memory error, leak or undefined behaviour fails its test.
#   tools/sanitize.sh        everything, and the whole suite but the downstream-package test
#                            (which would build a second project against this build); about 13
#                            minutes to build and 9 to test on 2 cores
#   tools/sanitize.sh sim    only the libraries under sim/ and their unit tests (test_world:
#                            worlds, real maps, files; test_sim: physics, the golden hash, lidar;
#                            test_render: meshes, rendering); CI runs this subset after the suite
# Leaks inside Mesa (OSMesa contexts) are suppressed (tools/sanitizers/lsan.supp).
set -euo pipefail
cd "$(dirname "$0")/.."
subset=${1:-all}
bash tools/install-deps.sh
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DTMPRL_SANITIZE=ON
export LSAN_OPTIONS="suppressions=$PWD/tools/sanitizers/lsan.supp"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
# A huge allocation throws std::bad_alloc, as it does without ASan, instead of aborting.
export ASAN_OPTIONS="allocator_may_return_null=1"
case "$subset" in
  sim)
    cmake --build build-asan -j2 --target test_world test_sim test_render
    build-asan/bin/test_world
    build-asan/bin/test_sim
    build-asan/bin/test_render
    ;;
  all)
    cmake --build build-asan -j2
    ctest --test-dir build-asan --output-on-failure -j2 -E downstream
    ;;
  *) echo "usage: $0 [all|sim]" >&2; exit 64 ;;
esac
