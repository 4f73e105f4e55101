#!/bin/bash
# house_check.sh SOURCE_DIR WORK: tools/house_check.py on a small tree of its own, as it reads the
# project's: clean, it passes; a function over 100 lines, a file over 600, a cycle between targets
# and an include of a target that is not linked each fail it, named by file and line.
set -u
src=$1 work=$2
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
command -v ctags > /dev/null || fail "universal-ctags is missing (tools/install-deps.sh)"
git init -q . && mkdir -p tools core/src sim/world/src sim/world/include/tmprl/world
cp "$src/tools/house_check.py" tools/
echo 'add_library(tmprl_core src/a.cpp)' > core/CMakeLists.txt
echo 'target_link_libraries(tmprl_world PUBLIC tmprl::core)' > sim/world/CMakeLists.txt
printf 'int small() {\n  return 1;\n}\n' > core/src/a.cpp
printf '#pragma once\nint w();\n' > sim/world/include/tmprl/world/w.hpp
printf '#include "tmprl/world/w.hpp"\nint w() {\n  return 2;\n}\n' > sim/world/src/w.cpp
check() { git add -A && python3 tools/house_check.py; }

expect 0 "0 error(s)" check

{ echo "int longOne() {"; for i in $(seq 1 100); do echo "  int x$i = $i;"; done; echo "  return 0;"; echo "}"; } > core/src/long.cpp
expect 1 "core/src/long.cpp:1: longOne has 103 lines (at most 100)" check
rm core/src/long.cpp

for i in $(seq 1 601); do echo "// line $i"; done > core/src/big.cpp
expect 1 "core/src/big.cpp: 601 lines (at most 600)" check
rm core/src/big.cpp

echo 'target_link_libraries(tmprl_core PUBLIC tmprl::world)' >> core/CMakeLists.txt
expect 1 "targets link in a cycle: core -> world -> core" check
echo 'add_library(tmprl_core src/a.cpp)' > core/CMakeLists.txt

printf '#include "tmprl/world/w.hpp"\nint small() {\n  return w();\n}\n' > core/src/a.cpp
expect 1 "core/src/a.cpp:1: core includes tmprl/world/w.hpp, but does not link tmprl::world" check

echo "ok: the house check passes a clean tree and names each breach"
