#!/bin/sh
# downstream.sh BUILD_DIR WORK_DIR SOURCE_DIR: installs the tmprl build into a fresh prefix,
# checks that the exported core targets carry no rendering library in their link interfaces,
# builds examples/downstream against it, runs its tests, and checks that its planner-only
# program loads no rendering library.
set -e
build=$1; work=$2; src=$3
rm -rf "$work"
cmake --install "$build" --prefix "$work/prefix" > "$work.install.log" 2>&1 || { cat "$work.install.log"; exit 1; }
targets="$work/prefix/lib/cmake/tmprl/tmprlTargets.cmake"
for t in world sim planning learning; do
  iface=$(awk -v t="tmprl::$t" '$0 ~ "set_target_properties\\(" t " " {on=1} on && /INTERFACE_LINK_LIBRARIES/ {print; exit}' "$targets")
  [ -n "$iface" ] || { echo "downstream: no link interface found for tmprl::$t"; exit 1; }
  if echo "$iface" | grep -Eiq 'osmesa|freetype|png|assimp|render'; then
    echo "downstream: tmprl::$t carries a rendering library in its link interface: $iface"; exit 1
  fi
  echo "downstream: tmprl::$t links $iface"
done
cmake -S "$src/examples/downstream" -B "$work/build" -DCMAKE_PREFIX_PATH="$work/prefix" -DCMAKE_BUILD_TYPE=Release
cmake --build "$work/build" -j2
ctest --test-dir "$work/build" --output-on-failure
if ldd "$work/build/plan_only" | grep -Eiq 'osmesa|freetype|assimp'; then
  echo "downstream: plan_only loads a rendering library:"; ldd "$work/build/plan_only"; exit 1
fi
echo "downstream: plan_only loads no rendering library"

# The Python module, when it was built: importable from the prefix's site-packages alone, run
# from outside the source and build trees, with the prefix's libraries.
site=$(ls -d "$work"/prefix/lib/python3*/site-packages 2>/dev/null | head -n 1)
if [ -f "$build/python/tmprl/__init__.py" ]; then
  [ -n "$site" ] && [ -f "$site/tmprl/__init__.py" ] || { echo "downstream: the Python module was not installed"; exit 1; }
  (cd "$work" && PYTHONPATH="$site" /usr/bin/python3 -B -c '
import os, sys, tmprl
assert tmprl.__file__.startswith(sys.argv[1]), tmprl.__file__
# The libraries it loaded come from the prefix, not from the build tree.
libs = {os.path.realpath(l.split()[-1]) for l in open("/proc/self/maps") if "libtmprl_" in l}
prefix_lib = os.path.realpath(os.path.join(sys.argv[1], "..", ".."))
assert libs and all(l.startswith(prefix_lib + "/") for l in libs), libs
from tmprl.env import TaskEnv
env = TaskEnv("small", "west_end", "room_b", seed=1)
obs, info = env.reset()
print("downstream: python", tmprl.__version__, "from", tmprl.__file__, "at", info["state"])
' "$site") || exit 1
fi
