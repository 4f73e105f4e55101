# Test support: slow, exact references that the shipped code is measured against, used by the
# tests and by the benchmarks of the tmprl program; never installed.
#   tmprl_reference_grid   reference/grid_ray     ray marching through an occupancy grid (the lidar on real maps)
#   tmprl_reference_paths  reference/exact_paths  exact shortest paths for a disc robot (the tangent graph)
add_library(tmprl_reference_grid STATIC reference/grid_ray.cpp)
target_include_directories(tmprl_reference_grid PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(tmprl_reference_grid PUBLIC tmprl::world)

add_library(tmprl_reference_paths STATIC reference/exact_paths.cpp)
target_include_directories(tmprl_reference_paths PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(tmprl_reference_paths PUBLIC tmprl::planning)
