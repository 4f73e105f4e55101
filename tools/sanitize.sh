#!/usr/bin/env bash
# Builds everything with AddressSanitizer and UBSan (TMPRL_SANITIZE) into build-asan/ and runs
# the test suite under them: any memory error, leak or undefined behaviour fails its test.
# Leaks inside Mesa (OSMesa contexts) are suppressed (tools/sanitizers/lsan.supp). The
# downstream-package test is left out (it would build a second project against this build).
# About 13 minutes to build and 3 to test on 2 cores.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/install-deps.sh
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DTMPRL_SANITIZE=ON
cmake --build build-asan -j2
export LSAN_OPTIONS="suppressions=$PWD/tools/sanitizers/lsan.supp"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
# A huge allocation throws std::bad_alloc, as it does without ASan, instead of aborting.
export ASAN_OPTIONS="allocator_may_return_null=1"
ctest --test-dir build-asan --output-on-failure -j2 -E downstream
