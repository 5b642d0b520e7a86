// The Python module uuvtrack (docs/python.md): controllers, models, allocation, and the
// simulator as uuvtrack.sim.
#include <pybind11/pybind11.h>

#include "bindings.hpp"
#include "params.hpp"

PYBIND11_MODULE(uuvtrack, m) {
  namespace py = pybind11;
  namespace up = uuvtrack::python;
  m.doc() =
      "uuvtrack: event-triggered dual-loop integral sliding-mode control of 6-DoF underwater "
      "vehicles (controllers, models, thrust allocation) and its simulator (uuvtrack.sim).";
  m.attr("__version__") = UUVTRACK_VERSION;
  py::register_exception<up::ParameterError>(m, "ParameterError", PyExc_ValueError);
  up::bindControl(m);
  up::bindModel(m);
  py::module_ sim = m.def_submodule("sim", "The simulator: scenarios, runs, Monte-Carlo, plant.");
  up::bindSim(sim);
  up::bindNames(m, sim);
  // `import uuvtrack.sim` and `from uuvtrack.sim import run` work too.
  py::module_::import("sys").attr("modules")["uuvtrack.sim"] = sim;
}
