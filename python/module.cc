// The extension module riskplan._core; the package riskplan (riskplan/__init__.py) wraps it.
#include "bindings.h"

PYBIND11_MODULE(_core, m) {
  m.doc() = "riskplan's planners and maps (use the riskplan package, not this module)";
  riskplan::python::BindMap(m);
  riskplan::python::BindPlan(m);
  riskplan::python::BindIncremental(m);
}
