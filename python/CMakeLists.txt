# The Python module `tmprl` (docs/python.md): a pybind11 extension, tmprl._core, and the pure
# Python package around it. In the build tree it is build/python/tmprl; `cmake --install` puts
# it in the prefix's site-packages.
# Debian's python3 by default (its numpy and pytest are the ones install-deps.sh installs), not
# whichever python3 comes first on PATH; -DPython_EXECUTABLE=... chooses another.
if(NOT Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python that tmprl's module is built for")
endif()
find_package(Python COMPONENTS Interpreter Development.Module)
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 CONFIG QUIET)
if(NOT Python_FOUND OR NOT pybind11_FOUND)
  message(STATUS "tmprl: pybind11 or Python 3's headers not found; the Python module is not built")
  return()
endif()
set(TMPRL_PYTHON_BUILT ON PARENT_SCOPE)
set(TMPRL_PYTHON_EXECUTABLE ${Python_EXECUTABLE} PARENT_SCOPE)

pybind11_add_module(tmprl_python MODULE NO_EXTRAS src/module.cpp src/bind_world.cpp src/bind_planning.cpp
  src/task_session.cpp src/bind_nav.cpp)
target_link_libraries(tmprl_python PRIVATE tmprl::learning tmprl::planning tmprl::sim tmprl::world)
set(package_dir ${CMAKE_BINARY_DIR}/python/tmprl)
set_target_properties(tmprl_python PROPERTIES OUTPUT_NAME _core LIBRARY_OUTPUT_DIRECTORY ${package_dir})

# The package's Python files, copied beside the extension at every build.
set(package_files __init__.py env.py vector.py bench.py spaces.py)
foreach(f ${package_files})
  add_custom_command(OUTPUT ${package_dir}/${f}
    COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/tmprl/${f} ${package_dir}/${f}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tmprl/${f})
  list(APPEND package_outputs ${package_dir}/${f})
endforeach()
add_custom_target(tmprl_python_files ALL DEPENDS ${package_outputs})
add_dependencies(tmprl_python tmprl_python_files)

# Installed into lib/python3.X/site-packages/tmprl, finding tmprl's libraries in lib/.
set(site lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/site-packages)
set_target_properties(tmprl_python PROPERTIES INSTALL_RPATH "$ORIGIN/../../..")
install(TARGETS tmprl_python LIBRARY DESTINATION ${site}/tmprl)
foreach(f ${package_files})
  install(FILES tmprl/${f} DESTINATION ${site}/tmprl)
endforeach()
