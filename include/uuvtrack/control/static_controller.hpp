#pragma once
/// \file
/// One control law behind one event-trigger gate (GatedController), and the controller
/// chosen at compile time (StaticController<Scalar, Kind>): the pieces the run-time facade
/// Controller<Scalar> is built from, and what firmware that needs only one kind links.
#include "uuvtrack/control/controller_base.hpp"
#include "uuvtrack/control/controller_gate.hpp"
#include "uuvtrack/control/controller_params.hpp"
#include "uuvtrack/control/dual_loop_ismc.hpp"
#include "uuvtrack/control/dual_loop_pid.hpp"
#include "uuvtrack/control/pid.hpp"
#include "uuvtrack/core/types.hpp"
#include "uuvtrack/guidance/reference.hpp"
#include "uuvtrack/trigger/event_trigger_gate.hpp"

namespace uuvtrack {

/// The control law of each kind: DualLoopIsmc for kEdlismc and kDlismc, Pid, DualLoopPid.
template <class Scalar, ControllerKind K>
struct ControlLawOf {
  using type = DualLoopIsmc<Scalar>;
};
template <class Scalar>
struct ControlLawOf<Scalar, ControllerKind::kPid> {
  using type = Pid<Scalar>;
};
template <class Scalar>
struct ControlLawOf<Scalar, ControllerKind::kDlpid> {
  using type = DualLoopPid<Scalar>;
};
template <class Scalar, ControllerKind K>
using ControlLaw = typename ControlLawOf<Scalar, K>::type;

/// A control law (DualLoopIsmc, Pid or DualLoopPid) behind the six-channel gate of
/// makeDofGate(): with event_triggered the gate has params.trigger's thresholds, dwell,
/// policy and limit events at params.tau_max (EDLISMC); otherwise every accepted sample
/// transmits every channel and triggerStatus() counts the samples. The status is the law's
/// own (no copy).
template <class Law>
class GatedController {
 public:
  using Scalar = typename Law::Scalar;
  using Vec6 = Vector6<Scalar>;
  using Gate = EventTriggerGate<Scalar, 6>;

  /// params assumed validated (validate(const ControllerParams&)); params.kind is not read.
  /// law_args: what Law's constructor takes after params (e.g. the model and the actuation
  /// of DualLoopIsmc<Scalar, GeneralModel<Scalar>>); the law is built in place.
  template <class... LawArgs>
  GatedController(const ControllerParams<Scalar>& params, bool event_triggered,
                  const LawArgs&... law_args)
      : law_(params, law_args...), gate_(makeDofGate(params, event_triggered)) {}

  /// The next update() is a first sample (every channel transmits); counters to zero.
  void reset() {
    law_.reset();
    gate_.reset();
  }

  /// One control period: measured eta [m, rad], nu [m/s, rad/s] and the reference at time
  /// t [s]. Returns tau_sent [N, N m], to be held until the next call.
  const Vec6& update(Scalar t, const Vec6& eta, const Vec6& nu, const Reference<Scalar>& ref) {
    return law_.update(t, eta, nu, ref, gate_);
  }

  const ControllerStatus<Scalar>& status() const { return law_.status(); }
  /// Event counters; a time-triggered law counts every accepted sample.
  const EventTriggerStatus<Scalar, 6>& triggerStatus() const { return gate_.status(); }
  const Law& law() const { return law_; }
  const Gate& gate() const { return gate_; }

 private:
  Law law_;
  Gate gate_;
};

/// The controller of kind K, fixed at compile time: ControlLaw<Scalar, K> behind the gate
/// (event-triggered for kEdlismc only). Same update() / reset() / status() /
/// triggerStatus() as the run-time Controller<Scalar>, and the same numbers for the same
/// parameters, but it holds and links only that one law (an EDLISMC image has no PID code).
/// params.kind is not read: K decides. StaticController<S, kEdlismc> and <S, kDlismc> share
/// their base class (GatedController<DualLoopIsmc<S>>), so code taking the base serves both.
template <class Scalar_, ControllerKind K>
class StaticController : public GatedController<ControlLaw<Scalar_, K>> {
 public:
  using Scalar = Scalar_;
  using Law = ControlLaw<Scalar, K>;
  using Gated = GatedController<Law>;
  static constexpr ControllerKind kKind = K;

  /// params assumed validated (validate(const ControllerParams&)).
  explicit StaticController(const ControllerParams<Scalar>& params)
      : Gated(params, K == ControllerKind::kEdlismc) {}

  static constexpr ControllerKind kind() { return K; }
};

}  // namespace uuvtrack
