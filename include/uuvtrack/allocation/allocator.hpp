#pragma once
/// \file
/// Thrust allocation tau -> u for N thrusters with configuration matrix B (6 x N) on the
/// actuated degrees of freedom (all six, or a subset whose rows of B have full rank):
/// the weighted pseudo-inverse u = W^-1 B_a^T (B_a W^-1 B_a^T)^-1 tau_a, with B_a the rows
/// of the actuated DoFs, the minimiser of u^T W u subject to B_a u = tau_a (Fossen 2011,
/// ch. 11, the generalised-inverse solution of the
/// unconstrained allocation problem; Johansen and Fossen, "Control allocation - A survey",
/// Automatica 49(5), 2013, the explicit least-squares solution), precomputed once; and two
/// documented ways of meeting the per-thruster limits -reverse_i <= u_i <= forward_i when
/// the pseudo-inverse solution breaks them:
///
///  - kScale, direction-preserving scaling of the unconstrained solution:
///    u = s u_pinv, s = min(1, min_i limit_i / |u_pinv,i|), limit_i the forward or the reverse
///    limit by the sign of u_pinv,i. B u = s tau is parallel to tau: the direction is kept,
///    the magnitude shortened. This is the simple form; Durham's direct allocation (in the
///    survey) finds the largest attainable force along tau, which can be larger.
///  - kRedistribute, the redistributed pseudo-inverse (in the survey): the thrusters that
///    exceed a limit are fixed at it, the rest of tau is allocated with the free thrusters,
///    and this repeats until nothing exceeds a limit or nothing is free (at most N rounds).
///    With fewer than six effective free thrusters B_f W^-1 B_f^T is singular, so every
///    re-allocation is regularised by lambda = 1e-9 trace / 6 (damped least squares); a last
///    clamp keeps every u_i within its limits. Redistribution does not preserve the
///    direction. Its result is accepted only if its residual |tau - B u| is not larger than
///    that of scaling, otherwise the scaled solution is returned: it never achieves less of
///    tau than kScale, measured by that residual.
///
/// A passive DoF's demand is ignored: the thrusters do not try to produce it, and whatever
/// B u gives in it (a parasitic force) is left to the vehicle. In code the passive rows of
/// B are zeroed and B_a W^-1 B_a^T is padded with its mean diagonal on the passive ones, so
/// every size stays fixed. Every result includes the achieved generalised force B u (all
/// six rows). Fixed size; no heap.
///
/// Thruster health (setHealth, a thruster fault the controller is told of): thruster i
/// giving a fraction h_i in [0, 1] of the thrust it is commanded has the effective column
/// h_i b_i in B (its command limits unchanged, so its thrust limits are scaled by h_i), and
/// the pseudo-inverse is formed again with that B: a dead thruster (h_i = 0) has a zero column
/// and a zero row in P, so it is given no thrust and the request is redistributed over the
/// thrusters that remain (the minimiser of u^T W u over them; with kScale the direction of
/// tau is kept where the remaining limits allow). When the remaining thrusters cannot
/// produce every actuated DoF (conditioning() below kMinAllocationConditioning), fullRank()
/// is false and P is the damped least-squares inverse (lambda = kDegradedDamping trace / 6):
/// the DoFs they reach are produced, the others are not.
///
/// A stuck thruster (setStuck, a thruster that holds a thrust it is no longer commanded,
/// with that thrust known, e.g. from its ESC's telemetry) is taken out as a dead one, and
/// its thrust b_i u_stuck becomes a feed-forward: allocate() distributes tau - B u_stuck
/// over the thrusters that remain and force() and `achieved` include B u_stuck. With kScale
/// the scaling keeps the direction of that remainder.
#include <array>
#include <cmath>

#include "uuvtrack/core/describe.hpp"
#include "uuvtrack/core/linalg.hpp"
#include "uuvtrack/core/types.hpp"

namespace uuvtrack {

/// Relative size of the smallest singular value of the actuated rows of B against the
/// largest below which a layout is refused as ill-conditioned (1e-6: a layout that acts on
/// a DoF only through rounding error, e.g. thrusters at one point, is below it by orders
/// of magnitude; every real vehicle above it by orders of magnitude). Also the level below
/// which the thrusters in service after a fault count as not producing every actuated DoF.
template <class Scalar>
inline constexpr Scalar kMinAllocationConditioning = Scalar(1e-6);

/// How limits are met (see the file comment).
enum class SaturationMethod : unsigned char {
  kNone = 0,          ///< pseudo-inverse only; u may exceed the limits
  kScale = 1,         ///< direction-preserving scaling
  kRedistribute = 2,  ///< redistributed pseudo-inverse, scaling as fallback
};

/// Scenario-file names of SaturationMethod.
inline constexpr EnumTable<SaturationMethod, 3> kSaturationMethodNames = {{
    {SaturationMethod::kNone, "none", paramDoc("pseudo-inverse only (limits may be exceeded)")},
    {SaturationMethod::kScale, "scale", paramDoc("direction-preserving scaling")},
    {SaturationMethod::kRedistribute, "redistribute",
     paramDoc("redistributed pseudo-inverse, scaling as fallback")},
}};

/// What allocate() returns.
template <class Scalar, int N>
struct AllocationResult {
  Eigen::Matrix<Scalar, N, 1> u;  ///< thrusts [N]
  Vector6<Scalar> achieved;       ///< B u
  Scalar scale = Scalar(1);       ///< kScale factor s (1 when nothing saturates)
  bool saturated = false;         ///< the pseudo-inverse solution broke a limit
  int rounds = 0;                 ///< kRedistribute rounds used (0 otherwise)
  bool redistributed = false;     ///< the redistributed solution was returned
};

/// Allocator for N thrusters. Construct with B, positive weights, positive forward and
/// reverse limits and the actuated DoFs (default: all six); ok() is false when
/// B_a W^-1 B_a^T is not invertible (the actuated rows of B are rank deficient), and
/// conditioning() says how far from singular it is.
template <class Scalar_, int N_>
class Allocator {
 public:
  using Scalar = Scalar_;
  static constexpr int N = N_;
  using VecN = Eigen::Matrix<Scalar, N, 1>;
  using MatB = Eigen::Matrix<Scalar, 6, N>;
  using MatP = Eigen::Matrix<Scalar, N, 6>;
  using Vec6 = Vector6<Scalar>;
  using Mat6 = Matrix6<Scalar>;
  using Result = AllocationResult<Scalar, N>;

  Allocator(const MatB& B, const VecN& weights, const VecN& forward_limit,
            const VecN& reverse_limit,
            const std::array<bool, 6>& actuated = {true, true, true, true, true, true})
      : B_(B),
        winv_(weights.cwiseInverse()),
        fwd_(forward_limit),
        rev_(reverse_limit),
        health_(VecN::Ones()) {
    for (int j = 0; j < 6; ++j)
      sel_(j) = actuated[static_cast<std::size_t>(j)] ? Scalar(1) : Scalar(0);
    ok_ = weightedPinv(Scalar(0), winv_, P_, &conditioning_);
    full_rank_ = ok_;
  }

  /// Relative damping of the pseudo-inverse when the thrusters in service do not produce
  /// every actuated DoF (file comment) [-].
  static constexpr Scalar kDegradedDamping = Scalar(1e-4);

  /// B_a W^-1 B_a^T of the thrusters as built is invertible (the layout is usable).
  bool ok() const { return ok_; }

  /// Thruster i now gives `fraction` (clamped to [0, 1]; 0: dead, 1: healthy) of the thrust
  /// it is commanded: its column of B is scaled by it and the pseudo-inverse formed again
  /// (file comment). Returns fullRank(). i outside 0..N-1 changes nothing. Fixed size, no
  /// heap; one 6 x 6 inverse.
  bool setHealth(int i, Scalar fraction) {
    if (i < 0 || i >= N) return full_rank_;
    if (!(fraction > Scalar(0))) fraction = Scalar(0);  // NaN too
    if (fraction > Scalar(1)) fraction = Scalar(1);
    health_(i) = fraction;
    setStuckThrust(i, Scalar(0));
    full_rank_ = weightedPinv(Scalar(0), winv_, P_, &conditioning_) &&
                 conditioning_ >= kMinAllocationConditioning<Scalar>;
    if (!full_rank_) {
      Scalar unused;
      weightedPinv(kDegradedDamping, winv_, P_, &unused);
    }
    return full_rank_;
  }
  /// Thruster i holds `thrust` [N] whatever it is commanded (file comment): out of the
  /// allocation as a dead thruster, its force a feed-forward. Returns fullRank(). i outside
  /// 0..N-1, or a non-finite thrust, changes nothing.
  bool setStuck(int i, Scalar thrust) {
    using std::isfinite;
    if (i < 0 || i >= N || !isfinite(thrust)) return full_rank_;
    setHealth(i, Scalar(0));
    setStuckThrust(i, thrust);
    return full_rank_;
  }
  /// The thrust each stuck thruster holds (0 for the others) [N].
  const VecN& stuckThrust() const { return stuck_; }
  /// Every thruster back to full health (the allocator as built).
  void resetHealth() {
    for (int i = 0; i < N; ++i) setHealth(i, Scalar(1));
  }
  /// The fraction of its commanded thrust each thruster gives (1: healthy, 0: dead).
  const VecN& health() const { return health_; }
  /// The thrusters in service produce every actuated DoF (false only after setHealth()).
  bool fullRank() const { return full_rank_; }
  /// The effective B with health: column i scaled by health()(i).
  MatB effectiveB() const { return B_ * health_.asDiagonal(); }
  /// The force the thrusts u give with the thrusters' health, B diag(health) u, plus the
  /// stuck thrusters' B u_stuck [N, N m].
  Vec6 force(const VecN& u) const {
    Vec6 f = B_ * health_.cwiseProduct(u);
    if (stuck_any_) withStuck(f);
    return f;
  }
  /// 1 / (|A|_F |A^-1|_F) of A = B_a W^-1 B_a^T: at most the ratio of its smallest to its
  /// largest eigenvalue and at least a sixth of it (0 when A is singular). Its square root
  /// estimates the ratio of the smallest to the largest singular value of W^-1/2 B_a.
  Scalar conditioning() const { return conditioning_; }
  /// 1 on the actuated DoFs, 0 on the passive ones.
  const Vec6& actuated() const { return sel_; }
  /// B of the thrusters as built (health 1; effectiveB() and force() apply health()).
  const MatB& B() const { return B_; }
  /// The weighted pseudo-inverse W^-1 B^T (B W^-1 B^T)^-1, formed once.
  const MatP& pinv() const { return P_; }
  const VecN& forwardLimit() const { return fwd_; }
  const VecN& reverseLimit() const { return rev_; }

  /// The largest s in (0, 1] with s u within the limits (1 when u already is).
  Scalar scaleFactor(const VecN& u) const {
    using std::abs;
    Scalar s(1);
    for (int i = 0; i < N; ++i) {
      const Scalar lim = u(i) >= Scalar(0) ? fwd_(i) : rev_(i);
      const Scalar a = abs(u(i));
      if (a > lim) {
        const Scalar si = lim / a;
        if (si < s) s = si;
      }
    }
    return s;
  }

  /// u clamped to [-reverse_i, forward_i] per thruster.
  VecN clamp(const VecN& u) const {
    VecN c = u;
    for (int i = 0; i < N; ++i) {
      if (c(i) > fwd_(i)) c(i) = fwd_(i);
      if (c(i) < -rev_(i)) c(i) = -rev_(i);
    }
    return c;
  }

  bool withinLimits(const VecN& u) const {
    for (int i = 0; i < N; ++i)
      if (u(i) > fwd_(i) || u(i) < -rev_(i)) return false;
    return true;
  }

  /// tau -> u with kScale, or with kNone when scale is false: allocate() without the
  /// redistribution code (firmware that fixes the method at compile time links only this).
  Result allocateScaled(const Vec6& tau, bool scale = true) const {
    Result r;
    VecN u0 = P_ * tau;
    if (stuck_any_) withoutStuck(u0);
    r.saturated = !withinLimits(u0);
    if (!r.saturated || !scale) {
      r.u = u0;
      r.achieved = force(u0);
      return r;
    }
    r.scale = scaleFactor(u0);
    // s u0 can exceed a limit by one rounding; the clamp removes only that.
    const VecN u_scaled = clamp(r.scale * u0);
    r.u = u_scaled;
    r.achieved = force(u_scaled);
    return r;
  }

  /// tau -> u with the chosen method; see the file comment.
  Result allocate(const Vec6& tau, SaturationMethod method = SaturationMethod::kScale) const {
    Result r = allocateScaled(tau, method != SaturationMethod::kNone);
    if (!r.saturated || method != SaturationMethod::kRedistribute) return r;

    // Redistributed pseudo-inverse (force() below includes the stuck thrusters' force).
    VecN u0 = P_ * tau;  // as in allocateScaled()
    if (stuck_any_) withoutStuck(u0);
    std::array<bool, N> fixed{};
    VecN u = u0;
    int rounds = 0;
    for (; rounds < N; ++rounds) {
      bool any = false;
      for (int i = 0; i < N; ++i) {
        if (fixed[static_cast<std::size_t>(i)]) continue;
        if (u(i) > fwd_(i)) {
          u(i) = fwd_(i);
          fixed[static_cast<std::size_t>(i)] = true;
          any = true;
        } else if (u(i) < -rev_(i)) {
          u(i) = -rev_(i);
          fixed[static_cast<std::size_t>(i)] = true;
          any = true;
        }
      }
      if (!any) break;
      // Free thrusters: weight inverse masked to zero on the fixed ones.
      VecN winv_free = winv_;
      VecN u_fixed = VecN::Zero();
      int free_count = 0;
      for (int i = 0; i < N; ++i) {
        if (fixed[static_cast<std::size_t>(i)]) {
          winv_free(i) = Scalar(0);
          u_fixed(i) = u(i);
        } else {
          ++free_count;
        }
      }
      if (free_count == 0) break;
      MatP Pf;
      if (!weightedPinv(Scalar(1e-9), winv_free, Pf, nullptr)) break;
      const VecN u_free = Pf * (tau - force(u_fixed));  // zero on the fixed thrusters
      u = u_fixed + u_free;
    }
    const VecN u_red = clamp(u);
    const Vec6 achieved_red = force(u_red);
    r.rounds = rounds + 1;
    const Vec6 miss_red = (tau - achieved_red).cwiseProduct(sel_);
    const Vec6 miss_scaled = (tau - r.achieved).cwiseProduct(sel_);
    if (miss_red.norm() <= miss_scaled.norm()) {
      r.u = u_red;
      r.achieved = achieved_red;
      r.redistributed = true;
    }
    return r;
  }

 private:
  void setStuckThrust(int i, Scalar thrust) {
    stuck_(i) = thrust;
    stuck_any_ = !stuck_.isZero(Scalar(0));
  }
  // The stuck thrusters' share, out of line: only a vehicle with a stuck thruster runs it,
  // and its temporaries stay off the step's stack frame (firmware stack budget).
  /// f += B u_stuck.
  UUVTRACK_NOINLINE void withStuck(Vec6& f) const { f += B_ * stuck_; }
  /// u0 = P tau becomes P (tau - B u_stuck).
  UUVTRACK_NOINLINE void withoutStuck(VecN& u0) const {
    const Vec6 stuck_force = B_ * stuck_;
    u0 -= P_ * stuck_force;
  }

  /// P = Winv B_a^T (B_a Winv B_a^T + lambda I)^-1, lambda = rel * trace / 6 (rel = 0:
  /// exact), the passive rows of B zeroed and their diagonal entries padded (file comment).
  /// Out of line: its temporaries stay off the callers' stack frames (firmware stack budget).
  UUVTRACK_NOINLINE bool weightedPinv(Scalar rel, const VecN& winv, MatP& P,
                                      Scalar* conditioning) const {
    // W^-1 H B_a^T, N x 6 (H the health, B_a = S B H): the passive columns zero.
    const MatP BtW = winv.cwiseProduct(health_).asDiagonal() * B_.transpose() * sel_.asDiagonal();
    // lazyProduct: coefficient-based products. 6 + 6 + 8 reaches Eigen's GEMM threshold, and
    // the GEMM path links malloc (its blocking may fall back to the heap), even at fixed size.
    // B H W^-1 H B^T S; the passive rows zeroed below. H W^-1 H B^T S is formed in P, the
    // output, which is overwritten at the end (one N x 6 less on the stack).
    P = health_.asDiagonal() * BtW;
    Mat6 A = B_.lazyProduct(P);
    const Scalar k = sel_.sum();
    Scalar trace(0);
    for (int j = 0; j < 6; ++j)
      if (sel_(j) != Scalar(0)) trace += A(j, j);
    const Scalar pad = k > Scalar(0) ? trace / k : Scalar(1);
    for (int j = 0; j < 6; ++j)
      if (sel_(j) == Scalar(0)) {
        A.row(j).setZero();
        A(j, j) = pad;
      }
    if (rel > Scalar(0)) A.diagonal().array() += rel * (A.trace() / Scalar(6) + Scalar(1e-30));
    Mat6 Ainv;
    if (conditioning) *conditioning = Scalar(0);
    if (!spdInverse<Scalar, 6>(A, Ainv)) return false;
    if (conditioning) *conditioning = Scalar(1) / (A.norm() * Ainv.norm());
    P = BtW.lazyProduct(Ainv);
    return true;
  }

  MatB B_;
  VecN winv_, fwd_, rev_, health_;
  VecN stuck_ = VecN::Zero();  ///< thrust held by each stuck thruster [N]
  Vec6 sel_;
  MatP P_;
  Scalar conditioning_ = Scalar(0);
  bool ok_ = false;
  bool full_rank_ = false;
  bool stuck_any_ = false;  ///< some thruster is stuck at a non-zero thrust
};

}  // namespace uuvtrack
