#pragma once
/// \file
/// The controller of one run, whichever vehicle: the library's controllers behind one
/// host-side interface (virtual here; the library itself has none). Host-only.
#include <array>
#include <memory>

#include "config/scenario.hpp"
#include "uuvtrack/control/controller_base.hpp"
#include "uuvtrack/control/thruster_output.hpp"
#include "uuvtrack/guidance/reference.hpp"

namespace uuvtrack::sim {

using SimThrusterStatus = ThrusterStatus<double, kSimMaxThrusters>;

/// The controller of one run, whichever vehicle: the library's controllers behind one
/// host-side interface (virtual here; the library itself has none). For the paper model
/// KindController<double> (the kind chosen at run time); for the general model the ISMC
/// kinds with GeneralModel in the speed loop behind ForceOutput; with thrusters a
/// ThrusterController around the kind's law (allocation, the per-thruster or per-DoF gate).
class SimController {
 public:
  virtual ~SimController() = default;
  /// One control period; returns tau_sent [N, N m] (B u_sent with thrusters).
  virtual const Vec6& update(double t, const Vec6& eta, const Vec6& nu,
                             const Reference<double>& ref) = 0;
  virtual const ControllerStatus<double>& status() const = 0;
  /// Per DoF: the law's own clip at +-tau_max acted at the latest accepted sample
  /// (|demand_j| >= tau_max, the rule of clipThrust). status().saturated, except for the ISMC
  /// kinds with thrusters, whose status also counts a shortfall of the allocation
  /// (AllocatedActuation, for the anti-windup): that is the thrusters' saturation.
  virtual std::array<bool, 6> lawClipped() const { return status().saturated; }
  /// The thrusters' status (u_sent, sent, ...); nullptr without thrusters.
  virtual const SimThrusterStatus* thrusters() const { return nullptr; }
  /// A thruster fault the controller is told of (Controller::setThrusterHealth): thruster i
  /// (0-based) gives `fraction` of its thrust. Returns whether the thrusters in service
  /// still produce every actuated DoF (true without thrusters: nothing to tell).
  virtual bool setThrusterHealth(int /*i*/, double /*fraction*/) { return true; }
  /// A stuck thruster the controller is told of, with the thrust it holds [N]
  /// (Controller::setThrusterStuck); the default ignores it, as setThrusterHealth's.
  virtual bool setThrusterStuck(int /*i*/, double /*thrust*/) { return true; }
};

/// The controller runScenario() uses for `kind` on this scenario's vehicle.
std::unique_ptr<SimController> makeController(const Scenario& scenario, ControllerKind kind);

}  // namespace uuvtrack::sim
