# tmprl::sim — the Bullet world built from a world spec: the differential-drive base, the doors
# and their controller, the lidar, and the seeded random streams. Only this target sees Bullet;
# its public headers speak Eigen and the project's own types.
add_library(tmprl_sim
  src/rng.cpp
  src/diff_drive.cpp
  src/door_controller.cpp
  src/planar_caster.cpp
  src/social_force.cpp
  src/people.cpp
  src/walker_walls.cpp
  src/world.cpp
)
add_library(tmprl::sim ALIAS tmprl_sim)
target_include_directories(tmprl_sim
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(tmprl_sim PUBLIC tmprl::world PRIVATE tmprl_bullet)
set_target_properties(tmprl_sim PROPERTIES EXPORT_NAME sim)
# The normals' square roots need no errno (their arguments are never negative): without it the
# compiler may vectorize them. IEEE square roots are exact, so the numbers do not change.
set_source_files_properties(src/rng.cpp PROPERTIES COMPILE_OPTIONS -fno-math-errno)
