#pragma once
/// \file
/// The event-trigger gate of Ju et al. 2025, eq. (39)-(41), evaluated at the control samples.
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>

#include <Eigen/Core>

#include "uuvtrack/trigger/trigger_policy.hpp"

namespace uuvtrack {

/// Counters of one EventTriggerGate, per channel (for logging and Tables 3-4 of the paper).
template <class Scalar, int N>
struct EventTriggerStatus {
  std::array<std::uint32_t, N> count;      ///< events (transmissions) so far, first sample included
  std::array<Scalar, N> first_event_time;  ///< [s]
  std::array<Scalar, N> last_event_time;   ///< [s]
  std::array<Scalar, N>
      min_interval;  ///< shortest interval between two events [s] (0 if < 2 events)
  std::array<Scalar, N>
      max_interval;               ///< longest interval between two events [s] (0 if < 2 events)
  std::array<bool, N> triggered;  ///< event at the latest update()
};

/// Records an event of channel k at time t [s] in the counters: its count, first and last
/// times, and the shortest and longest intervals. The one bookkeeping of every event count
/// (the gate's, and a host's that counts events it did not gate).
template <class Scalar, int N>
inline void recordEvent(EventTriggerStatus<Scalar, N>& s, std::size_t k, Scalar t) {
  if (s.count[k] == 0u) {
    s.first_event_time[k] = t;
  } else {
    const Scalar interval = t - s.last_event_time[k];
    if (s.count[k] == 1u || interval < s.min_interval[k]) s.min_interval[k] = interval;
    if (interval > s.max_interval[k]) s.max_interval[k] = interval;
  }
  s.last_event_time[k] = t;
  ++s.count[k];
  s.triggered[k] = true;
}

/// Per-channel event-trigger gate, eq. (39)-(41) of Ju et al. 2025, with a choice of rule.
///
/// At every control sample t the candidate command tau(t) (the saturated output of the
/// control law) is compared with the value held since channel i's last event t_k. With the
/// static margin g_i = sigma_i |v_i| + xi_i - |held_i - v_i| of the compared value v_i:
///
///   - kStatic (the paper):  event <=> g_i <= 0, v_i = tau_i(t);
///   - kDynamic (Girard 2015): event <=> eta_i + theta g_i <= 0, v_i = tau_i(t), and after
///     the decision eta_i <- max(0, (eta_i + dt g_i) / (1 + lambda dt)) (implicit Euler);
///   - kFiltered: the static rule on v_i = the low-pass filtered tau_i
///     (v <- v + dt / (T_f + dt) (tau - v)); an event sends v_i;
///   - kConfirmed: v_i = tau_i(t), event when g_i <= 0 held at confirm_samples samples in a
///     row with one sign of v_i - held_i (a sample where it fails, or flips sign, restarts
///     the count);
///
/// With policy.event_at_limit and a limit L > 0 given to the constructor, a channel whose
/// candidate is at the limit (|tau_i(t)| >= L, the law's saturated output) and whose held
/// value differs from it has an event that sends tau_i(t), whatever the rule says: the
/// relative term would otherwise hold the actuator up to sigma L short of the thrust the
/// law asks for while the law is saturated (docs/equations.md T-5).
///
/// With policy.max_hold > 0, a channel whose command is max_hold old (t - t_k >= max_hold)
/// has an event whatever the rule says (the refresh an ESC with a command timeout needs;
/// docs/equations.md T-6); it sends the value the rule compares.
///
/// In every policy an event needs t - t_k >= min_interval (a minimum dwell); otherwise
/// the channel keeps its held value (zero-order hold). The first update() after
/// construction or reset() transmits every channel (sending tau). sigma = xi = 0 with the
/// static rule gives a time-triggered gate (every sample transmits, since |d| >= 0 always
/// holds), which is how the time-triggered controllers count their updates.
///
/// Zeno behaviour: the paper proves a positive lower bound on the inter-event time of the
/// continuously monitored condition (eq. (42)-(43)). Here every rule is evaluated only at
/// the control samples, so two events of one channel are at least one control period apart
/// by construction (and at least min_interval apart when that is larger); an infinite
/// number of events in finite time is impossible whatever the parameters are.
///
/// A sample with a non-finite tau or a time not after the previous update() changes
/// nothing: no event, the held value stays, the status is unchanged except triggered (all
/// false). Fixed size, no heap.
///
/// `Rules` (trigger_policy.hpp) is the set of rules the gate compiles: a policy outside it
/// is applied as the static rule, and Controller::validate() refuses it, naming
/// trigger.policy.kind. The default, every rule, is what host code uses; a firmware image
/// names its rule (kTriggerRules<TriggerPolicy::kFiltered>) and links no other.
template <class Scalar_, int N, TriggerRuleSet Rules = kAllTriggerRules>
class EventTriggerGate {
 public:
  using Scalar = Scalar_;
  using VecN = Eigen::Matrix<Scalar, N, 1>;
  using Status = EventTriggerStatus<Scalar, N>;
  static constexpr TriggerRuleSet kRules = Rules;

  /// Whether the gate compiles the rule p (the static rule always).
  static constexpr bool carries(TriggerPolicy p) { return hasTriggerRule(Rules, p); }

  /// sigma_i in [0, 1) [-], xi_i >= 0 [units of tau], min_interval >= 0 [s], the policy as
  /// validated by validate(ControllerParams) (assumed valid), limit > 0 the actuator limit
  /// of policy.event_at_limit [units of tau] (0: no limit events). Without a policy the gate
  /// is the paper's, eq. (39)-(41) (TriggerPolicyParams::paper()). Controllers build their
  /// gates with control/controller_gate.hpp, from the trigger section of their parameters.
  EventTriggerGate(const VecN& sigma, const VecN& xi, Scalar min_interval = Scalar(0),
                   const TriggerPolicyParams<Scalar>& policy = TriggerPolicyParams<Scalar>::paper(),
                   Scalar limit = Scalar(0))
      : sigma_(sigma),
        xi_(xi),
        min_interval_(min_interval),
        policy_(policy),
        limit_(policy.event_at_limit ? limit : Scalar(0)) {
    reset();
  }

  /// Forget every event: the next update() transmits all channels; held value zero.
  void reset() {
    held_.setZero();
    dynamic_.setZero();
    filtered_.setZero();
    streak_.setZero();
    first_ = true;
    t_prev_ = Scalar(0);
    status_.count.fill(0u);
    status_.first_event_time.fill(Scalar(0));
    status_.last_event_time.fill(Scalar(0));
    status_.min_interval.fill(Scalar(0));
    status_.max_interval.fill(Scalar(0));
    status_.triggered.fill(false);
  }

  /// A sample whose candidate is not offered (the controller rejected it): no event, the
  /// held value and the counters stay; only `triggered` is cleared.
  void hold() { status_.triggered.fill(false); }

  /// Evaluate the trigger condition at sample time t [s] for the candidate command tau;
  /// returns the command the actuators hold from t on, eq. (40).
  const VecN& update(Scalar t, const VecN& tau) {
    using std::abs;
    using std::isfinite;
    status_.triggered.fill(false);
    if (!isfinite(t) || !tau.allFinite() || (!first_ && !(t > t_prev_))) return held_;
    const Scalar dt = first_ ? Scalar(0) : t - t_prev_;
    for (int i = 0; i < N; ++i) {
      const auto k = static_cast<std::size_t>(i);
      // The value the rule compares, and sends on an event.
      Scalar value = tau(i);
      if (isPolicy<TriggerPolicy::kFiltered>()) {
        const Scalar tc = policy_.filter_time_constant;
        filtered_(i) = (first_ || !(tc > Scalar(0)))
                           ? tau(i)
                           : filtered_(i) + dt / (tc + dt) * (tau(i) - filtered_(i));
        value = filtered_(i);
      }
      bool fire = first_;
      if (!first_) {
        const Scalar since = t - status_.last_event_time[k];
        // Tolerance for sample times like k * 0.1 accumulated in float.
        const Scalar slack =
            Scalar(16) * std::numeric_limits<Scalar>::epsilon() * (abs(t) + Scalar(1));
        const bool spaced = since + slack >= min_interval_;
        const Scalar threshold = sigma_(i) * abs(value) + xi_(i);
        const Scalar error = abs(held_(i) - value);
        bool rule = isPolicy<TriggerPolicy::kDynamic>()
                        ? dynamic_(i) + policy_.theta * (threshold - error) <= Scalar(0)
                        : error >= threshold;
        if (isPolicy<TriggerPolicy::kConfirmed>()) {
          // Count the samples in a row at which the static rule holds with one sign.
          const Scalar sign = value >= held_(i) ? Scalar(1) : Scalar(-1);
          streak_(i) =
              !rule ? Scalar(0) : (streak_(i) * sign > Scalar(0) ? streak_(i) + sign : sign);
          rule = abs(streak_(i)) >= policy_.confirm_samples;
        }
        // The saturation edge: the law asks for the limit and the actuator does not hold it.
        const bool at_limit = limit_ > Scalar(0) && abs(tau(i)) >= limit_ && held_(i) != tau(i);
        if (spaced && at_limit) value = tau(i);
        // The refresh: the held command has reached its largest age.
        const bool stale = policy_.max_hold > Scalar(0) && since + slack >= policy_.max_hold;
        fire = spaced && (rule || at_limit || stale);
      }
      if (fire) {
        recordEvent(status_, k, t);
        held_(i) = value;
        streak_(i) = Scalar(0);
      }
      if (isPolicy<TriggerPolicy::kDynamic>() && dt > Scalar(0)) {
        // d eta/dt = -lambda eta + g over the period, implicit Euler (stable for any dt, the
        // steady state g / lambda exact, no exp), g at its value after the decision.
        const Scalar margin = sigma_(i) * abs(value) + xi_(i) - abs(held_(i) - value);
        const Scalar next = (dynamic_(i) + dt * margin) / (Scalar(1) + policy_.lambda * dt);
        dynamic_(i) = next > Scalar(0) ? next : Scalar(0);
      }
    }
    first_ = false;
    t_prev_ = t;
    return held_;
  }

  /// The command currently held by the actuators (zero before the first update()).
  const VecN& held() const { return held_; }
  const Status& status() const { return status_; }
  const VecN& sigma() const { return sigma_; }
  const VecN& xi() const { return xi_; }
  Scalar minInterval() const { return min_interval_; }
  /// The limit of the saturation-edge events (0: none).
  Scalar limit() const { return limit_; }
  const TriggerPolicyParams<Scalar>& policy() const { return policy_; }
  /// The dynamic policy's internal variables eta_i (zero for the other policies).
  const VecN& dynamicVariable() const { return dynamic_; }

 private:
  /// The gate applies rule P: P is the policy's and compiled in (a constant false for the
  /// rules outside Rules, so their code is not emitted).
  template <TriggerPolicy P>
  bool isPolicy() const {
    if constexpr (carries(P))
      return policy_.kind == P;
    else
      return false;
  }

  VecN sigma_;
  VecN xi_;
  Scalar min_interval_;
  TriggerPolicyParams<Scalar> policy_;
  Scalar limit_;
  VecN held_;
  VecN dynamic_;   ///< eta_i of the dynamic policy [units of tau]
  VecN filtered_;  ///< low-passed candidate of the filtered policy [units of tau]
  VecN streak_;    ///< confirmed: +-(samples in a row the rule held, with its sign)
  bool first_ = true;
  Scalar t_prev_ = Scalar(0);
  Status status_;
};

}  // namespace uuvtrack
