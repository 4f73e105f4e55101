# A downstream project: it finds the installed tmprl package, implements its own local
# controller, and tests it in physics with tmprl's testing kit.
#   cmake -S examples/downstream -B build-downstream -DCMAKE_PREFIX_PATH=/where/tmprl/is/installed
cmake_minimum_required(VERSION 3.22)
project(tmprl_downstream LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(tmprl REQUIRED)
find_package(GTest REQUIRED)

add_library(carrot carrot_controller.cpp)
target_include_directories(carrot PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(carrot PUBLIC tmprl::planning)

add_executable(test_carrot test_carrot.cpp)
target_link_libraries(test_carrot PRIVATE carrot tmprl::testing GTest::gtest GTest::gtest_main)
# Worlds are looked up by name in the installed data folder.
target_compile_definitions(test_carrot PRIVATE TMPRL_INSTALLED_DATA="${TMPRL_DATA_DIR}")

# Only the planner and the physics: no rendering library is linked or loaded.
add_executable(plan_only plan_only.cpp)
target_link_libraries(plan_only PRIVATE tmprl::planning)

enable_testing()
add_test(NAME plan_only COMMAND plan_only)
set_tests_properties(plan_only PROPERTIES ENVIRONMENT "TMPRL_DATA_DIR=${TMPRL_DATA_DIR}")
include(GoogleTest)
gtest_discover_tests(test_carrot DISCOVERY_TIMEOUT 60)
