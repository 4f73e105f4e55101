# tmprl::planning — motion planning (OMPL roadmap), pure pursuit, the
# Navigator, the symbolic domain and the task planner (native and clingo). Depends on sim
# only; only this module sees OMPL, and only in its .cpp files.
add_library(tmprl_planning
  src/obstacle_field.cpp
  src/path_tightening.cpp
  src/motion_planner.cpp
  src/pure_pursuit.cpp
  src/scan_points.cpp
  src/navigator.cpp
  src/fleet_navigator.cpp
  src/navigation_run.cpp
  src/right_of_way.cpp
  src/traffic.cpp
  src/drive_metrics.cpp
  src/symbolic_domain.cpp
  src/task_planner.cpp
  src/task_planner_clingo.cpp
)
add_library(tmprl::planning ALIAS tmprl_planning)
target_include_directories(tmprl_planning
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(tmprl_planning PUBLIC tmprl::sim PRIVATE nlohmann_json::nlohmann_json tmprl_ompl)
# The editable ASP encoding is read at run time from the source tree (or TMPRL_ASP_DIR).
target_compile_definitions(tmprl_planning PRIVATE TMPRL_ASP_DIR="${CMAKE_CURRENT_SOURCE_DIR}/asp")
set_target_properties(tmprl_planning PROPERTIES EXPORT_NAME planning)
