#pragma once
/// \file
/// The six-channel output of a controller: the law's generalised force behind the gate of
/// makeDofGate(), each channel held until its next event (zero-order hold). One of the two
/// outputs of Controller<Law, Output> (the other: ThrusterOutput, thruster_output.hpp).
#include <array>

#include "uuvtrack/control/controller_gate.hpp"
#include "uuvtrack/control/controller_params.hpp"
#include "uuvtrack/core/types.hpp"
#include "uuvtrack/trigger/event_trigger_gate.hpp"

namespace uuvtrack {

/// What a vehicle without a thruster model receives: tau_sent, six channels [N, N m].
///
/// The Output interface of Controller<Law, Output> (every output provides it):
///
///     using Setup, Command, Status;
///     Output(const ControllerParams<Scalar>&, const Setup&, bool event_triggered);
///     const Vec6& send(Scalar t, const Vec6& tau_computed, std::array<bool, 6>& triggered);
///     void hold();                      // a rejected sample: nothing is sent
///     void reset();
///     const Command& command() const;   // what the actuators hold
///     const Status& status() const;     // the output's counters
///     bool allActuated() const; bool actuated(int j) const;   // DoFs it can act on
///
/// send() returns the force the actuators hold (tau_sent) and marks the force channels that
/// changed at this sample in `triggered`.
template <class Scalar_, TriggerRuleSet Rules = kAllTriggerRules>
class ForceOutput {
 public:
  using Scalar = Scalar_;
  using Vec6 = Vector6<Scalar>;
  /// Nothing to set up beyond the controller's parameters.
  struct Setup {};
  using Command = Vec6;
  using Status = EventTriggerStatus<Scalar, 6>;
  using Gate = EventTriggerGate<Scalar, 6, Rules>;
  static constexpr TriggerRuleSet kTriggerRules = Rules;

  /// event_triggered: the gate applies params.trigger (with limit events at params.tau_max);
  /// otherwise every accepted sample sends every channel and the counters count samples.
  ForceOutput(const ControllerParams<Scalar>& params, const Setup& /*setup*/, bool event_triggered)
      : gate_(makeDofGate<Scalar, Rules>(params, event_triggered)) {}

  const Vec6& send(Scalar t, const Vec6& tau_computed, std::array<bool, 6>& triggered) {
    const Vec6& held = gate_.update(t, tau_computed);
    triggered = gate_.status().triggered;
    return held;
  }
  void hold() { gate_.hold(); }
  void reset() { gate_.reset(); }

  const Command& command() const { return gate_.held(); }
  const Status& status() const { return gate_.status(); }
  const Gate& gate() const { return gate_; }
  /// Six force channels act on every DoF.
  static constexpr bool allActuated() { return true; }
  static constexpr bool actuated(int /*j*/) { return true; }

 private:
  Gate gate_;
};

}  // namespace uuvtrack
