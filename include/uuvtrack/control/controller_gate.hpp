#pragma once
/// \file
/// The one builder of a controller's event-trigger gate. Both outputs of Controller<Law,
/// Output> (ForceOutput, ThrusterOutput), and so every controller on every path, build their
/// gates here, so that a rule of the trigger section (thresholds, dwell, policy, limit
/// events) means the same everywhere.
#include "uuvtrack/control/controller_params.hpp"
#include "uuvtrack/trigger/event_trigger_gate.hpp"

namespace uuvtrack {

/// A gate over N channels from the controller's trigger section:
///  - event_triggered (EDLISMC): thresholds sigma, xi per channel, params.trigger's minimum
///    dwell and policy; the policy's limit events (event_at_limit) fire at `limit` (0: the
///    channels have no symmetric limit, no limit events);
///  - time-triggered (the other kinds): sigma = xi = 0, no dwell, the paper's static rule, no
///    limit events, so that every accepted sample transmits every channel and the gate's
///    counters count the samples.
template <class Scalar, int N, TriggerRuleSet Rules = kAllTriggerRules>
inline EventTriggerGate<Scalar, N, Rules> makeGate(const EventTriggerParams<Scalar>& trigger,
                                                   bool event_triggered,
                                                   const Eigen::Matrix<Scalar, N, 1>& sigma,
                                                   const Eigen::Matrix<Scalar, N, 1>& xi,
                                                   Scalar limit) {
  using VecN = Eigen::Matrix<Scalar, N, 1>;
  if (!event_triggered)
    return EventTriggerGate<Scalar, N, Rules>(VecN::Zero(), VecN::Zero(), Scalar(0),
                                              TriggerPolicyParams<Scalar>::paper(), Scalar(0));
  return EventTriggerGate<Scalar, N, Rules>(sigma, xi, trigger.min_interval, trigger.policy, limit);
}

/// The six-channel gate of a controller (on the generalised force): params.trigger's sigma
/// and xi, limit events at the thrust limit params.tau_max.
template <class Scalar, TriggerRuleSet Rules = kAllTriggerRules>
inline EventTriggerGate<Scalar, 6, Rules> makeDofGate(const ControllerParams<Scalar>& params,
                                                      bool event_triggered) {
  return makeGate<Scalar, 6, Rules>(params.trigger, event_triggered, params.trigger.sigma,
                                    params.trigger.xi, params.tau_max);
}

}  // namespace uuvtrack
