#pragma once
/// \file
/// A control law in front of N thrusters: the law's generalised force is allocated to
/// thrust commands u (Allocator), and the event trigger gates either each thruster's
/// command (ThrusterTrigger::kPerThruster: what goes on the bus to the thruster
/// controllers) or the six forces before allocation (kPerDof). For the ISMC kinds the law
/// itself already sees the achieved force B u (AllocatedActuation), so its anti-windup holds
/// the integrals that the thrusters cannot follow. Fixed size, no heap, no virtual.
#include <array>
#include <cstdint>

#include "uuvtrack/allocation/allocator.hpp"
#include "uuvtrack/allocation/thruster_setup.hpp"
#include "uuvtrack/control/actuation.hpp"
#include "uuvtrack/control/controller_base.hpp"
#include "uuvtrack/control/controller_gate.hpp"
#include "uuvtrack/control/controller_params.hpp"
#include "uuvtrack/control/dual_loop_ismc.hpp"
#include "uuvtrack/core/types.hpp"
#include "uuvtrack/dynamics/general_model.hpp"
#include "uuvtrack/guidance/reference.hpp"
#include "uuvtrack/trigger/event_trigger_gate.hpp"

namespace uuvtrack {

/// What one update() did at the thrusters.
template <class Scalar, int N>
struct ThrusterStatus {
  Eigen::Matrix<Scalar, N, 1> u_computed;  ///< allocation of the law's force [N]
  Eigen::Matrix<Scalar, N, 1> u_sent;      ///< what the thrusters hold [N]
  Vector6<Scalar> tau_sent;                ///< B u_sent [N, N m]
  std::array<bool, N> sent;                ///< thruster i got a new command at this sample
  std::array<bool, N> saturated;           ///< u_computed,i at its forward or reverse limit
  std::array<std::uint32_t, N> commands;   ///< commands sent per thruster since reset()
};

/// What a ThrusterController links. kRunTime (the default): the trigger mode and the
/// saturation method come from the ThrusterSetup at run time. kPerThrusterScale: fixed at
/// compile time to the per-thruster gate and kScale (the setup's trigger and allocation are
/// not read), so firmware that needs only those links neither the per-DoF path nor the
/// redistribution; with the same setup values the numbers are the same.
enum class ThrusterVariant : unsigned char { kRunTime = 0, kPerThrusterScale = 1 };

/// The ISMC law of a thruster vehicle: Fossen's general model in the speed loop and the
/// achieved force of the allocation in its anti-windup. (V = kPerThrusterScale: its
/// allocation fixed to kScale, AllocatedActuation<Scalar, N, true>.)
template <class Scalar, int N, ThrusterVariant V = ThrusterVariant::kRunTime>
using ThrusterIsmc =
    DualLoopIsmc<Scalar, GeneralModel<Scalar>,
                 AllocatedActuation<Scalar, N, V == ThrusterVariant::kPerThrusterScale>>;

/// Tag of ThrusterController's constructor that builds the law in place.
struct InPlaceLaw {};
inline constexpr InPlaceLaw kInPlaceLaw{};

/// Law: any controller with the ControllerBase interface (DualLoopIsmc, ThrusterIsmc, Pid,
/// DualLoopPid); it runs time-triggered (its own tau_sent is its tau_computed), the gate
/// here decides what is sent. With event_triggered false every thruster receives its
/// command at every accepted sample. V: what is chosen at run time (ThrusterVariant).
template <class Law, int N_, ThrusterVariant V = ThrusterVariant::kRunTime>
class ThrusterController {
 public:
  using Scalar = typename Law::Scalar;
  static constexpr int N = N_;
  static constexpr ThrusterVariant kVariant = V;
  using Vec6 = Vector6<Scalar>;
  using VecN = Eigen::Matrix<Scalar, N, 1>;
  using Status = ThrusterStatus<Scalar, N>;

  /// law constructed by the caller (its gains, model and actuation); the allocator assumed
  /// ok(); trigger: params.trigger of the controller (thresholds per DoF, min_interval and
  /// policy for both modes); setup: sigma, xi, trigger mode and saturation method. Both gates
  /// come from controller_gate.hpp: the per-DoF gate as every six-channel controller's
  /// (limit events at params.tau_max); the per-thruster gate has no limit events (a
  /// thruster's forward and reverse limits differ).
  template <int K>
  ThrusterController(const Law& law, const ControllerParams<Scalar>& params,
                     const ThrusterSetup<Scalar, N, K>& setup, bool event_triggered)
      : ThrusterController(kInPlaceLaw, params, setup, event_triggered, law) {}

  /// The same with the law constructed in place from law_args (the arguments of one of
  /// Law's constructors), so that no copy of it is made: firmware that builds the
  /// controller once does not link the law's copy constructor (548 B of text in the
  /// 8-thruster Cortex-M4 image, docs/firmware.md).
  template <int K, class... LawArgs>
  ThrusterController(InPlaceLaw /*tag*/, const ControllerParams<Scalar>& params,
                     const ThrusterSetup<Scalar, N, K>& setup, bool event_triggered,
                     const LawArgs&... law_args)
      : law_(law_args...),
        alloc_(setup.allocator()),
        method_(kFixed ? SaturationMethod::kScale : setup.allocation),
        mode_(kFixed ? ThrusterTrigger::kPerThruster : setup.trigger),
        event_triggered_(event_triggered),
        thruster_gate_(makeGate<Scalar, N>(params.trigger, event_triggered,
                                           VecN::Constant(setup.sigma), VecN::Constant(setup.xi),
                                           Scalar(0))),
        dof_gate_(makeDofGate(params, event_triggered)) {
    reset();
  }

  /// The next update() is a first sample: every thruster receives a command.
  void reset() {
    law_.reset();
    thruster_gate_.reset();
    dof_gate_.reset();
    status_.u_computed.setZero();
    status_.u_sent.setZero();
    status_.tau_sent.setZero();
    status_.sent.fill(false);
    status_.saturated.fill(false);
    status_.commands.fill(0u);
    first_ = true;
  }

  /// One control period. Returns the thrust commands u_sent [N], to be held until the next
  /// call. A sample the law rejects changes nothing here (sent all false).
  const VecN& update(Scalar t, const Vec6& eta, const Vec6& nu, const Reference<Scalar>& ref) {
    status_.sent.fill(false);
    law_.update(t, eta, nu, ref);
    if (law_.status().input_rejected) return status_.u_sent;
    const AllocationResult<Scalar, N> a =
        kFixed ? alloc_.allocateScaled(law_.tau()) : alloc_.allocate(law_.tau(), method_);
    status_.u_computed = a.u;
    for (int i = 0; i < N; ++i) {
      const auto k = static_cast<std::size_t>(i);
      const Scalar lim = a.u(i) >= Scalar(0) ? alloc_.forwardLimit()(i) : alloc_.reverseLimit()(i);
      status_.saturated[k] = abs(a.u(i)) >= lim * (Scalar(1) - Scalar(1e-6));
    }
    VecN next = status_.u_sent;
    if (!event_triggered_) {
      next = a.u;
      status_.sent.fill(true);
    } else if (kFixed || mode_ == ThrusterTrigger::kPerThruster) {
      next = thruster_gate_.update(t, a.u);
      status_.sent = thruster_gate_.status().triggered;
    } else {
      const Vec6& tau_held = dof_gate_.update(t, law_.tau());
      bool any = false;
      for (bool b : dof_gate_.status().triggered) any = any || b;
      if (any || first_) {
        next = alloc_.allocate(tau_held, method_).u;
        for (int i = 0; i < N; ++i)
          status_.sent[static_cast<std::size_t>(i)] = first_ || next(i) != status_.u_sent(i);
      }
    }
    for (int i = 0; i < N; ++i)
      if (status_.sent[static_cast<std::size_t>(i)])
        ++status_.commands[static_cast<std::size_t>(i)];
    status_.u_sent = next;
    status_.tau_sent = alloc_.B() * next;
    first_ = false;
    return status_.u_sent;
  }

  const Status& thrusterStatus() const { return status_; }
  /// The law's status (tau_computed, nu_d, surfaces, saturation of the achieved force).
  const ControllerStatus<Scalar>& status() const { return law_.status(); }
  const Law& law() const { return law_; }
  const Allocator<Scalar, N>& allocator() const { return alloc_; }
  ThrusterTrigger mode() const { return mode_; }
  bool eventTriggered() const { return event_triggered_; }

 private:
  static constexpr bool kFixed = V == ThrusterVariant::kPerThrusterScale;
  static Scalar abs(Scalar x) { return x < Scalar(0) ? -x : x; }

  Law law_;
  Allocator<Scalar, N> alloc_;
  SaturationMethod method_;
  ThrusterTrigger mode_;
  bool event_triggered_;
  EventTriggerGate<Scalar, N> thruster_gate_;
  EventTriggerGate<Scalar, 6> dof_gate_;
  Status status_{};
  bool first_ = true;
};

/// The EDLISMC (or DLISMC) of a thruster vehicle: ThrusterIsmc built from the controller
/// parameters, the controller's general model and the setup.
template <class Scalar, int N, int K>
inline ThrusterController<ThrusterIsmc<Scalar, N>, N> makeThrusterIsmc(
    const ControllerParams<Scalar>& params, const GeneralVehicleParams<Scalar>& model,
    const ThrusterSetup<Scalar, N, K>& setup, bool event_triggered) {
  const ThrusterIsmc<Scalar, N> law(
      params, GeneralModel<Scalar>(model),
      AllocatedActuation<Scalar, N>(setup.allocator(), params.tau_max, setup.allocation));
  return ThrusterController<ThrusterIsmc<Scalar, N>, N>(law, params, setup, event_triggered);
}

}  // namespace uuvtrack
