#!/bin/sh
# downstream.sh BUILD_DIR WORK_DIR SOURCE_DIR: installs the tmprl build into a fresh prefix,
# builds examples/downstream against it, and runs its tests.
set -e
build=$1; work=$2; src=$3
rm -rf "$work"
cmake --install "$build" --prefix "$work/prefix" > "$work.install.log" 2>&1 || { cat "$work.install.log"; exit 1; }
cmake -S "$src/examples/downstream" -B "$work/build" -DCMAKE_PREFIX_PATH="$work/prefix" -DCMAKE_BUILD_TYPE=Release
cmake --build "$work/build" -j2
ctest --test-dir "$work/build" --output-on-failure
