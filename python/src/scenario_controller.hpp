#pragma once
/// \file
/// The simulator's controller of a vehicle (sim::makeController) for the Python module:
/// uuvtrack.sim.Controller(scenario, kind) and uuvtrack.Controller(dict) for a dict that
/// carries a general vehicle both hold one of these, so the two give the same commands.
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "config/scenario.hpp"
#include "params.hpp"
#include "run/sim_controller.hpp"

namespace uuvtrack::python {

/// Whether a controller parameter dict carries a vehicle of the general model (its
/// `vehicle_model` is "general"): uuvtrack.Controller builds it through sim::makeController.
bool carriesGeneralVehicle(const py::handle& params);

/// The scenario a general-vehicle parameter dict describes (docs/python.md, "A general
/// vehicle's controller"): its `controller_model` (general_vehicle keys), its `thrusters`
/// (the thrusters section of a scenario file), `control_period`, `thrust_limit` and the
/// controller section's keys, read by the scenario reader. Sets `kind`. Raises ParameterError
/// "ORIGIN: key 'K': message", K a key of the dict.
sim::Scenario controllerScenario(const py::handle& params, const std::string& origin,
                                 ControllerKind& kind);

/// A scenario's controller parameters as the dict uuvtrack.Controller takes: for the paper
/// model controllerParamsToDict; for the general model the same keys with `vehicle_model`,
/// the controllers' general model as `controller_model` and, with thrusters, `thrusters`,
/// every section as the scenario file spells it (dumpScenarioJson).
py::dict scenarioControllerParams(const sim::Scenario& sc, ControllerKind kind);

/// The simulator's controller of a scenario (sim::makeController): the six-channel
/// controller for the paper and general models, the thruster controller with thrusters.
class PyScenarioController {
 public:
  /// `name` is the Python class for messages ("sim.Controller").
  PyScenarioController(sim::Scenario sc, ControllerKind kind, std::string name)
      : sc_(std::move(sc)),
        c_(sim::makeController(sc_, kind)),
        kind_(kind),
        thrusters_(sc_.has_thrusters ? sc_.thrusters.count : 0),
        name_(std::move(name)) {}

  Vector6<double> update(double t, const Vector6<double>& eta, const Vector6<double>& nu,
                         const Reference<double>& ref) {
    Vector6<double> tau = c_->update(t, eta, nu, ref);  // not const: returned by move
    countEvents(t, c_->status().triggered);
    return tau;
  }
  /// A controller as built: integrators, held commands, counters and thruster health.
  void reset() {
    c_ = sim::makeController(sc_, kind_);
    events_ = EventTriggerStatus<double, 6>{};
  }
  /// The shape of uuvtrack.Controller.status. The per-channel events are those of
  /// status().triggered, counted here as the gate counts its own (EventTriggerGate): the
  /// gate's events on the paper and general models, the changes of B u_sent with thrusters
  /// (the DoF columns trig_u .. trig_r of sim.run).
  py::dict status() const { return statusDict(c_->status(), events_); }
  py::object thrusters() const {
    const sim::SimThrusterStatus* th = c_->thrusters();
    if (!th) return py::none();
    py::dict d;
    const int n = thrusters_;  // the vehicle's thrusters, not the simulator's capacity
    d["u_computed"] = std::vector<double>(th->u_computed.data(), th->u_computed.data() + n);
    d["u_sent"] = std::vector<double>(th->u_sent.data(), th->u_sent.data() + n);
    d["tau_sent"] = Vector6<double>(th->tau_sent);
    d["sent"] = std::vector<bool>(th->sent.begin(), th->sent.begin() + n);
    d["saturated"] = std::vector<bool>(th->saturated.begin(), th->saturated.begin() + n);
    d["commands"] = std::vector<std::uint32_t>(th->commands.begin(), th->commands.begin() + n);
    return std::move(d);
  }
  /// Controller::setThrusterHealth after the argument checks (ValueError naming the
  /// argument): index a thruster of the vehicle, fraction a finite number in [0, 1].
  bool setThrusterHealth(const py::handle& index, const py::handle& fraction) {
    const std::string f = name_ + ".set_thruster_health";
    // An integer (int, numpy integer: anything with __index__), not a bool nor a float that
    // happens to be integral.
    if (PyIndex_Check(index.ptr()) == 0 || PyBool_Check(index.ptr()) != 0 ||
        py::isinstance(index, py::module_::import("numpy").attr("bool_")))
      throw py::value_error(f + ": index: expected an integer, got " + typeName(index));
    const py::int_ as_int = py::reinterpret_steal<py::int_>(PyNumber_Index(index.ptr()));
    if (!as_int) throw py::error_already_set();
    int overflow = 0;
    const long long i = PyLong_AsLongLongAndOverflow(as_int.ptr(), &overflow);
    if (thrusters_ == 0) throw py::value_error(f + ": index: the vehicle has no thrusters");
    if (overflow != 0 || i < 0 || i >= thrusters_)
      throw py::value_error(f + ": index: must be in [0, " + std::to_string(thrusters_ - 1) +
                            "] (the vehicle's " + std::to_string(thrusters_) + " thrusters), got " +
                            py::repr(index).cast<std::string>());
    const double h = realNumber(fraction, f.c_str(), "fraction");  // finite, else ValueError
    if (h < 0.0 || h > 1.0)
      throw py::value_error(f + ": fraction: must be in [0, 1], got " + fmtNumber(h));
    return c_->setThrusterHealth(static_cast<int>(i), h);
  }
  ControllerKind kind() const { return kind_; }
  int thrusterCount() const { return thrusters_; }
  const sim::Scenario& scenario() const { return sc_; }
  /// The parameters the controller was built from.
  const ControllerParams<double>& params() const { return sc_.controller(kind_); }

 private:
  /// The bookkeeping of EventTriggerGate::update for the events of one sample at t.
  void countEvents(double t, const std::array<bool, 6>& triggered) {
    events_.triggered.fill(false);
    for (std::size_t k = 0; k < 6; ++k)
      if (triggered[k]) recordEvent(events_, k, t);
  }

  sim::Scenario sc_;  // what c_ is rebuilt from by reset()
  std::unique_ptr<sim::SimController> c_;
  ControllerKind kind_;
  int thrusters_;
  std::string name_;
  EventTriggerStatus<double, 6> events_{};  // zeros, as EventTriggerGate::reset leaves them
};

}  // namespace uuvtrack::python
