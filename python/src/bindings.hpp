#pragma once
// The parts of the Python module tmprl._core, each bound in its own file (docs/python.md).
#include <pybind11/pybind11.h>

namespace tmprl::python {

void bindWorld(pybind11::module_& m);     // LoadError, WorldSpec, load_world, World
void bindPlanning(pybind11::module_& m);  // Navigator, TaskPlanner, run_experiment
void bindSession(pybind11::module_& m);   // TaskSession, what TaskEnv runs on
void bindNav(pybind11::module_& m);       // NavBatch, what NavEnv and NavVectorEnv run on

}  // namespace tmprl::python
