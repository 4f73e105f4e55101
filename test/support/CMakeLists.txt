# Test support: slow, exact references that the shipped code is measured against, used by the
# tests and by the benchmarks of the tmprl program; never installed.
#   reference/exact_paths  exact shortest paths for a disc robot (the tangent graph)
#   reference/grid_ray     ray marching through an occupancy grid (the lidar on real maps)
add_library(tmprl_reference STATIC
  reference/exact_paths.cpp
  reference/grid_ray.cpp
)
target_include_directories(tmprl_reference PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(tmprl_reference PUBLIC tmprl::planning tmprl::world)
