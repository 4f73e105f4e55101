# tmprl::learning — R-learning, the TMP / TP-RL / TMP-RL agents and the experiment runner.
# Depends on planning (and through it sim); never on Bullet or OMPL directly.
add_library(tmprl_learning INTERFACE)
add_library(tmprl::learning ALIAS tmprl_learning)
target_link_libraries(tmprl_learning INTERFACE tmprl::planning)
