// tmprl._core: the native half of the Python package `tmprl` (python/tmprl/__init__.py is the
// other). Thin over the C++ types; long calls release the GIL.
#include "bindings.hpp"

#include "tmprl/version.hpp"

PYBIND11_MODULE(_core, m) {
  m.doc() = "tmprl's native core: worlds, physics, navigation, task planning and experiments";
  m.attr("__version__") = tmprl::version();
  tmprl::python::bindWorld(m);
  tmprl::python::bindPlanning(m);
  tmprl::python::bindSession(m);
  tmprl::python::bindNav(m);
}
