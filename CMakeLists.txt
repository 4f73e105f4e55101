cmake_minimum_required(VERSION 3.22)
project(tmprl VERSION 0.1.0 LANGUAGES CXX)

# Release unless told otherwise: the physics tests and benchmarks are sized for it.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(TMPRL_BUILD_TESTS "Build the GoogleTest suites" ON)
# Shared libraries, so that a library's own dependencies stay its own: a user of tmprl::planning
# links no OSMesa, FreeType, libpng or assimp, and finds none of them (docs/architecture.md).
option(BUILD_SHARED_LIBS "Build tmprl's libraries as shared libraries" ON)
include(GNUInstallDirs)
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
option(TMPRL_SANITIZE "Build everything with AddressSanitizer and UBSan" OFF)
option(TMPRL_FUZZ "Build the libFuzzer programs in fuzz/ (clang; implies TMPRL_SANITIZE)" OFF)
if(TMPRL_FUZZ)
  set(TMPRL_SANITIZE ON)
  # Coverage for libFuzzer in all of the project's code, not only in the fuzz programs.
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

add_compile_options(-Wall -Wextra)
# Calls inside a shared library stay direct and inlinable, as in a static one.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  add_compile_options(-fno-semantic-interposition)
endif()
# GCC 12 reports false maybe-uninitialized warnings inside std::string at -O2.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  add_compile_options(-Wno-maybe-uninitialized)
endif()
if(TMPRL_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# Where the data folders live, so tools and tests find worlds/ and models/ from the build tree.
set(TMPRL_SOURCE_DATA_DIR ${CMAKE_CURRENT_SOURCE_DIR})

# --- third-party dependencies (all Debian 12 packages, see tools/install-deps.sh) ---
# Bullet: Debian's BulletConfig.cmake has broken paths, so use CMake's own FindBullet.
find_package(Bullet REQUIRED MODULE)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(spdlog REQUIRED)
find_package(fmt REQUIRED)
find_package(Threads REQUIRED)

# OMPL: Debian's omplConfig.cmake names Boost libraries it does not itself pull in, so find the
# header folder and the one shared library directly. OMPL's headers need Boost's headers.
find_path(OMPL_INCLUDE_DIR ompl/config.h PATH_SUFFIXES ompl-1.5 ompl-1.6 REQUIRED)
find_library(OMPL_LIBRARY NAMES ompl REQUIRED)
find_package(Boost REQUIRED)
add_library(tmprl_ompl INTERFACE)
target_include_directories(tmprl_ompl SYSTEM INTERFACE ${OMPL_INCLUDE_DIR} ${Boost_INCLUDE_DIRS})
target_link_libraries(tmprl_ompl INTERFACE ${OMPL_LIBRARY})

# Off-screen rendering and models: Cairo (maps), OSMesa (perspective views, in a module loaded
# on first use: sim/render/CMakeLists.txt), FreeType, libpng, assimp.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(Freetype REQUIRED)
find_package(PNG REQUIRED)
find_package(assimp REQUIRED)
add_library(tmprl_render_deps INTERFACE)
target_link_libraries(tmprl_render_deps INTERFACE PkgConfig::CAIRO Freetype::Freetype PNG::PNG assimp::assimp ${CMAKE_DL_LIBS})

add_library(tmprl_bullet INTERFACE)
target_include_directories(tmprl_bullet SYSTEM INTERFACE ${BULLET_INCLUDE_DIRS})
target_link_libraries(tmprl_bullet INTERFACE ${BULLET_LIBRARIES})

# The version and git revision compiled into tmprl::core (tmprl/version.hpp): written at
# configure time and refreshed before every build, rewritten only when the revision changes.
set(TMPRL_REVISION_SOURCE ${CMAKE_BINARY_DIR}/generated/revision.cpp)
set(TMPRL_REVISION_ARGS -DSRC=${CMAKE_CURRENT_SOURCE_DIR} -DOUT=${TMPRL_REVISION_SOURCE} -DVERSION=${PROJECT_VERSION}
  -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/revision.cmake)
execute_process(COMMAND ${CMAKE_COMMAND} ${TMPRL_REVISION_ARGS})
add_custom_target(tmprl_revision COMMAND ${CMAKE_COMMAND} ${TMPRL_REVISION_ARGS} BYPRODUCTS ${TMPRL_REVISION_SOURCE}
  COMMENT "Checking the git revision")

add_subdirectory(core)
add_subdirectory(sim)
add_subdirectory(planning)
add_subdirectory(learning)
# Exact references for tests and benchmarks (not installed).
add_subdirectory(test/support)
add_subdirectory(tools)
# The Python module (docs/python.md), when pybind11 and Python's headers are there; not under
# the sanitizers, whose runtime a Python interpreter does not load.
option(TMPRL_PYTHON "Build the Python module tmprl" ON)
if(TMPRL_PYTHON AND NOT TMPRL_SANITIZE)
  add_subdirectory(python)
endif()

add_subdirectory(testing)
add_subdirectory(fuzz)

# --- the installed package: libraries, headers, data, the program, and tmprlConfig.cmake ---
include(CMakePackageConfigHelpers)
# Bullet, OMPL and the rendering libraries are private to the shared libraries that use them, so
# they are not part of the package's interface.
install(TARGETS tmprl_core tmprl_world tmprl_sim tmprl_render tmprl_planning tmprl_learning tmprl_testing
  EXPORT tmprlTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS tmprl RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
foreach(dir core/include sim/world/include sim/physics/include sim/render/include planning/include learning/include testing/include)
  install(DIRECTORY ${dir}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endforeach()
install(DIRECTORY worlds models experiments DESTINATION ${CMAKE_INSTALL_DATADIR}/tmprl)
install(DIRECTORY planning/asp DESTINATION ${CMAKE_INSTALL_DATADIR}/tmprl)
install(PROGRAMS tools/plot_learning.py tools/paper_report.py tools/deployment_report.py tools/fleet_report.py
        DESTINATION ${CMAKE_INSTALL_DATADIR}/tmprl/tools)
install(EXPORT tmprlTargets NAMESPACE tmprl:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/tmprl)
configure_package_config_file(cmake/tmprlConfig.cmake.in ${CMAKE_BINARY_DIR}/tmprlConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/tmprl PATH_VARS CMAKE_INSTALL_DATADIR)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/tmprlConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/tmprlConfig.cmake ${CMAKE_BINARY_DIR}/tmprlConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/tmprl)

if(TMPRL_BUILD_TESTS)
  enable_testing()
  add_subdirectory(test)
endif()
