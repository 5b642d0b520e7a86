#pragma once
/// \file
/// The one composition of a controller: a control law behind an output, chosen by types,
///
///     Controller<Law, Output>
///
///  - Law: DualLoopIsmc (on the paper's model or Fossen's general model, with clipped or
///    allocated actuation), Pid or DualLoopPid; every law shares the sample guard of
///    ControllerBase and reports ControllerStatus;
///  - Output: ForceOutput (six force channels behind the event-trigger gate) or
///    ThrusterOutput (allocation to N thrusters, the gate per thruster or per DoF); both
///    build their gates with makeGate()/makeDofGate() (controller_gate.hpp).
///
/// Named compositions: StaticController<Scalar, Kind> (static_controller.hpp, a kind of
/// Sec. 5.1 on six channels, what the firmware image runs) and ThrusterController<Law, N, K>
/// with makeThrusterIsmc() (thruster_controller.hpp). A run-time choice of the kind is host
/// code (the simulator and the Python module), not part of this library.
#include <array>
#include <type_traits>
#include <utility>

#include "uuvtrack/control/controller_base.hpp"
#include "uuvtrack/control/controller_params.hpp"
#include "uuvtrack/control/controller_validation.hpp"
#include "uuvtrack/core/types.hpp"
#include "uuvtrack/guidance/reference.hpp"

namespace uuvtrack {

namespace detail {
/// T has setThrusterHealth(int, S) (a law whose actuation allocates to thrusters).
template <class T, class S, class = void>
struct HasThrusterHealth : std::false_type {};
template <class T, class S>
struct HasThrusterHealth<
    T, S, std::void_t<decltype(std::declval<T&>().setThrusterHealth(0, std::declval<S>()))>>
    : std::true_type {};
/// T has setThrusterStuck(int, S).
template <class T, class S, class = void>
struct HasThrusterStuck : std::false_type {};
template <class T, class S>
struct HasThrusterStuck<
    T, S, std::void_t<decltype(std::declval<T&>().setThrusterStuck(0, std::declval<S>()))>>
    : std::true_type {};
}  // namespace detail

/// Law behind Output. One control period is update(): the law's sample guard (ControllerBase)
/// accepts or rejects the sample; an accepted sample's saturated candidate goes to the
/// output, which decides what is sent; a rejected one sends nothing and changes no state.
/// status() is the law's ControllerStatus (tau_sent and triggered are the output's: the
/// force the actuators hold and the force channels that changed); outputStatus() the
/// output's own counters. Fixed size, no heap, no virtual.
template <class Law_, class Output_>
class Controller {
 public:
  using Law = Law_;
  using Output = Output_;
  using Scalar = typename Law::Scalar;
  using Vec6 = Vector6<Scalar>;
  using Setup = typename Output::Setup;
  using Command = typename Output::Command;

  /// params assumed validated (Controller::validate), setup too; params.kind is
  /// not read. event_triggered: the output's gate applies params.trigger (EDLISMC);
  /// otherwise every accepted sample is sent. law_args: what Law's constructor takes after
  /// params (nothing for the paper's model; the model and the actuation for a general-model
  /// DualLoopIsmc); the law is built in place.
  template <class... LawArgs>
  Controller(const ControllerParams<Scalar>& params, const Setup& setup, bool event_triggered,
             const LawArgs&... law_args)
      : law_(params, law_args...), output_(params, setup, event_triggered) {}

  /// The gate before construction: validate(params), and for an event-triggered controller
  /// the trigger rule, which must be one the output's gates compile (Output::kTriggerRules;
  /// refused at trigger.policy.kind otherwise).
  static ValidationResult validate(const ControllerParams<Scalar>& params, bool event_triggered) {
    if (event_triggered && !hasTriggerRule(Output::kTriggerRules, params.trigger.policy.kind))
      return ValidationResult::failure("trigger.policy.kind",
                                       "a rule this controller does not compile (its Rules)");
    return uuvtrack::validate(params);
  }

  /// The next update() is a first sample (every channel is sent); counters to zero.
  void reset() {
    law_.reset();
    output_.reset();
  }

  /// One control period at time t [s] with the measured eta [m, rad], nu [m/s, rad/s] and
  /// the reference. Returns the command the actuators hold until the next call: tau_sent
  /// [N, N m] for ForceOutput, the thrust commands u_sent [N] for ThrusterOutput.
  ///
  /// A DoF the output does not actuate (a passive one, ThrusterSetup::actuated) is not
  /// tracked: the law sees its reference at the measured pose with no motion (eta_d,j =
  /// eta_j, its derivatives 0), so its error and its integral stay zero and the law asks
  /// nothing of it; the vehicle's restoring moments and damping keep it.
  const Command& update(Scalar t, const Vec6& eta, const Vec6& nu, const Reference<Scalar>& ref) {
    if (output_.allActuated()) {
      law_.update(t, eta, nu, ref, output_);
    } else {
      Reference<Scalar> tracked = ref;
      for (int j = 0; j < 6; ++j) {
        if (output_.actuated(j)) continue;
        tracked.eta_d(j) = eta(j);
        tracked.eta_d_dot(j) = Scalar(0);
        tracked.eta_d_ddot(j) = Scalar(0);
      }
      law_.update(t, eta, nu, tracked, output_);
    }
    return output_.command();
  }

  /// A thruster fault the controller is told of: thruster i (0-based, below the output's
  /// count) now gives `fraction` in [0, 1] of its commanded thrust (0: dead). The output's
  /// allocation and the law's (AllocatedActuation, where the law has one) change together
  /// (Allocator::setHealth); a dead thruster is sent no further command. Returns whether
  /// the thrusters in service still produce every actuated DoF (false: the allocation
  /// produces what they can). Only for a ThrusterOutput. Recomputes a 6 x 6 inverse; no heap.
  template <class O = Output>
  auto setThrusterHealth(int i, Scalar fraction)
      -> decltype(std::declval<O&>().setThrusterHealth(i, fraction)) {
    if constexpr (detail::HasThrusterHealth<Law, Scalar>::value)
      law_.setThrusterHealth(i, fraction);
    return output_.setThrusterHealth(i, fraction);
  }

  /// A stuck thruster the controller is told of, with the thrust it holds [N] (its ESC's
  /// telemetry, say): out of service as a dead one, and its force a feed-forward of the
  /// allocation (Allocator::setStuck), in the output and in the law's actuation alike.
  /// Returns as setThrusterHealth(). Only for a ThrusterOutput.
  template <class O = Output>
  auto setThrusterStuck(int i, Scalar thrust)
      -> decltype(std::declval<O&>().setThrusterStuck(i, thrust)) {
    if constexpr (detail::HasThrusterStuck<Law, Scalar>::value) law_.setThrusterStuck(i, thrust);
    return output_.setThrusterStuck(i, thrust);
  }

  const ControllerStatus<Scalar>& status() const { return law_.status(); }
  const typename Output::Status& outputStatus() const { return output_.status(); }
  const Command& command() const { return output_.command(); }
  const Law& law() const { return law_; }
  const Output& output() const { return output_; }

 private:
  Law law_;
  Output output_;
};

}  // namespace uuvtrack
