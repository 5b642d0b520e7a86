#pragma once
/// \file
/// The sample guard shared by every controller (ControllerBase, CRTP) and the status struct
/// every controller reports (ControllerStatus).
#include <array>
#include <cmath>
#include <cstdint>

#include "uuvtrack/control/control_common.hpp"
#include "uuvtrack/core/types.hpp"
#include "uuvtrack/guidance/reference.hpp"
#include "uuvtrack/kinematics/euler_zyx.hpp"

namespace uuvtrack {

template <class Law, class Output>
class Controller;

/// What one update() did, for logging: the same struct for every law (DualLoopIsmc, Pid,
/// DualLoopPid) and every Controller<Law, Output> built on one. Filled at every
/// update(); a rejected sample only sets input_rejected, counts it and clears triggered,
/// every other field keeps the last accepted sample's value (zeros before the first).
template <class Scalar>
struct ControllerStatus {
  Vector6<Scalar> tau_computed;  ///< saturated output of the control law at this sample [N, N m]
  /// The force the actuators hold after the output [N, N m]: the gate's held value
  /// (ForceOutput), B u_sent (ThrusterOutput), tau_computed for a law on its own.
  Vector6<Scalar> tau_sent;
  Vector6<Scalar> nu_d;        ///< virtual velocity (DLISMC, DLPID); J^-1 eta_d_dot for PID
  Vector6<Scalar> s_location;  ///< location-loop sliding variables (zeros for PID/DLPID)
  Vector6<Scalar> s_speed;     ///< speed-loop sliding variables (zeros for PID/DLPID)
  /// Force channel sent at this sample: an event of the gate (ForceOutput; all true when
  /// time-triggered), a change of B u_sent (ThrusterOutput), all true for a law on its own.
  std::array<bool, 6> triggered;
  std::array<bool, 6> saturated;  ///< |tau| reached tau_max before clipping
  AttitudeStatus attitude;        ///< kNearGimbalLock when |cos theta| < cos_theta_min
  bool input_rejected;  ///< non-finite eta/nu/reference or bad t at this sample: output held
  std::uint32_t rejected_samples;  ///< count of such samples since reset()
};

/// The skeleton of every controller's update(), written once (CRTP):
///
///  1. input check (controlInputsValid: finite t, eta, nu, reference; t after the previous
///     accepted sample);
///  2. Derived::computeCandidate(): the control law's candidate; it returns false when the
///     candidate is not finite, and changes no committed state;
///  3. Derived::commitCandidate(): advances the law's state and writes tau_computed, nu_d,
///     s_location, s_speed and saturated into the status;
///  4. the guard's own bookkeeping: attitude flag, time of the sample, and tau_sent (through
///     the controller's output, or tau_computed itself when the law runs on its own).
///
/// A sample failing 1. or 2. is rejected: status().input_rejected is set and counted, the
/// last valid command is returned (zeros before the first valid sample), triggered is all
/// false, no state of the law or of the gate changes, so the next valid sample continues
/// bit for bit as if the rejected one had never been offered.
///
/// Derived declares `friend class ControllerBase<Derived, Scalar>` and provides
///
///     bool computeCandidate(Scalar t, const Vec6& eta, const Vec6& nu, const Reference& ref);
///     void commitCandidate(Scalar t, const Vec6& eta, const Vec6& nu, const Reference& ref,
///                          ControllerStatus<Scalar>& status);
///     void resetLaw();
///
/// and calls reset() at the end of its constructor. Fixed size, no heap, no virtual.
template <class Derived, class Scalar_>
class ControllerBase {
 public:
  using Scalar = Scalar_;
  using Vec6 = Vector6<Scalar>;
  using Status = ControllerStatus<Scalar>;

  /// The next update() is a first sample; status and counters return to zero.
  void reset() {
    status_.tau_computed.setZero();
    status_.tau_sent.setZero();
    status_.nu_d.setZero();
    status_.s_location.setZero();
    status_.s_speed.setZero();
    status_.triggered.fill(false);
    status_.saturated.fill(false);
    status_.attitude = AttitudeStatus::kOk;
    status_.input_rejected = false;
    status_.rejected_samples = 0u;
    has_previous_ = false;
    t_previous_ = Scalar(0);
    derived().resetLaw();
  }

  /// One control period, time-triggered: at time t [s], measured eta [m, rad], nu [m/s,
  /// rad/s] and the reference. Returns the clipped thrust [N, N m] (tau_sent ==
  /// tau_computed, every channel transmitted).
  const Vec6& update(Scalar t, const Vec6& eta, const Vec6& nu, const Reference<Scalar>& ref) {
    if (!accept(t, eta, nu, ref)) return status_.tau_sent;
    status_.tau_sent = status_.tau_computed;
    status_.triggered.fill(true);
    return status_.tau_sent;
  }

  const Status& status() const { return status_; }
  const Vec6& tau() const { return status_.tau_computed; }  ///< last valid clipped thrust
  const std::array<bool, 6>& saturated() const { return status_.saturated; }
  bool inputRejected() const { return status_.input_rejected; }  ///< the latest update()
  std::uint32_t rejectedSamples() const { return status_.rejected_samples; }
  Scalar cosThetaMin() const { return cos_theta_min_; }

 protected:
  /// cos_theta_min in (0, 1): the attitude flag's guard on |cos theta|.
  explicit ControllerBase(Scalar cos_theta_min) : cos_theta_min_(cos_theta_min) {}
  ~ControllerBase() = default;
  ControllerBase(const ControllerBase&) = default;
  ControllerBase& operator=(const ControllerBase&) = default;

  /// True once a sample has been accepted since reset() (false while computing the first).
  bool hasPrevious() const { return has_previous_; }

 private:
  template <class Law, class Output>
  friend class Controller;

  /// The same in front of an output (ForceOutput, ThrusterOutput), for Controller<Law, Output>
  /// only (the one composition of a law and an output):
  /// an accepted sample's tau_computed goes to output.send(t, ., triggered), which returns
  /// the force the actuators hold (tau_sent); a rejected sample calls output.hold() only.
  template <class Output>
  const Vec6& update(Scalar t, const Vec6& eta, const Vec6& nu, const Reference<Scalar>& ref,
                     Output& output) {
    if (!accept(t, eta, nu, ref)) {
      output.hold();
      return status_.tau_sent;
    }
    status_.tau_sent = output.send(t, status_.tau_computed, status_.triggered);
    return status_.tau_sent;
  }

  Derived& derived() { return static_cast<Derived&>(*this); }

  // Steps 1-3 and the attitude flag; false (and the rejection recorded) when rejected.
  bool accept(Scalar t, const Vec6& eta, const Vec6& nu, const Reference<Scalar>& ref) {
    using std::abs;
    using std::cos;
    const bool ok = controlInputsValid(t, has_previous_, t_previous_, eta, nu, ref) &&
                    derived().computeCandidate(t, eta, nu, ref);
    status_.input_rejected = !ok;
    if (!ok) {
      ++status_.rejected_samples;
      status_.triggered.fill(false);
      return false;
    }
    derived().commitCandidate(t, eta, nu, ref, status_);
    t_previous_ = t;
    has_previous_ = true;
    const Scalar c = cos(eta(kTheta));
    status_.attitude =
        (abs(c) < cos_theta_min_) ? AttitudeStatus::kNearGimbalLock : AttitudeStatus::kOk;
    return true;
  }

  Scalar cos_theta_min_;
  Status status_{};
  bool has_previous_ = false;
  Scalar t_previous_ = Scalar(0);
};

}  // namespace uuvtrack
