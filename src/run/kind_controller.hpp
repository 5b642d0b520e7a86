#pragma once
/// \file
/// Host code: the controller kind of Sec. 5.1 chosen at run time (KindController), for the
/// simulator and the Python module, which pick EDLISMC, DLISMC, PID or DLPID by name. It
/// holds one Controller<Law, ForceOutput> per law and dispatches on params.kind; the
/// numbers are those of StaticController<Scalar, Kind> for the same parameters. Firmware
/// builds its kind at compile time (StaticController) and does not link this.
#include "uuvtrack/control/controller_params.hpp"
#include "uuvtrack/control/controller_presets.hpp"
#include "uuvtrack/control/controller_validation.hpp"
#include "uuvtrack/control/static_controller.hpp"
#include "uuvtrack/core/types.hpp"
#include "uuvtrack/guidance/reference.hpp"

namespace uuvtrack::sim {

/// The controller selected by ControllerParams::kind at run time:
///  - kEdlismc: DualLoopIsmc behind the event-trigger gate (params.trigger);
///  - kDlismc:  DualLoopIsmc, every sample transmitted;
///  - kPid:     Pid;  - kDlpid: DualLoopPid.
/// The time-triggered kinds run through a gate with sigma = xi = 0, so outputStatus()
/// counts every sample for them.
template <class Scalar_>
class KindController {
 public:
  using Scalar = Scalar_;
  using Vec6 = Vector6<Scalar>;
  using Output = ForceOutput<Scalar>;

  /// params assumed validated (validate(const ControllerParams&)).
  explicit KindController(const ControllerParams<Scalar>& params)
      : params_(params),
        ismc_(params, {}, params.kind == ControllerKind::kEdlismc),
        pid_(params, {}, false),
        dlpid_(params, {}, false) {}

  /// The next update() is a first sample; the held command and the counters return to zero.
  void reset() {
    ismc_.reset();
    pid_.reset();
    dlpid_.reset();
  }

  /// One control period (Controller::update of the active kind): tau_sent [N, N m].
  const Vec6& update(Scalar t, const Vec6& eta, const Vec6& nu, const Reference<Scalar>& ref) {
    switch (params_.kind) {
      case ControllerKind::kPid:
        return pid_.update(t, eta, nu, ref);
      case ControllerKind::kDlpid:
        return dlpid_.update(t, eta, nu, ref);
      case ControllerKind::kEdlismc:
      case ControllerKind::kDlismc:
        break;
    }
    return ismc_.update(t, eta, nu, ref);
  }

  /// The active controller's status (the same struct every controller reports).
  const ControllerStatus<Scalar>& status() const {
    switch (params_.kind) {
      case ControllerKind::kPid:
        return pid_.status();
      case ControllerKind::kDlpid:
        return dlpid_.status();
      case ControllerKind::kEdlismc:
      case ControllerKind::kDlismc:
        break;
    }
    return ismc_.status();
  }
  /// Event counters of the active kind; time-triggered kinds count every accepted sample.
  const typename Output::Status& outputStatus() const {
    switch (params_.kind) {
      case ControllerKind::kPid:
        return pid_.outputStatus();
      case ControllerKind::kDlpid:
        return dlpid_.outputStatus();
      case ControllerKind::kEdlismc:
      case ControllerKind::kDlismc:
        break;
    }
    return ismc_.outputStatus();
  }
  ControllerKind kind() const { return params_.kind; }
  const ControllerParams<Scalar>& params() const { return params_; }

  /// The concrete laws, for tests and detailed logging.
  const DualLoopIsmc<Scalar>& dualLoopIsmc() const { return ismc_.law(); }
  const Pid<Scalar>& pid() const { return pid_.law(); }
  const DualLoopPid<Scalar>& dualLoopPid() const { return dlpid_.law(); }

 private:
  ControllerParams<Scalar> params_;
  Controller<DualLoopIsmc<Scalar>, Output> ismc_;
  Controller<Pid<Scalar>, Output> pid_;
  Controller<DualLoopPid<Scalar>, Output> dlpid_;
};

}  // namespace uuvtrack::sim
