# tmprl::planning — motion planning, pure pursuit, the Navigator and the task planner.
# Depends on sim only; only this module sees OMPL.
add_library(tmprl_planning INTERFACE)
add_library(tmprl::planning ALIAS tmprl_planning)
target_link_libraries(tmprl_planning INTERFACE tmprl::sim)
