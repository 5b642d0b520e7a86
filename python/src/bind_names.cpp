// The library's name tables, for scripts that iterate them instead of copying them:
// uuvtrack.trigger_policies() (kTriggerPolicyNames) and uuvtrack.sim.error_figures()
// (kErrorFigureNames of src/config/error_figures.hpp), uuvtrack.sim.montecarlo_options()
// (sim::monteCarloOptions(), the table of `uuvsim params --montecarlo`).
#include <pybind11/pybind11.h>

#include "bindings.hpp"
#include "config/error_figures.hpp"
#include "studies/montecarlo.hpp"
#include "uuvtrack/trigger/trigger_policy.hpp"

namespace uuvtrack::python {

void bindNames(py::module_& m, py::module_& sim_module) {
  m.def(
      "trigger_policies",
      [] {
        py::list l;
        for (const auto& entry : kTriggerPolicyNames) l.append(entry.name);
        return l;
      },
      "The trigger policies (trigger.policy.kind), in the order of the library's name table.");
  sim_module.def(
      "error_figures",
      [] {
        py::list l;
        for (const sim::ErrorFigureName& f : sim::kErrorFigureNames) {
          py::dict d;
          d["key"] = f.key;
          d["label"] = f.label;
          d["unit"] = f.unit;
          l.append(d);
        }
        return l;
      },
      "The error figures of a run, in the order of every table: dicts with `key` (of "
      "summary.json `errors` and `claims`, and of the Monte-Carlo records' `final_max`), "
      "`label` (uuvsim's tables) and `unit`.");
  sim_module.def(
      "montecarlo_options",
      [] {
        py::list l;
        for (const sim::MonteCarloOptionInfo& o : sim::monteCarloOptions()) {
          py::dict d;
          d["name"] = o.name;
          d["option"] = o.option;
          d["key"] = o.key;
          d["type"] = o.type;
          d["unit"] = o.unit;
          d["range"] = o.range;
          d["doc"] = o.doc;
          l.append(d);
        }
        return l;
      },
      "The Monte-Carlo options, one dict per member of the study's description: `name` (the "
      "keyword of montecarlo()), `option` (of `uuvsim montecarlo`, \"--param-spread\"), `key` "
      "(in the output's config), `type`, `unit`, `range`, `doc`. Their defaults: "
      "montecarlo_defaults().");
}

}  // namespace uuvtrack::python
