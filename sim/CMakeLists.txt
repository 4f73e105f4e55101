# tmprl::sim — world files, the Bullet world, the differential-drive base, lidar and doors, and
# the off-screen renderer (OSMesa, FreeType, libpng) and mesh loading (assimp).
# Only this module sees Bullet types; its public headers speak Eigen and the project's own types.
add_library(tmprl_sim
  src/diagnostics.cpp
  src/yaml_reader.cpp
  src/rng.cpp
  src/geometry.cpp
  src/robot_model.cpp
  src/world_loader.cpp
  src/world.cpp
  src/occupancy.cpp
  src/ros_map.cpp
  src/world_writer.cpp
  src/diff_drive.cpp
  src/door_controller.cpp
  src/planar_caster.cpp
  src/image.cpp
  src/mesh.cpp
  src/renderer.cpp
)
add_library(tmprl::sim ALIAS tmprl_sim)
target_include_directories(tmprl_sim
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(tmprl_sim
  PUBLIC Eigen3::Eigen yaml-cpp
  PRIVATE tmprl_bullet fmt::fmt tmprl_render)
target_compile_definitions(tmprl_sim PRIVATE TMPRL_SOURCE_DATA_DIR="${TMPRL_SOURCE_DATA_DIR}")
set_target_properties(tmprl_sim PROPERTIES EXPORT_NAME sim)
