#pragma once
/// \file
/// The general 6-DoF model of Fossen 2011 (ch. 3, 4, 6, 7), in body axes about the CO:
///   (M_RB + M_A) nu_dot + C_RB(nu) nu + C_A(nu) nu + D(nu) nu + g(eta) = tau + tau_d,
/// with D(nu) = D_lin + diag(D_quad) |nu|. No current (nu is the velocity relative to the
/// water). docs/equations.md, G-1 to G-6, gives the equations and where this code departs.
#include <cmath>

#include "uuvtrack/core/linalg.hpp"
#include "uuvtrack/core/math.hpp"
#include "uuvtrack/core/types.hpp"
#include "uuvtrack/dynamics/general_params.hpp"
#include "uuvtrack/kinematics/euler_zyx.hpp"

namespace uuvtrack {

/// Fixed size, no heap. M = M_RB + M_A, M^-1 (Cholesky, column by column), D_lin and the
/// blocks of M are formed once in the constructor; every member is const afterwards. The
/// interface matches Model (accelerations, bias, restoring, solveM, actuation) so that a
/// plant can hold either; here tau is the generalised force itself (actuation is the
/// identity: thrusters map to tau through allocation/thrusters.hpp).
template <class Scalar_>
class GeneralModel {
 public:
  using Scalar = Scalar_;
  using Params = GeneralVehicleParams<Scalar>;
  using Vec3 = Vector3<Scalar>;
  using Vec6 = Vector6<Scalar>;
  using Mat3 = Matrix3<Scalar>;
  using Mat6 = Matrix6<Scalar>;

  /// The parameters are assumed valid (validate(const GeneralVehicleParams&)); ok() says
  /// whether M could be inverted (false only for parameters validate() rejects).
  explicit GeneralModel(const Params& params) : p_(params) {
    MRB_ = rigidBodyMass(p_);
    const Mat6 MA = p_.added_mass.matrix();
    MA_ = Scalar(0.5) * (MA + MA.transpose());  // m2c symmetrises too
    M_ = MRB_ + MA_;
    ok_ = spdInverse<Scalar, 6>(M_, Minv_);
    if (!ok_) Minv_.setZero();
    Dlin_ = p_.linear_damping_coupling.matrix();
    Dlin_.diagonal() += p_.linear_damping;
    Ib_ = p_.inertia();
    rg_ = p_.rg();
    rb_ = p_.rb();
  }

  const Params& params() const { return p_; }
  bool ok() const { return ok_; }

  /// M_RB, Fossen 2011 eq. (3.44).
  const Mat6& MRB() const { return MRB_; }
  /// M_A (symmetrised), Fossen 2011 sec. 6.3.1.
  const Mat6& MA() const { return MA_; }
  /// M = M_RB + M_A.
  const Mat6& M() const { return M_; }
  /// M^-1, formed once in the constructor.
  const Mat6& Minv() const { return Minv_; }
  /// Linear damping matrix D_lin = diag(linear_damping) + linear_damping_coupling.
  const Mat6& Dlin() const { return Dlin_; }

  /// Fossen's m2c of a symmetric A (Theorem 3.2, Fossen 2011 eq. (3.46)):
  /// [0, -S(A11 nu1 + A12 nu2); -S(A11 nu1 + A12 nu2), -S(A21 nu1 + A22 nu2)].
  static Mat6 m2c(const Mat6& A, const Vec6& nu) {
    const Vec3 nu1 = nu.template head<3>(), nu2 = nu.template tail<3>();
    const Vec3 a = A.template topLeftCorner<3, 3>() * nu1 + A.template topRightCorner<3, 3>() * nu2;
    const Vec3 b =
        A.template bottomLeftCorner<3, 3>() * nu1 + A.template bottomRightCorner<3, 3>() * nu2;
    Mat6 C = Mat6::Zero();
    C.template topRightCorner<3, 3>() = -Smtrx(a);
    C.template bottomLeftCorner<3, 3>() = -Smtrx(a);
    C.template bottomRightCorner<3, 3>() = -Smtrx(b);
    return C;
  }

  /// C_RB(nu): m2c(M_RB) or the linear-velocity-independent form (params().coriolis_form).
  Mat6 coriolisRigidBodyMatrix(const Vec6& nu) const {
    if (p_.coriolis_form == CoriolisForm::kM2c) return m2c(MRB_, nu);
    const Vec3 nu2 = nu.template tail<3>();
    const Mat3 S2 = Smtrx(nu2), Sg = Smtrx(rg_);
    Mat6 C;
    C.template topLeftCorner<3, 3>() = p_.m * S2;
    C.template topRightCorner<3, 3>() = -p_.m * S2 * Sg;
    C.template bottomLeftCorner<3, 3>() = p_.m * Sg * S2;
    C.template bottomRightCorner<3, 3>() = -Smtrx(Vec3(Ib_ * nu2));
    return C;
  }

  /// C_A(nu) = m2c(M_A).
  Mat6 coriolisAddedMassMatrix(const Vec6& nu) const { return m2c(MA_, nu); }

  /// C(nu) = C_RB(nu) + C_A(nu).
  Mat6 coriolisMatrix(const Vec6& nu) const {
    return coriolisRigidBodyMatrix(nu) + coriolisAddedMassMatrix(nu);
  }

  /// C(nu) nu without forming C: for m2c of M, [nu2 x a; nu1 x a + nu2 x b] with
  /// a = M11 nu1 + M12 nu2, b = M21 nu1 + M22 nu2 (the rigid-body form gives the same vector).
  Vec6 coriolis(const Vec6& nu) const {
    const Vec3 nu1 = nu.template head<3>(), nu2 = nu.template tail<3>();
    const Vec3 a =
        M_.template topLeftCorner<3, 3>() * nu1 + M_.template topRightCorner<3, 3>() * nu2;
    const Vec3 b =
        M_.template bottomLeftCorner<3, 3>() * nu1 + M_.template bottomRightCorner<3, 3>() * nu2;
    Vec6 c;
    const Mat3 S2 = Smtrx(nu2);  // S(x) y = x cross y, without Eigen's Geometry module
    c.template head<3>() = S2 * a;
    c.template tail<3>() = Smtrx(nu1) * a + S2 * b;
    return c;
  }

  /// D(nu) = D_lin + diag(D_quad |nu|), Fossen 2011 sec. 6.4 (linear plus quadratic drag).
  Mat6 dampingMatrix(const Vec6& nu) const {
    Mat6 D = Dlin_;
    D.diagonal() += p_.quadratic_damping.cwiseProduct(nu.cwiseAbs());
    return D;
  }

  /// D(nu) nu.
  Vec6 damping(const Vec6& nu) const {
    return Dlin_ * nu + p_.quadratic_damping.cwiseProduct(nu.cwiseAbs()).cwiseProduct(nu);
  }

  /// g(eta), Fossen 2011 eq. (4.6) (MSS gvect), from the sines and cosines of the attitude.
  Vec6 restoring(const EulerTrig<Scalar>& c) const {
    const Scalar W = p_.W, B = p_.B;
    const Scalar sth = c.sth, cth = c.cth, sphi = c.sphi, cphi = c.cphi;
    const Scalar gx = rg_(0) * W - rb_(0) * B;
    const Scalar gy = rg_(1) * W - rb_(1) * B;
    const Scalar gz = rg_(2) * W - rb_(2) * B;
    Vec6 g;
    g(0) = (W - B) * sth;
    g(1) = -(W - B) * cth * sphi;
    g(2) = -(W - B) * cth * cphi;
    g(3) = -gy * cth * cphi + gz * cth * sphi;
    g(4) = gz * sth + gx * cth * cphi;
    g(5) = -gx * cth * sphi - gy * sth;
    return g;
  }

  /// g(eta) from the pose (psi unused).
  Vec6 restoring(const Vec6& eta) const {
    using std::cos;
    using std::sin;
    return restoring(EulerTrig<Scalar>{cos(eta(3)), sin(eta(3)), cos(eta(4)), sin(eta(4)),
                                       Scalar(1), Scalar(0)});
  }

  /// b(eta, nu) = C(nu) nu + D(nu) nu + g(eta).
  Vec6 bias(const Vec6& eta, const Vec6& nu) const {
    return coriolis(nu) + damping(nu) + restoring(eta);
  }
  Vec6 bias(const EulerTrig<Scalar>& c, const Vec6& nu) const {
    return coriolis(nu) + damping(nu) + restoring(c);
  }

  /// The generalised force of a generalised-force command: the identity (no reaction torque;
  /// Model::actuation(tau) can be applied first to reproduce the paper's options).
  Vec6 actuation(const Vec6& tau) const { return tau; }
  Vec6 actuationInverse(const Vec6& f) const { return f; }

  /// M^-1 x.
  Vec6 solveM(const Vec6& x) const { return Minv_ * x; }

  /// nu_dot = M^-1 (tau + tau_d - C(nu) nu - D(nu) nu - g(eta)).
  Vec6 accelerations(const Vec6& eta, const Vec6& nu, const Vec6& tau, const Vec6& tau_d) const {
    return solveM(tau + tau_d - bias(eta, nu));
  }
  Vec6 accelerations(const EulerTrig<Scalar>& c, const Vec6& nu, const Vec6& tau,
                     const Vec6& tau_d) const {
    return solveM(tau + tau_d - bias(c, nu));
  }

 private:
  Params p_;
  Mat6 MRB_, MA_, M_, Minv_, Dlin_;
  Mat3 Ib_;
  Vec3 rg_, rb_;
  bool ok_ = false;
};

}  // namespace uuvtrack
