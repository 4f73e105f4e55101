# tmprl::sim — the Bullet world built from a world spec: the differential-drive base, the doors
# and their controller, the lidar and the people. Only this target sees Bullet;
# its public headers speak Eigen and the project's own types.
add_library(tmprl_sim
  src/diff_drive.cpp
  src/door_controller.cpp
  src/planar_caster.cpp
  src/social_force.cpp
  src/people.cpp
  src/walker_walls.cpp
  src/world.cpp
  src/world_lidar.cpp
  src/quiet_time.cpp
  src/bullet_world.cpp
  src/robot_base.cpp
  src/fleet.cpp
  src/door_leaves.cpp
  src/people_bridge.cpp
)
add_library(tmprl::sim ALIAS tmprl_sim)
target_include_directories(tmprl_sim
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(tmprl_sim PUBLIC tmprl::world PRIVATE tmprl_bullet)
set_target_properties(tmprl_sim PROPERTIES EXPORT_NAME sim)

