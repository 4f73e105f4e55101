# tmprl::planning — the symbolic domain and task planner (native and clingo); motion planning,
# pure pursuit and the Navigator to come. Depends on sim only; only this module sees OMPL.
add_library(tmprl_planning
  src/symbolic_domain.cpp
  src/task_planner.cpp
  src/task_planner_clingo.cpp
)
add_library(tmprl::planning ALIAS tmprl_planning)
target_include_directories(tmprl_planning
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(tmprl_planning PUBLIC tmprl::sim PRIVATE nlohmann_json::nlohmann_json)
# The editable ASP encoding is read at run time from the source tree (or TMPRL_ASP_DIR).
target_compile_definitions(tmprl_planning PRIVATE TMPRL_ASP_DIR="${CMAKE_CURRENT_SOURCE_DIR}/asp")
