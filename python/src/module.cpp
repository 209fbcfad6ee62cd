// propopt._core: the compiled half of the Python package propopt (pybind11). The Python modules
// in python/propopt/ give it the scipy-shaped interface; this module only exposes the C++ objects.
#include <pybind11/pybind11.h>

#include "bindings.hpp"

PYBIND11_MODULE(_core, m) {
  m.doc() = "propopt._core: C++ objects behind the propopt package (use propopt.conmin instead)";
  m.attr("__version__") = PROPOPT_VERSION;  // the project's version (CMakeLists.txt: project(propopt VERSION ...))
  propopt_python::bind_conmin(m);
  propopt_python::bind_coupled_analysis(m);
}
