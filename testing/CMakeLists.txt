# tmprl::testing — the header-only GoogleTest kit for physics-in-the-loop tests
# (include/tmprl/testing.hpp). Users link it with GTest::gtest.
add_library(tmprl_testing INTERFACE)
add_library(tmprl::testing ALIAS tmprl_testing)
target_include_directories(tmprl_testing INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(tmprl_testing INTERFACE tmprl::learning tmprl::render)
set_target_properties(tmprl_testing PROPERTIES EXPORT_NAME testing)
