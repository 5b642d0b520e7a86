// uuvtrack.Controller: the run-time choice of kind, sim::KindController<double> (src/), with its
// parameters as a dict; for a dict that carries a general vehicle the simulator's controller of
// that vehicle (sim::makeController, scenario_controller.hpp).
#include <array>
#include <cmath>
#include <cstdio>
#include <string>

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "config/scenario.hpp"
#include "params.hpp"
#include "run/kind_controller.hpp"
#include "scenario_controller.hpp"

namespace uuvtrack::python {

using Vec6 = Vector6<double>;

ControllerKind kindFromName(const std::string& name, const std::string& key) {
  ControllerKind kind = ControllerKind::kEdlismc;
  if (controllerKindFromName(name.c_str(), kind)) return kind;
  std::string all;
  for (const auto& entry : kControllerKindNames)
    all += (all.empty() ? "" : ", ") + std::string(entry.name);
  throw ParameterError("params: key '" + key + "': '" + name + "' is not one of: " + all);
}

ControllerParams<double> controllerParamsFromDict(const py::handle& params,
                                                  const std::string& origin) {
  FieldKeys fields;
  DictReader reader(origin, params, "", "", fields);
  const py::handle kind_item = reader.take("kind");
  if (!kind_item) reader.fail("kind", "required key missing (one of edlismc, dlismc, pid, dlpid)");
  if (!py::isinstance<py::str>(kind_item)) reader.fail("kind", "expected a name (a string)");
  const ControllerKind kind = kindFromName(kind_item.cast<std::string>());
  // The paper's model; a dict of the general model is built elsewhere (controllerOf).
  if (const py::handle model = reader.take("vehicle_model")) {
    const std::string name = py::isinstance<py::str>(model) ? model.cast<std::string>() : "";
    if (name == "general")
      reader.fail("vehicle_model", "a general vehicle's dict is not taken here");
    if (name != "paper")
      reader.fail("vehicle_model", "'" + name + "' is not one of: paper, general");
  }
  ControllerParams<double> p = defaultControllerParams<double>(kind);
  // A named starting point before the section's own keys, as in scenario files.
  if (const py::handle preset = reader.take("preset")) {
    const std::string name = py::isinstance<py::str>(preset) ? preset.cast<std::string>() : "";
    const EnumName<ControllerPreset>* entry = findEnumByName(kControllerPresetNames, name.c_str());
    if (entry == nullptr) {
      std::string all;
      for (const auto& e : kControllerPresetNames)
        all += (all.empty() ? "" : ", ") + std::string(e.name);
      reader.fail("preset", "'" + name + "' is not one of: " + all);
    }
    if (!presetAppliesTo(entry->value, kind))
      reader.fail("preset",
                  std::string("preset '") + entry->name + "' exists only for edlismc and dlismc");
    p = controllerPreset<double>(entry->value, kind);
  }
  // The scenario-wide values, under their scenario-file names.
  reader.number("control_period", p.period, ControllerParams<double>::periodSpec<double>());
  fields.add("period", "control_period");
  reader.number("thrust_limit", p.tau_max, ControllerParams<double>::thrustLimitSpec<double>());
  fields.add("tau_max", "thrust_limit");
  if (const py::handle model = reader.take("controller_model")) {
    DictReader child(origin, model, "controller_model", "model.", fields);
    describeParams(p.model, child);
    child.finish();
  }
  sim::ControllerSection<ControllerParams<double>> section{p};
  describeParams(section, reader);
  reader.finish();
  if (const ValidationResult v = validate(p); !v.ok) failValidation(origin, v, fields);
  return p;
}

py::dict controllerParamsToDict(const ControllerParams<double>& p) {
  py::dict d;
  d["kind"] = controllerKindName(p.kind);
  d["control_period"] = p.period;
  d["thrust_limit"] = p.tau_max;
  d["controller_model"] = toDict(p.model);
  const sim::ControllerSection<const ControllerParams<double>> section{p};
  DictWriter w(d);
  describeParams(section, w);
  return d;
}

namespace {

/// The controller of a parameter dict: sim::KindController<double> (the kind chosen at run
/// time) on the paper's model, or, for a dict that carries a general vehicle, the
/// simulator's controller of that vehicle (PyScenarioController: sim::makeController, as
/// sim.run and sim.Controller build it).
class PyController {
 public:
  explicit PyController(const ControllerParams<double>& p)
      : paper_(std::make_unique<sim::KindController<double>>(p)) {}
  PyController(sim::Scenario sc, ControllerKind kind)
      : general_(std::make_unique<PyScenarioController>(std::move(sc), kind, "Controller")) {}

  /// The law integrates over its configured period at every call, so a call must come one
  /// period after the previous one (to 1e-9 of the period): anything else is refused, not
  /// integrated with the wrong step. The first call after construction or reset() may come
  /// at any t.
  Vec6 update(double t, const Vec6& eta, const Vec6& nu, const Reference<double>& ref) {
    const double T = params().period;
    if (has_last_ && std::abs(t - last_t_ - T) > 1e-9 * T)
      throw py::value_error("Controller.update: t = " + std::to_string(t) +
                            " is not one control period (" + std::to_string(T) +
                            " s) after the previous call at t = " + std::to_string(last_t_) +
                            " (the law integrates over its period: call it on that grid, or "
                            "reset())");
    has_last_ = true;
    last_t_ = t;
    if (general_) return general_->update(t, eta, nu, ref);
    return paper_->update(t, eta, nu, ref);
  }
  void reset() {
    if (general_)
      general_->reset();
    else
      paper_->reset();
    has_last_ = false;
  }
  py::dict status() const {
    if (general_) return general_->status();
    return statusDict(paper_->status(), paper_->outputStatus());
  }
  py::dict paramsDict() const {
    if (general_) return scenarioControllerParams(general_->scenario(), general_->kind());
    return controllerParamsToDict(paper_->params());
  }
  py::object thrusters() const { return general_ ? general_->thrusters() : py::none(); }
  bool setThrusterHealth(const py::handle& index, const py::handle& fraction) {
    if (!general_)
      throw py::value_error(
          "Controller.set_thruster_health: index: the vehicle has no thrusters (the paper's "
          "model)");
    return general_->setThrusterHealth(index, fraction);
  }
  const ControllerParams<double>& params() const {
    return general_ ? general_->params() : paper_->params();
  }
  ControllerKind kind() const { return params().kind; }
  std::string vehicleModel() const { return general_ ? "general" : "paper"; }
  int thrusterCount() const { return general_ ? general_->thrusterCount() : 0; }

 private:
  std::unique_ptr<sim::KindController<double>> paper_;  // one of the two
  std::unique_ptr<PyScenarioController> general_;
  bool has_last_ = false;
  double last_t_ = 0;
};

template <std::size_t N, class T>
py::list listOf(const std::array<T, N>& a) {
  py::list l;
  for (const T& x : a) l.append(x);
  return l;
}

}  // namespace

std::string fmtNumber(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", x);
  return buf;
}

py::dict statusDict(const ControllerStatus<double>& s,
                    const EventTriggerStatus<double, 6>& events) {
  py::dict d;
  d["tau_computed"] = Vec6(s.tau_computed);
  d["tau_sent"] = Vec6(s.tau_sent);
  d["nu_d"] = Vec6(s.nu_d);
  d["s_location"] = Vec6(s.s_location);
  d["s_speed"] = Vec6(s.s_speed);
  d["triggered"] = listOf(s.triggered);
  d["saturated"] = listOf(s.saturated);
  d["near_gimbal_lock"] = s.attitude == AttitudeStatus::kNearGimbalLock;
  d["input_rejected"] = s.input_rejected;
  d["rejected_samples"] = s.rejected_samples;
  d["trigger_count"] = listOf(events.count);
  d["first_event_time"] = listOf(events.first_event_time);
  d["last_event_time"] = listOf(events.last_event_time);
  d["min_interval"] = listOf(events.min_interval);
  d["max_interval"] = listOf(events.max_interval);
  return d;
}

namespace {

std::unique_ptr<PyController> controllerOf(const py::object& params) {
  if (py::isinstance<py::str>(params))
    return std::make_unique<PyController>(
        defaultControllerParams<double>(kindFromName(params.cast<std::string>())));
  if (carriesGeneralVehicle(params)) {
    ControllerKind kind{};
    sim::Scenario sc = controllerScenario(params, "params", kind);
    return std::make_unique<PyController>(std::move(sc), kind);
  }
  return std::make_unique<PyController>(controllerParamsFromDict(params));
}

}  // namespace

void bindControl(py::module_& m) {
  py::class_<Reference<double>>(m, "Reference",
                                "Desired pose eta_d [m, rad] and its first two time derivatives")
      .def(py::init([](const py::object& eta_d, const py::object& eta_d_dot,
                       const py::object& eta_d_ddot) {
             Reference<double> r;
             r.eta_d = vec6(eta_d, "Reference", "eta_d");
             if (!eta_d_dot.is_none()) r.eta_d_dot = vec6(eta_d_dot, "Reference", "eta_d_dot");
             if (!eta_d_ddot.is_none()) r.eta_d_ddot = vec6(eta_d_ddot, "Reference", "eta_d_ddot");
             return r;
           }),
           py::arg("eta_d"), py::arg("eta_d_dot") = py::none(), py::arg("eta_d_ddot") = py::none())
      .def_property(
          "eta_d", [](const Reference<double>& r) { return Vec6(r.eta_d); },
          [](Reference<double>& r, const py::object& v) {
            r.eta_d = vec6(v, "Reference", "eta_d");
          })
      .def_property(
          "eta_d_dot", [](const Reference<double>& r) { return Vec6(r.eta_d_dot); },
          [](Reference<double>& r, const py::object& v) {
            r.eta_d_dot = vec6(v, "Reference", "eta_d_dot");
          })
      .def_property(
          "eta_d_ddot", [](const Reference<double>& r) { return Vec6(r.eta_d_ddot); },
          [](Reference<double>& r, const py::object& v) {
            r.eta_d_ddot = vec6(v, "Reference", "eta_d_ddot");
          })
      .def("__repr__", [](const Reference<double>& r) {
        return "Reference(eta_d=" + py::repr(py::cast(Vec6(r.eta_d))).cast<std::string>() + ")";
      });

  m.def(
      "default_params",
      [](const std::string& kind) {
        return controllerParamsToDict(defaultControllerParams<double>(kindFromName(kind)));
      },
      py::arg("kind"),
      "The default parameters of a controller kind (edlismc, dlismc, pid, dlpid) as the dict "
      "Controller() takes.");
  m.def(
      "controller_kinds",
      [] {
        py::list l;
        for (const auto& entry : kControllerKindNames) l.append(entry.name);
        return l;
      },
      "The controller kinds, in the order of the paper's tables.");
  m.def(
      "check_params", [](const py::dict& params) { return controllerOf(params)->paramsDict(); },
      py::arg("params"),
      "Reads and validates a parameter dict (raises ParameterError naming the key); returns "
      "it complete, every default filled in.");

  py::class_<PyController>(m, "Controller",
                           "A uuvtrack controller (EDLISMC, DLISMC, PID or DLPID) with the "
                           "event-trigger gate; parameters as a dict (default_params(kind)) "
                           "or a kind name for the defaults.")
      .def(py::init(&controllerOf), py::arg("params"))
      .def(
          "update",
          [](PyController& c, const py::object& t, const py::object& eta, const py::object& nu,
             const py::object& reference) {
            const char* f = "Controller.update";
            return c.update(realNumber(t, f, "t"), vec6(eta, f, "eta", NonFinite::kAllow),
                            vec6(nu, f, "nu", NonFinite::kAllow),
                            referenceOf(reference, f, "reference"));
          },
          py::arg("t"), py::arg("eta"), py::arg("nu"), py::arg("reference"),
          "One control period at time t [s]: measured eta [m, rad], nu [m/s, rad/s] and the "
          "reference (a Reference, or a setpoint eta_d with zero derivatives). Returns tau "
          "[N, N m], to be held until the next call. A NaN or infinite measurement is taken: "
          "the law rejects the sample and holds its last command (status input_rejected).")
      .def("reset", &PyController::reset,
           "The next update() is a first sample (integrators and counters back to zero).")
      .def_property_readonly(
          "status", &PyController::status,
          "The latest update(): tau_computed, tau_sent, nu_d, sliding variables, trigger and "
          "saturation flags, trigger counts and intervals (with thrusters an event is a "
          "change of B u_sent, as in uuvtrack.sim.Controller).")
      .def_property_readonly("params", &PyController::paramsDict,
                             "The parameters as a dict (every key, defaults filled in; for a "
                             "general vehicle its vehicle_model, controller_model and "
                             "thrusters too).")
      .def_property_readonly(
          "thrusters", &PyController::thrusters,
          "u_computed, u_sent [N], tau_sent, sent, saturated, commands per thruster; None "
          "without thrusters.")
      .def("set_thruster_health", &PyController::setThrusterHealth, py::arg("index"),
           py::arg("fraction"),
           "As uuvtrack.sim.Controller.set_thruster_health: thruster `index` (0-based) now "
           "gives `fraction` in [0, 1] of its thrust; returns whether the thrusters in "
           "service still produce every actuated DoF. ValueError without thrusters.")
      .def_property_readonly(
          "kind", [](const PyController& c) { return std::string(controllerKindName(c.kind())); })
      .def_property_readonly("vehicle_model", &PyController::vehicleModel,
                             "'paper' (the paper's model) or 'general' (the dict's vehicle)")
      .def("__repr__", [](const PyController& c) {
        const ControllerParams<double>& p = c.params();
        std::string vehicle;
        if (c.vehicleModel() != "paper")
          vehicle = " vehicle_model='" + c.vehicleModel() +
                    "' thrusters=" + std::to_string(c.thrusterCount());
        return "<uuvtrack.Controller kind='" + std::string(controllerKindName(p.kind)) + "'" +
               vehicle + " control_period=" + fmtNumber(p.period) +
               " s thrust_limit=" + fmtNumber(p.tau_max) + " N>";
      });
}

}  // namespace uuvtrack::python
