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

/// Rotation from body to NED, R_nb = Rz(psi) Ry(theta) Rx(phi) (Fossen's Rzyx).
template <class Scalar>
inline Matrix3<Scalar> Rzyx(Scalar phi, Scalar theta, Scalar psi) {
  using std::cos;
  using std::sin;
  const Scalar cphi = cos(phi), sphi = sin(phi);
  const Scalar cth = cos(theta), sth = sin(theta);
  const Scalar cpsi = cos(psi), spsi = sin(psi);
  Matrix3<Scalar> R;
  R << cpsi * cth, -spsi * cphi + cpsi * sth * sphi, spsi * sphi + cpsi * cphi * sth,  //
      spsi * cth, cpsi * cphi + sphi * sth * spsi, -cpsi * sphi + sth * spsi * cphi,  //
      -sth, cth * sphi, cth * cphi;
  return R;
}

/// Euler-angle rate matrix, [phi_dot theta_dot psi_dot]^T = Tzyx [p q r]^T (Fossen's Tzyx).
///
/// Singular at cos(theta) = 0. When |cos(theta)| < cos_theta_min the matrix is evaluated
/// with cos(theta) replaced by +-cos_theta_min (sign kept) and kNearGimbalLock is returned.
template <class Scalar>
inline AttitudeStatus Tzyx(Scalar phi, Scalar theta, Matrix3<Scalar>& T,
                           Scalar cos_theta_min = kDefaultCosThetaMin<Scalar>) {
  using std::abs;
  using std::cos;
  using std::sin;
  const Scalar cphi = cos(phi), sphi = sin(phi);
  Scalar cth = cos(theta);
  const Scalar sth = sin(theta);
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

/// Inverse of Tzyx: [p q r]^T = TzyxInv [phi_dot theta_dot psi_dot]^T. Defined for every
/// attitude (it has no division), singular as a matrix at cos(theta) = 0.
template <class Scalar>
inline Matrix3<Scalar> TzyxInv(Scalar phi, Scalar theta) {
  using std::cos;
  using std::sin;
  const Scalar cphi = cos(phi), sphi = sin(phi);
  const Scalar cth = cos(theta), sth = sin(theta);
  Matrix3<Scalar> Ti;
  Ti << Scalar(1), Scalar(0), -sth,  //
      Scalar(0), cphi, cth * sphi,    //
      Scalar(0), -sphi, cth * cphi;
  return Ti;
}

/// Kinematic Jacobian J(eta) = blockdiag(Rzyx, Tzyx), eq. (3)-(4). Same guard as Tzyx.
template <class Scalar>
inline AttitudeStatus J(const Vector6<Scalar>& eta, Matrix6<Scalar>& Jout,
                        Scalar cos_theta_min = kDefaultCosThetaMin<Scalar>) {
  Jout.setZero();
  Jout.template topLeftCorner<3, 3>() = Rzyx(eta(3), eta(4), eta(5));
  Matrix3<Scalar> T;
  const AttitudeStatus status = Tzyx(eta(3), eta(4), T, cos_theta_min);
  Jout.template bottomRightCorner<3, 3>() = T;
  return status;
}

/// J(eta)^-1 = blockdiag(Rzyx^T, TzyxInv). Finite for every attitude.
template <class Scalar>
inline Matrix6<Scalar> Jinv(const Vector6<Scalar>& eta) {
  Matrix6<Scalar> Ji = Matrix6<Scalar>::Zero();
  Ji.template topLeftCorner<3, 3>() = Rzyx(eta(3), eta(4), eta(5)).transpose();
  Ji.template bottomRightCorner<3, 3>() = TzyxInv(eta(3), eta(4));
  return Ji;
}

/// eta_dot = J(eta) nu, eq. (3). Same guard as Tzyx.
template <class Scalar>
inline AttitudeStatus etaDot(const Vector6<Scalar>& eta, const Vector6<Scalar>& nu,
                             Vector6<Scalar>& eta_dot,
                             Scalar cos_theta_min = kDefaultCosThetaMin<Scalar>) {
  Matrix3<Scalar> T;
  const AttitudeStatus status = Tzyx(eta(3), eta(4), T, cos_theta_min);
  eta_dot.template head<3>() = Rzyx(eta(3), eta(4), eta(5)) * nu.template head<3>();
  eta_dot.template tail<3>() = T * nu.template tail<3>();
  return status;
}

}  // namespace uuvtrack
