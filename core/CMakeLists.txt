# tmprl::core — what every target of the project shares and nothing of the simulation: the random
# generator and the one module that derives every seed stream (tmprl/rng.hpp, tmprl/seeds.hpp),
# the internal-error checks (tmprl/check.hpp) and the build's version and revision
# (tmprl/version.hpp), files written whole or not at all (tmprl/atomic_file.hpp), and help for
# typos (tmprl/suggest.hpp: "did you mean ...?"). No Bullet, no OMPL, no YAML.
add_library(tmprl_core
  src/rng.cpp
  src/seeds.cpp
  src/check.cpp
  src/atomic_file.cpp
  src/suggest.cpp
  ${TMPRL_REVISION_SOURCE}
)
add_dependencies(tmprl_core tmprl_revision)
add_library(tmprl::core ALIAS tmprl_core)
target_include_directories(tmprl_core
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
set_target_properties(tmprl_core PROPERTIES EXPORT_NAME core)
# The normals' square roots need no errno (their arguments are never negative): without it the
# compiler may vectorize them. IEEE square roots are exact, so the numbers do not change.
set_source_files_properties(src/rng.cpp PROPERTIES COMPILE_OPTIONS -fno-math-errno)
