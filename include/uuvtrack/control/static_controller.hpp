#pragma once
/// \file
/// A controller kind of Sec. 5.1 fixed at compile time on six force channels:
/// StaticController<Scalar, Kind>, the named Controller<Law, ForceOutput> that a firmware
/// image runs. It holds and links only its kind's law (an EDLISMC image has no PID code).
#include "uuvtrack/control/controller.hpp"
#include "uuvtrack/control/controller_params.hpp"
#include "uuvtrack/control/dual_loop_ismc.hpp"
#include "uuvtrack/control/dual_loop_pid.hpp"
#include "uuvtrack/control/force_output.hpp"
#include "uuvtrack/control/pid.hpp"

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

/// The controller of kind K: ControlLaw<Scalar, K> behind the six-channel ForceOutput,
/// event-triggered for kEdlismc only. params.kind is not read: K decides.
/// StaticController<S, kEdlismc> and <S, kDlismc> share their base class
/// (Controller<DualLoopIsmc<S>, ForceOutput<S>>), so code taking the base serves both.
template <class Scalar_, ControllerKind K, TriggerRuleSet Rules = kAllTriggerRules>
class StaticController : public Controller<ControlLaw<Scalar_, K>, ForceOutput<Scalar_, Rules>> {
 public:
  using Scalar = Scalar_;
  using Base = Controller<ControlLaw<Scalar, K>, ForceOutput<Scalar, Rules>>;
  static constexpr ControllerKind kKind = K;

  /// params assumed validated (StaticController::validate).
  explicit StaticController(const ControllerParams<Scalar>& params)
      : Base(params, {}, K == ControllerKind::kEdlismc) {}

  /// validate(params), and for kEdlismc a trigger rule in Rules.
  static ValidationResult validate(const ControllerParams<Scalar>& params) {
    return Base::validate(params, K == ControllerKind::kEdlismc);
  }

  static constexpr ControllerKind kind() { return K; }
};

}  // namespace uuvtrack
