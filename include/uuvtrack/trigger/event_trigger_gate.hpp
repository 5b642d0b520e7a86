#pragma once
/// \file
/// The event-trigger gate of Ju et al. 2025, eq. (39)-(41), evaluated at the control samples.
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>

#include <Eigen/Core>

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

/// Per-channel event-trigger gate, eq. (39)-(41) of Ju et al. 2025.
///
/// At every control sample t the candidate command tau(t) (the saturated output of the
/// control law) is compared with the value held since channel i's last event t_k:
///
///     channel i transmits  <=>  |tau_i(t_k) - tau_i(t)| >= sigma_i |tau_i(t)| + xi_i
///                               and t - t_k >= min_interval,
///
/// otherwise it keeps tau_i(t_k) (zero-order hold). The first update() after construction
/// or reset() transmits every channel. sigma = xi = 0 gives a time-triggered gate (every
/// sample transmits, since |d| >= 0 always holds), which is how the time-triggered
/// controllers count their updates.
///
/// Zeno behaviour: the paper proves a positive lower bound on the inter-event time of the
/// continuously monitored condition (eq. (42)-(43)). Here the condition is evaluated only
/// at the control samples, so two events of one channel are at least one control period
/// apart by construction (and at least min_interval apart when that is larger); an
/// infinite number of events in finite time is impossible whatever sigma and xi are.
///
/// A sample with a non-finite tau or a time not after the previous update() changes
/// nothing: no event, the held value stays, the status is unchanged except triggered (all
/// false). Fixed size, no heap.
template <class Scalar_, int N>
class EventTriggerGate {
 public:
  using Scalar = Scalar_;
  using VecN = Eigen::Matrix<Scalar, N, 1>;
  using Status = EventTriggerStatus<Scalar, N>;

  /// sigma_i in [0, 1) [-], xi_i >= 0 [units of tau], min_interval >= 0 [s] (assumed valid).
  EventTriggerGate(const VecN& sigma, const VecN& xi, Scalar min_interval = Scalar(0))
      : sigma_(sigma), xi_(xi), min_interval_(min_interval) {
    reset();
  }

  /// Forget every event: the next update() transmits all channels; held value zero.
  void reset() {
    held_.setZero();
    first_ = true;
    t_prev_ = Scalar(0);
    status_.count.fill(0u);
    status_.first_event_time.fill(Scalar(0));
    status_.last_event_time.fill(Scalar(0));
    status_.min_interval.fill(Scalar(0));
    status_.max_interval.fill(Scalar(0));
    status_.triggered.fill(false);
  }

  /// Evaluate the trigger condition at sample time t [s] for the candidate command tau;
  /// returns the command the actuators hold from t on, eq. (40).
  const VecN& update(Scalar t, const VecN& tau) {
    using std::abs;
    using std::isfinite;
    status_.triggered.fill(false);
    if (!isfinite(t) || !tau.allFinite() || (!first_ && !(t > t_prev_))) return held_;
    for (int i = 0; i < N; ++i) {
      const auto k = static_cast<std::size_t>(i);
      bool fire = first_;
      if (!first_) {
        const Scalar since = t - status_.last_event_time[k];
        // Tolerance for sample times like k * 0.1 accumulated in float.
        const Scalar slack =
            Scalar(16) * std::numeric_limits<Scalar>::epsilon() * (abs(t) + Scalar(1));
        const bool spaced = since + slack >= min_interval_;
        fire = spaced && (abs(held_(i) - tau(i)) >= sigma_(i) * abs(tau(i)) + xi_(i));
      }
      if (!fire) continue;
      if (status_.count[k] == 0u) {
        status_.first_event_time[k] = t;
      } else {
        const Scalar dt = t - status_.last_event_time[k];
        if (status_.count[k] == 1u || dt < status_.min_interval[k]) status_.min_interval[k] = dt;
        if (dt > status_.max_interval[k]) status_.max_interval[k] = dt;
      }
      status_.last_event_time[k] = t;
      ++status_.count[k];
      status_.triggered[k] = true;
      held_(i) = tau(i);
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

 private:
  VecN sigma_;
  VecN xi_;
  Scalar min_interval_;
  VecN held_;
  bool first_ = true;
  Scalar t_prev_ = Scalar(0);
  Status status_;
};

}  // namespace uuvtrack
