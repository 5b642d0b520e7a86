#pragma once
/// \file
/// What the speed loop's generalised-force demand becomes at the actuators, and what its
/// anti-windup is told about it. Two forms with the same interface
///
///     void apply(const Vec6& demand, Vec6& achieved, std::array<bool, 6>& saturated);
///
///  - ClipActuation: six independent channels, each clipped to +-tau_max (the paper's
///    model of the actuators, eq. (33)-(38), and today's default);
///  - AllocatedActuation<Scalar, N>: N thrusters behind an Allocator (allocation/); the
///    achieved force is B u of the allocated, limited thrusts, and a channel counts as
///    saturated when the achieved force falls short of the demand in it (the speed loop's
///    conditional anti-windup then holds that channel's integral, docs/equations.md G-9).
/// Fixed size, no heap.
#include <array>
#include <cmath>

#include "uuvtrack/allocation/allocator.hpp"
#include "uuvtrack/control/control_common.hpp"
#include "uuvtrack/core/types.hpp"

namespace uuvtrack {

/// Six independent channels clipped to +-tau_max; saturated_j when |demand_j| >= tau_max.
template <class Scalar_>
class ClipActuation {
 public:
  using Scalar = Scalar_;
  using Vec6 = Vector6<Scalar>;

  /// tau_max > 0 [N, N m].
  explicit ClipActuation(Scalar tau_max) : tau_max_(tau_max) {}

  void apply(const Vec6& demand, Vec6& achieved, std::array<bool, 6>& saturated) const {
    clipThrust(demand, tau_max_, achieved, saturated);
  }
  Scalar tauMax() const { return tau_max_; }

 private:
  Scalar tau_max_;
};

/// The demand clipped to +-tau_max per channel (the controller's own bound, as for
/// ClipActuation), then allocated to N thrusters; achieved = B u. Channel j is saturated
/// when the clip acted on it or, when a thruster limit acted, when |achieved_j| is short of
/// |demand_j| by more than a relative kShortfall (scaling or redistribution took force from
/// it) or its sign flipped; a passive DoF (not actuated by the allocator) never counts as
/// saturated. The allocation (u, scale) of the latest apply() is kept for the caller.
template <class Scalar_, int N_>
class AllocatedActuation {
 public:
  using Scalar = Scalar_;
  static constexpr int N = N_;
  using Vec6 = Vector6<Scalar>;
  using Alloc = Allocator<Scalar, N>;
  using Result = AllocationResult<Scalar, N>;

  /// Relative shortfall of |achieved_j| below |demand_j| counted as saturation [-].
  static constexpr Scalar kShortfall = Scalar(1e-6);

  /// allocator assumed ok(); tau_max > 0 [N, N m]; method: how limits are met.
  AllocatedActuation(const Alloc& allocator, Scalar tau_max,
                     SaturationMethod method = SaturationMethod::kScale)
      : alloc_(allocator), tau_max_(tau_max), method_(method) {
    last_.u.setZero();
    last_.achieved.setZero();
  }

  void apply(const Vec6& demand, Vec6& achieved, std::array<bool, 6>& saturated) {
    using std::abs;
    Vec6 clipped;
    std::array<bool, 6> clip{};
    clipThrust(demand, tau_max_, clipped, clip);
    last_ = alloc_.allocate(clipped, method_);
    achieved = last_.achieved;
    // A passive DoF is not produced at all (allocator.hpp): neither clipped nor short.
    if (!last_.saturated) {  // B u = the clipped demand to rounding: only the clip
      for (int j = 0; j < 6; ++j) {
        const auto k = static_cast<std::size_t>(j);
        saturated[k] = clip[k] && alloc_.actuated()(j) != Scalar(0);
      }
      return;
    }
    for (int j = 0; j < 6; ++j) {
      const auto k = static_cast<std::size_t>(j);
      const Scalar d = clipped(j), a = achieved(j);
      const bool short_of = abs(a) < abs(d) * (Scalar(1) - kShortfall) || a * d < Scalar(0);
      saturated[k] = alloc_.actuated()(j) != Scalar(0) && (clip[k] || short_of);
    }
  }

  /// Thruster i gives `fraction` of its commanded thrust (Allocator::setHealth); returns
  /// whether the thrusters in service still produce every actuated DoF.
  bool setThrusterHealth(int i, Scalar fraction) { return alloc_.setHealth(i, fraction); }
  /// Thruster i holds `thrust` [N] (Allocator::setStuck); returns whether the rest produce
  /// every actuated DoF.
  bool setThrusterStuck(int i, Scalar thrust) { return alloc_.setStuck(i, thrust); }

  const Alloc& allocator() const { return alloc_; }
  /// The allocation of the latest apply(): thrusts u, achieved B u, scale, flags.
  const Result& last() const { return last_; }
  Scalar tauMax() const { return tau_max_; }
  SaturationMethod method() const { return method_; }

 private:
  Alloc alloc_;
  Scalar tau_max_;
  SaturationMethod method_;
  Result last_;
};

}  // namespace uuvtrack
