#pragma once
/// \file
/// ZYX Euler-angle kinematics, eq. (3)-(4) of Ju et al. 2025 with the minus signs of the
/// standard rotation restored (docs/equations.md, K-1): eta_dot = J(eta) nu,
/// J = blockdiag(Rzyx(phi, theta, psi), Tzyx(phi, theta)).
#include <cmath>

#include "uuvtrack/core/types.hpp"

namespace uuvtrack {

/// Outcome of an attitude-dependent computation.
enum class AttitudeStatus : unsigned char {
  kOk = 0,
  /// |cos(theta)| fell below the guard: Tzyx (and J) were evaluated at the guard value
  /// instead of returning numbers of order 1/cos(theta). The caller decides what to do.
  kNearGimbalLock = 1,
};

/// Default guard on |cos(theta)| for Tzyx/J: about 0.06 deg from +-90 deg pitch.
template <class Scalar>
inline constexpr Scalar kDefaultCosThetaMin = Scalar(1e-3);

/// Sines and cosines of the three ZYX Euler angles, computed once per attitude and shared by
/// Rzyx, Tzyx, TzyxInv, J, Jinv, etaDot and Model::restoring (3 sin/cos pairs instead of
/// one pair per angle and per function). Plain aggregate; build it with eulerTrig().
template <class Scalar>
struct EulerTrig {
  Scalar cphi;  ///< cos(phi), roll
  Scalar sphi;  ///< sin(phi)
  Scalar cth;   ///< cos(theta), pitch (not guarded: Tzyx applies its own guard)
  Scalar sth;   ///< sin(theta)
  Scalar cpsi;  ///< cos(psi), yaw
  Scalar spsi;  ///< sin(psi)
};

/// The EulerTrig of the angles phi, theta, psi [rad].
template <class Scalar>
inline EulerTrig<Scalar> eulerTrig(Scalar phi, Scalar theta, Scalar psi) {
  using std::cos;
  using std::sin;
  return EulerTrig<Scalar>{cos(phi), sin(phi), cos(theta), sin(theta), cos(psi), sin(psi)};
}

/// The EulerTrig of the attitude part of eta = [x y z phi theta psi]^T [m, rad].
template <class Scalar>
inline EulerTrig<Scalar> eulerTrig(const Vector6<Scalar>& eta) {
  return eulerTrig(eta(3), eta(4), eta(5));
}

/// Rotation from body to NED, R_nb = Rz(psi) Ry(theta) Rx(phi) (Fossen's Rzyx), from the
/// precomputed sines and cosines.
template <class Scalar>
inline Matrix3<Scalar> Rzyx(const EulerTrig<Scalar>& c) {
  const Scalar cphi = c.cphi, sphi = c.sphi, cth = c.cth, sth = c.sth, cpsi = c.cpsi, spsi = c.spsi;
  Matrix3<Scalar> R;
  R << cpsi * cth, -spsi * cphi + cpsi * sth * sphi, spsi * sphi + cpsi * cphi * sth,  //
      spsi * cth, cpsi * cphi + sphi * sth * spsi, -cpsi * sphi + sth * spsi * cphi,   //
      -sth, cth * sphi, cth * cphi;
  return R;
}

/// Rotation from body to NED, R_nb = Rz(psi) Ry(theta) Rx(phi) (Fossen's Rzyx).
template <class Scalar>
inline Matrix3<Scalar> Rzyx(Scalar phi, Scalar theta, Scalar psi) {
  return Rzyx(eulerTrig(phi, theta, psi));
}

/// Euler-angle rate matrix Tzyx from the precomputed sines and cosines (psi unused).
/// Same guard and return value as Tzyx(phi, theta, T, cos_theta_min).
template <class Scalar>
inline AttitudeStatus Tzyx(const EulerTrig<Scalar>& c, Matrix3<Scalar>& T,
                           Scalar cos_theta_min = kDefaultCosThetaMin<Scalar>) {
  using std::abs;
  const Scalar cphi = c.cphi, sphi = c.sphi, sth = c.sth;
  Scalar cth = c.cth;
  AttitudeStatus status = AttitudeStatus::kOk;
  if (!(abs(cth) >= cos_theta_min)) {  // also catches NaN
    cth = (cth < Scalar(0)) ? -cos_theta_min : cos_theta_min;
    status = AttitudeStatus::kNearGimbalLock;
  }
  const Scalar tth = sth / cth;
  T << Scalar(1), sphi * tth, cphi * tth,  //
      Scalar(0), cphi, -sphi,              //
      Scalar(0), sphi / cth, cphi / cth;
  return status;
}

/// Euler-angle rate matrix, [phi_dot theta_dot psi_dot]^T = Tzyx [p q r]^T (Fossen's Tzyx).
///
/// Singular at cos(theta) = 0. When |cos(theta)| < cos_theta_min the matrix is evaluated
/// with cos(theta) replaced by +-cos_theta_min (sign kept) and kNearGimbalLock is returned.
template <class Scalar>
inline AttitudeStatus Tzyx(Scalar phi, Scalar theta, Matrix3<Scalar>& T,
                           Scalar cos_theta_min = kDefaultCosThetaMin<Scalar>) {
  using std::cos;
  using std::sin;
  const EulerTrig<Scalar> c{cos(phi), sin(phi), cos(theta), sin(theta), Scalar(1), Scalar(0)};
  return Tzyx(c, T, cos_theta_min);
}

/// Inverse of Tzyx from the precomputed sines and cosines (psi unused).
template <class Scalar>
inline Matrix3<Scalar> TzyxInv(const EulerTrig<Scalar>& c) {
  Matrix3<Scalar> Ti;
  Ti << Scalar(1), Scalar(0), -c.sth,     //
      Scalar(0), c.cphi, c.cth * c.sphi,  //
      Scalar(0), -c.sphi, c.cth * c.cphi;
  return Ti;
}

/// Inverse of Tzyx: [p q r]^T = TzyxInv [phi_dot theta_dot psi_dot]^T. Defined for every
/// attitude (it has no division), singular as a matrix at cos(theta) = 0.
template <class Scalar>
inline Matrix3<Scalar> TzyxInv(Scalar phi, Scalar theta) {
  using std::cos;
  using std::sin;
  return TzyxInv(
      EulerTrig<Scalar>{cos(phi), sin(phi), cos(theta), sin(theta), Scalar(1), Scalar(0)});
}

/// J(eta) = blockdiag(Rzyx, Tzyx), eq. (3)-(4), from the precomputed sines and cosines.
/// Same guard as Tzyx.
template <class Scalar>
inline AttitudeStatus J(const EulerTrig<Scalar>& c, Matrix6<Scalar>& Jout,
                        Scalar cos_theta_min = kDefaultCosThetaMin<Scalar>) {
  Jout.setZero();
  Jout.template topLeftCorner<3, 3>() = Rzyx(c);
  Matrix3<Scalar> T;
  const AttitudeStatus status = Tzyx(c, T, cos_theta_min);
  Jout.template bottomRightCorner<3, 3>() = T;
  return status;
}

/// Kinematic Jacobian J(eta) = blockdiag(Rzyx, Tzyx), eq. (3)-(4). Same guard as Tzyx.
template <class Scalar>
inline AttitudeStatus J(const Vector6<Scalar>& eta, Matrix6<Scalar>& Jout,
                        Scalar cos_theta_min = kDefaultCosThetaMin<Scalar>) {
  return J(eulerTrig(eta), Jout, cos_theta_min);
}

/// J^-1 = blockdiag(Rzyx^T, TzyxInv) from the precomputed sines and cosines.
template <class Scalar>
inline Matrix6<Scalar> Jinv(const EulerTrig<Scalar>& c) {
  Matrix6<Scalar> Ji = Matrix6<Scalar>::Zero();
  Ji.template topLeftCorner<3, 3>() = Rzyx(c).transpose();
  Ji.template bottomRightCorner<3, 3>() = TzyxInv(c);
  return Ji;
}

/// J(eta)^-1 = blockdiag(Rzyx^T, TzyxInv). Finite for every attitude.
template <class Scalar>
inline Matrix6<Scalar> Jinv(const Vector6<Scalar>& eta) {
  return Jinv(eulerTrig(eta));
}

/// eta_dot = J(eta) nu, eq. (3), from the precomputed sines and cosines: two 3x3 products
/// (R_nb on the linear velocity, Tzyx on the angular rates). Same guard as Tzyx.
template <class Scalar>
inline AttitudeStatus etaDot(const EulerTrig<Scalar>& c, const Vector6<Scalar>& nu,
                             Vector6<Scalar>& eta_dot,
                             Scalar cos_theta_min = kDefaultCosThetaMin<Scalar>) {
  Matrix3<Scalar> T;
  const AttitudeStatus status = Tzyx(c, T, cos_theta_min);
  eta_dot.template head<3>() = Rzyx(c) * nu.template head<3>();
  eta_dot.template tail<3>() = T * nu.template tail<3>();
  return status;
}

/// eta_dot = J(eta) nu, eq. (3). Same guard as Tzyx.
template <class Scalar>
inline AttitudeStatus etaDot(const Vector6<Scalar>& eta, const Vector6<Scalar>& nu,
                             Vector6<Scalar>& eta_dot,
                             Scalar cos_theta_min = kDefaultCosThetaMin<Scalar>) {
  return etaDot(eulerTrig(eta), nu, eta_dot, cos_theta_min);
}

}  // namespace uuvtrack
