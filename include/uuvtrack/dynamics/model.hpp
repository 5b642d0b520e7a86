#pragma once
/// \file
/// The 6-DoF UUV model of eq. (5)-(6) of Ju et al. 2025, as restored in docs/equations.md:
///   M nu_dot + C(nu) nu + D(nu) nu + g(eta) = A(tau) + tau_d.
#include <cmath>

#include "uuvtrack/core/types.hpp"
#include "uuvtrack/dynamics/vehicle_params.hpp"
#include "uuvtrack/kinematics/euler_zyx.hpp"

namespace uuvtrack {

/// Rigid body with added mass, quadratic + linear damping, restoring moments and the
/// propeller reaction torque. Fixed size, no heap: M is built and inverted once in the
/// constructor (in closed form; M is constant), so solveM() is one 6x6 product. All
/// members are const, so one Model can be shared by plant and controller (or two Models built from
/// different parameters for robustness studies).
template <class Scalar_>
class Model {
 public:
  using Scalar = Scalar_;
  using Params = VehicleParams<Scalar>;
  using Vec6 = Vector6<Scalar>;
  using Mat6 = Matrix6<Scalar>;

  /// The parameters are assumed valid (see validate(const VehicleParams&)).
  explicit Model(const Params& params)
      : p_(params), M_(buildMassMatrix(params)), Minv_(invertMassMatrix(M_)) {}

  const Params& params() const { return p_; }

  /// Inertia matrix M incl. added mass, eq. (6): diag(m0, m0, m0, Ixx, Iyy, Izz) with
  /// M[u,q] = M[q,u] = m0 zG and M[v,p] = M[p,v] = -m0 zG (Fossen) or +m0 zG (printed).
  const Mat6& M() const { return M_; }

  /// M^-1, formed once in the constructor in closed form (two 2x2 blocks and a diagonal).
  const Mat6& Minv() const { return Minv_; }

  /// Coriolis and centripetal vector C(nu) nu, eq. (6).
  Vec6 coriolis(const Vec6& nu) const {
    const Scalar u = nu(0), v = nu(1), w = nu(2), p = nu(3), q = nu(4), r = nu(5);
    const Scalar m = p_.m0, mz = p_.m0 * p_.zG, k = p_.coriolis_factor;
    Vec6 c;
    c(0) = mz * r * p + k * m * (w * q - v * r);
    c(1) = mz * r * q + k * m * (u * r - w * p);
    c(2) = -mz * (p * p + q * q) + k * m * (v * p - u * q);
    c(3) = mz * (-u * r + p * w) + (p_.Ir - p_.Iq) * q * r;
    c(4) = mz * (-r * v + q * w) + (p_.Ip - p_.Ir) * r * p;
    c(5) = (p_.Iq - p_.Ip) * p * q;
    return c;
  }

  /// Damping vector D(nu) nu, eq. (6): (dt1 |x| + dt2) x per translational axis and
  /// (d1 |x| + d2) x per rotational axis.
  Vec6 damping(const Vec6& nu) const {
    using std::abs;
    Vec6 d;
    for (int i = 0; i < 3; ++i) d(i) = (p_.dt1 * abs(nu(i)) + p_.dt2) * nu(i);
    for (int i = 3; i < 6; ++i) d(i) = (p_.d1 * abs(nu(i)) + p_.d2) * nu(i);
    return d;
  }

  /// Restoring vector g(eta), eq. (6): neutrally buoyant, CB at the CO, CG at (0, 0, zG),
  /// from the precomputed sines and cosines of the attitude (psi unused).
  Vec6 restoring(const EulerTrig<Scalar>& c) const {
    const Scalar wz = p_.zG * p_.m0 * p_.g;
    Vec6 g = Vec6::Zero();
    g(3) = wz * c.cth * c.sphi;
    g(4) = wz * c.sth;
    return g;
  }

  /// Restoring vector g(eta), eq. (6): neutrally buoyant, CB at the CO, CG at (0, 0, zG).
  Vec6 restoring(const Vec6& eta) const {
    using std::cos;
    using std::sin;
    const Scalar wz = p_.zG * p_.m0 * p_.g;
    Vec6 g = Vec6::Zero();
    g(3) = wz * cos(eta(4)) * sin(eta(3));
    g(4) = wz * sin(eta(4));
    return g;
  }

  /// b(eta, nu) = C(nu) nu + D(nu) nu + g(eta), eq. (5).
  Vec6 bias(const Vec6& eta, const Vec6& nu) const {
    return coriolis(nu) + damping(nu) + restoring(eta);
  }

  /// b(eta, nu) of eq. (5) with g(eta) from the precomputed sines and cosines of eta.
  Vec6 bias(const EulerTrig<Scalar>& c, const Vec6& nu) const {
    return coriolis(nu) + damping(nu) + restoring(c);
  }

  /// Generalised force A(tau) produced by the commanded thrust, incl. reaction torque.
  Vec6 actuation(const Vec6& tau) const {
    Vec6 f = tau;
    switch (p_.reaction_torque) {
      case ReactionTorque::kPaperFactor:
        f(3) = (Scalar(1) + p_.torqueRatio()) * tau(3);
        break;
      case ReactionTorque::kMainPropeller:
        f(3) = tau(3) + p_.torqueRatio() * tau(0);
        break;
      case ReactionTorque::kNone:
        break;
    }
    return f;
  }

  /// The thrust tau with actuation(tau) = f (A is invertible for every option).
  Vec6 actuationInverse(const Vec6& f) const {
    Vec6 tau = f;
    switch (p_.reaction_torque) {
      case ReactionTorque::kPaperFactor:
        tau(3) = f(3) / (Scalar(1) + p_.torqueRatio());
        break;
      case ReactionTorque::kMainPropeller:
        tau(3) = f(3) - p_.torqueRatio() * f(0);
        break;
      case ReactionTorque::kNone:
        break;
    }
    return tau;
  }

  /// M^-1 x: one 6x6 product with the inverse formed in the constructor.
  Vec6 solveM(const Vec6& x) const { return Minv_ * x; }

  /// nu_dot = M^-1 (A(tau) + tau_d - C(nu) nu - D(nu) nu - g(eta)), eq. (5)-(6).
  Vec6 accelerations(const Vec6& eta, const Vec6& nu, const Vec6& tau, const Vec6& tau_d) const {
    return solveM(actuation(tau) + tau_d - bias(eta, nu));
  }

  /// accelerations() with g(eta) from the precomputed sines and cosines of eta (the caller
  /// shares them with J(eta), e.g. a plant right-hand side).
  Vec6 accelerations(const EulerTrig<Scalar>& c, const Vec6& nu, const Vec6& tau,
                     const Vec6& tau_d) const {
    return solveM(actuation(tau) + tau_d - bias(c, nu));
  }

 private:
  static Mat6 buildMassMatrix(const Params& p) {
    Mat6 M = Mat6::Zero();
    M.diagonal() << p.m0, p.m0, p.m0, p.Ixx, p.Iyy, p.Izz;
    const Scalar mz = p.m0 * p.zG;
    M(0, 4) = M(4, 0) = mz;
    const Scalar s = (p.sway_roll_coupling == SwayRollCoupling::kFossen) ? -mz : mz;
    M(1, 3) = M(3, 1) = s;
    return M;
  }

  /// M^-1 in closed form. M (buildMassMatrix) couples only (u, q) and (v, p): two symmetric
  /// 2x2 blocks plus the diagonal entries of w and r, each block positive definite for valid
  /// parameters (validate() checks m0 Ixx > (m0 zG)^2 and m0 Iyy > (m0 zG)^2). No
  /// factorisation code is needed, which keeps the firmware image small.
  static Mat6 invertMassMatrix(const Mat6& M) {
    Mat6 X = Mat6::Zero();
    const int pairs[2][2] = {{0, 4}, {1, 3}};
    for (const auto& ij : pairs) {
      const int i = ij[0], j = ij[1];
      const Scalar det = M(i, i) * M(j, j) - M(i, j) * M(i, j);
      X(i, i) = M(j, j) / det;
      X(j, j) = M(i, i) / det;
      X(i, j) = X(j, i) = -M(i, j) / det;
    }
    X(2, 2) = Scalar(1) / M(2, 2);
    X(5, 5) = Scalar(1) / M(5, 5);
    return X;
  }

  Params p_;
  Mat6 M_;
  Mat6 Minv_;
};

}  // namespace uuvtrack
