#pragma once
/// \file
/// One facade over the four controllers of Sec. 5.1 of Ju et al. 2025 (EDLISMC, DLISMC,
/// PID, DLPID), so the simulator and firmware can pick one by name. No virtual: every
/// concrete controller is a member and update() dispatches on the kind.
#include <array>
#include <cmath>
#include <cstdint>

#include "uuvtrack/control/control_common.hpp"
#include "uuvtrack/control/controller_params.hpp"
#include "uuvtrack/control/controller_presets.hpp"
#include "uuvtrack/control/controller_validation.hpp"
#include "uuvtrack/control/dual_loop_ismc.hpp"
#include "uuvtrack/control/dual_loop_pid.hpp"
#include "uuvtrack/control/pid.hpp"
#include "uuvtrack/core/types.hpp"
#include "uuvtrack/guidance/reference.hpp"
#include "uuvtrack/kinematics/euler_zyx.hpp"
#include "uuvtrack/trigger/event_trigger_gate.hpp"

namespace uuvtrack {

/// What one Controller::update() did, for logging. Filled at every update().
template <class Scalar>
struct ControllerStatus {
  Vector6<Scalar> tau_computed;  ///< saturated output of the control law at this sample [N, N m]
  Vector6<Scalar> tau_sent;      ///< what the actuators hold after the gate [N, N m]
  Vector6<Scalar> nu_d;          ///< virtual velocity (DLISMC, DLPID); J^-1 eta_d_dot for PID
  Vector6<Scalar> s_location;    ///< location-loop sliding variables (zeros for PID/DLPID)
  Vector6<Scalar> s_speed;       ///< speed-loop sliding variables (zeros for PID/DLPID)
  std::array<bool, 6>
      triggered;  ///< transmitted at this sample (all true for time-triggered kinds)
  std::array<bool, 6> saturated;  ///< |tau| reached tau_max before clipping
  AttitudeStatus attitude;        ///< kNearGimbalLock when |cos theta| < cos_theta_min
  bool input_rejected;  ///< non-finite eta/nu/reference or bad t at this sample: output held
  std::uint32_t rejected_samples;  ///< count of such samples since reset()
};

/// The controller selected by ControllerParams::kind:
///  - kEdlismc: DualLoopIsmc behind the EventTriggerGate (params.trigger);
///  - kDlismc:  DualLoopIsmc, every sample transmitted;
///  - kPid:     Pid;  - kDlpid: DualLoopPid.
/// The time-triggered kinds run through a gate with sigma = xi = 0, so triggerStatus()
/// counts every sample for them.
///
/// A sample with non-finite eta, nu or reference, or a time not after the previous
/// accepted sample, is rejected: status().input_rejected is set, the last valid command is
/// returned (zeros before the first valid sample), no integrator moves and the gate is not
/// evaluated (triggered all false). Fixed size, no heap in update().
template <class Scalar_>
class Controller {
 public:
  using Scalar = Scalar_;
  using Vec6 = Vector6<Scalar>;

  /// params assumed validated (validate(const ControllerParams&)).
  explicit Controller(const ControllerParams<Scalar>& params)
      : p_(params),
        ismc_(params),
        pid_(params),
        dlpid_(params),
        gate_(params.kind == ControllerKind::kEdlismc ? params.trigger.sigma : Vec6(Vec6::Zero()),
              params.kind == ControllerKind::kEdlismc ? params.trigger.xi : Vec6(Vec6::Zero()),
              params.kind == ControllerKind::kEdlismc ? params.trigger.min_interval : Scalar(0)) {
    reset();
  }

  /// The next update() is a first sample (surfaces start at zero, integrals at zero, every
  /// channel transmits); the held command and the counters return to zero.
  void reset() {
    ismc_.reset();
    pid_.reset();
    dlpid_.reset();
    gate_.reset();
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
  }

  /// One control period: measured eta [m, rad], nu [m/s, rad/s] and the reference at time
  /// t [s]. Returns tau_sent [N, N m], to be held until the next call.
  const Vec6& update(Scalar t, const Vec6& eta, const Vec6& nu, const Reference<Scalar>& ref) {
    using std::abs;
    using std::cos;
    bool rejected = false;
    switch (p_.kind) {
      case ControllerKind::kEdlismc:
      case ControllerKind::kDlismc: {
        ismc_.update(t, eta, nu, ref);
        rejected = ismc_.inputRejected();
        if (!rejected) {
          status_.tau_computed = ismc_.tau();
          status_.nu_d = ismc_.location().nuD();
          status_.s_location = ismc_.location().surface();
          status_.s_speed = ismc_.speed().surface();
          status_.saturated = ismc_.speed().saturated();
        }
        break;
      }
      case ControllerKind::kPid: {
        pid_.update(t, eta, nu, ref);
        rejected = pid_.inputRejected();
        if (!rejected) {
          status_.tau_computed = pid_.tau();
          status_.nu_d = pid_.nuD();
          status_.s_location.setZero();
          status_.s_speed.setZero();
          status_.saturated = pid_.saturated();
        }
        break;
      }
      case ControllerKind::kDlpid: {
        dlpid_.update(t, eta, nu, ref);
        rejected = dlpid_.inputRejected();
        if (!rejected) {
          status_.tau_computed = dlpid_.tau();
          status_.nu_d = dlpid_.nuD();
          status_.s_location.setZero();
          status_.s_speed.setZero();
          status_.saturated = dlpid_.saturated();
        }
        break;
      }
    }
    status_.input_rejected = rejected;
    if (rejected) {
      ++status_.rejected_samples;
      status_.triggered.fill(false);
      return status_.tau_sent;
    }
    const Scalar c = cos(eta(kTheta));
    status_.attitude =
        (abs(c) < p_.cos_theta_min) ? AttitudeStatus::kNearGimbalLock : AttitudeStatus::kOk;
    status_.tau_sent = gate_.update(t, status_.tau_computed);
    status_.triggered = gate_.status().triggered;
    return status_.tau_sent;
  }

  const ControllerStatus<Scalar>& status() const { return status_; }
  /// Event counters of every kind; time-triggered kinds count every accepted sample.
  const EventTriggerStatus<Scalar, 6>& triggerStatus() const { return gate_.status(); }
  const ControllerParams<Scalar>& params() const { return p_; }

  /// The concrete controllers, for tests and detailed logging.
  const DualLoopIsmc<Scalar>& dualLoopIsmc() const { return ismc_; }
  const Pid<Scalar>& pid() const { return pid_; }
  const DualLoopPid<Scalar>& dualLoopPid() const { return dlpid_; }

 private:
  ControllerParams<Scalar> p_;
  DualLoopIsmc<Scalar> ismc_;
  Pid<Scalar> pid_;
  DualLoopPid<Scalar> dlpid_;
  EventTriggerGate<Scalar, 6> gate_;
  ControllerStatus<Scalar> status_;
};

using Controllerf = Controller<float>;
using Controllerd = Controller<double>;

}  // namespace uuvtrack
