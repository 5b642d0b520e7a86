#pragma once
/// \file
/// The thruster output of a controller: the law's generalised force allocated to N thrust
/// commands (Allocator), with the event trigger gating either each thruster's command
/// (ThrusterTrigger::kPerThruster: what goes on the bus to the thruster controllers) or the
/// six forces before allocation (kPerDof). The Output interface is force_output.hpp's.
#include <array>
#include <cstddef>
#include <cstdint>

#include "uuvtrack/allocation/allocator.hpp"
#include "uuvtrack/allocation/thruster_setup.hpp"
#include "uuvtrack/control/controller_gate.hpp"
#include "uuvtrack/control/controller_params.hpp"
#include "uuvtrack/core/types.hpp"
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

/// N thrusters behind the allocation and the gate. Setup: the vehicle's ThrusterSetup (its
/// thrusters present, the actuated DoFs, allocator, saturation method, trigger mode and
/// per-thruster thresholds sigma, xi); an absent thruster (index >= setup.count) is never
/// sent a command and counts none;
/// params.trigger gives the dwell and the policy in both modes and the per-DoF thresholds.
/// Both gates come from controller_gate.hpp: the per-DoF gate as every six-channel
/// controller's (limit events at params.tau_max); the per-thruster gate has no limit events
/// (a thruster's forward and reverse limits differ). send() returns B u_sent and marks a
/// force channel triggered when the force the thrusters hold changed in it.
/// setThrusterHealth() tells the output of a thruster fault (Allocator::setHealth): the
/// allocation redistributes over the thrusters that remain, and a dead thruster (fraction 0)
/// holds 0 and is sent no further command (its commands stop counting).
template <class Scalar_, int N_, int K_, TriggerRuleSet Rules = kAllTriggerRules>
class ThrusterOutput {
 public:
  using Scalar = Scalar_;
  static constexpr int N = N_;
  using Vec6 = Vector6<Scalar>;
  using VecN = Eigen::Matrix<Scalar, N, 1>;
  using Setup = ThrusterSetup<Scalar, N, K_>;
  using Command = VecN;
  using Status = ThrusterStatus<Scalar, N>;
  using Gate = EventTriggerGate<Scalar, N, Rules>;
  static constexpr TriggerRuleSet kTriggerRules = Rules;

  /// setup assumed validated (its allocator ok()).
  ThrusterOutput(const ControllerParams<Scalar>& params, const Setup& setup, bool event_triggered)
      : alloc_(setup.allocator()),
        count_(setup.count),
        actuated_(setup.actuated),
        method_(setup.allocation),
        mode_(setup.trigger),
        event_triggered_(event_triggered),
        thruster_gate_(makeGate<Scalar, N, Rules>(params.trigger, event_triggered,
                                                  VecN::Constant(setup.sigma),
                                                  VecN::Constant(setup.xi), Scalar(0))),
        dof_gate_(makeDofGate<Scalar, Rules>(params, event_triggered)) {
    reset();
  }

  /// The next send() is a first sample: every thruster receives a command.
  void reset() {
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

  /// Thruster i (0..count-1) gives `fraction` of its commanded thrust from now on (0: dead).
  /// Returns whether the thrusters in service still produce every actuated DoF.
  bool setThrusterHealth(int i, Scalar fraction) {
    if (i < 0 || i >= count_) return alloc_.fullRank();
    const bool full = alloc_.setHealth(i, fraction);
    failed_[static_cast<std::size_t>(i)] = alloc_.health()(i) == Scalar(0);
    return full;
  }
  /// Thruster i (0..count-1) holds `thrust` [N] whatever it is sent (Allocator::setStuck):
  /// it is sent no further command, and the others are allocated what remains of the
  /// request after its force. Returns whether they produce every actuated DoF.
  bool setThrusterStuck(int i, Scalar thrust) {
    if (i < 0 || i >= count_) return alloc_.fullRank();
    const bool full = alloc_.setStuck(i, thrust);
    failed_[static_cast<std::size_t>(i)] = alloc_.health()(i) == Scalar(0);
    return full;
  }
  /// Thruster i is dead (or stuck) as far as this output was told (never sent a command).
  bool failed(int i) const { return failed_[static_cast<std::size_t>(i)]; }

  /// A rejected sample: no thruster receives a command.
  void hold() { status_.sent.fill(false); }

  const Vec6& send(Scalar t, const Vec6& tau_computed, std::array<bool, 6>& triggered) {
    status_.sent.fill(false);
    const AllocationResult<Scalar, N> a = alloc_.allocate(tau_computed, method_);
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
    } else if (mode_ == ThrusterTrigger::kPerThruster) {
      next = thruster_gate_.update(t, a.u);
      status_.sent = thruster_gate_.status().triggered;
    } else {
      // A passive DoF's force is not produced: it does not trigger either.
      const Vec6& tau_held = dof_gate_.update(t, tau_computed.cwiseProduct(alloc_.actuated()));
      bool any = false;
      for (bool b : dof_gate_.status().triggered) any = any || b;
      if (any || first_) {
        next = alloc_.allocate(tau_held, method_).u;
        for (int i = 0; i < N; ++i)
          status_.sent[static_cast<std::size_t>(i)] = first_ || next(i) != status_.u_sent(i);
      }
    }
    for (int i = count_; i < N; ++i) status_.sent[static_cast<std::size_t>(i)] = false;
    for (int i = 0; i < count_; ++i)
      if (failed_[static_cast<std::size_t>(i)]) {
        status_.sent[static_cast<std::size_t>(i)] = false;
        next(i) = Scalar(0);
      }
    for (int i = 0; i < N; ++i)
      if (status_.sent[static_cast<std::size_t>(i)])
        ++status_.commands[static_cast<std::size_t>(i)];
    status_.u_sent = next;
    const Vec6 tau_sent = alloc_.force(next);  // B u with the health, stuck thrusters' force
    for (int j = 0; j < 6; ++j)
      triggered[static_cast<std::size_t>(j)] = first_ || tau_sent(j) != status_.tau_sent(j);
    status_.tau_sent = tau_sent;
    first_ = false;
    return status_.tau_sent;
  }

  const Command& command() const { return status_.u_sent; }
  const Status& status() const { return status_; }
  const Allocator<Scalar, N>& allocator() const { return alloc_; }
  ThrusterTrigger mode() const { return mode_; }
  bool eventTriggered() const { return event_triggered_; }
  /// Thrusters present (the first count of N).
  int count() const { return count_; }
  bool allActuated() const { return actuated_.all(); }
  bool actuated(int j) const { return actuated_[j]; }

 private:
  static Scalar abs(Scalar x) { return x < Scalar(0) ? -x : x; }

  Allocator<Scalar, N> alloc_;
  int count_;
  ActuatedDofs actuated_;
  SaturationMethod method_;
  ThrusterTrigger mode_;
  bool event_triggered_;
  Gate thruster_gate_;
  EventTriggerGate<Scalar, 6, Rules> dof_gate_;
  Status status_{};
  std::array<bool, N> failed_{};
  bool first_ = true;
};

}  // namespace uuvtrack
