#pragma once
/// \file
/// Small scalar and vector helpers: sat(), Smtrx(), angle wrapping, finiteness.
#include <cmath>
#include <type_traits>

#include "uuvtrack/core/types.hpp"

namespace uuvtrack {

/// Boundary-layer saturation, eq. (16) of Ju et al. 2025:
/// sat(s) = s for |s| <= 1, sign(s) otherwise.
template <class Scalar, std::enable_if_t<std::is_arithmetic<Scalar>::value, int> = 0>
inline Scalar sat(Scalar s) {
  if (s > Scalar(1)) return Scalar(1);
  if (s < Scalar(-1)) return Scalar(-1);
  return s;
}

/// Element-wise sat() of a fixed-size vector.
template <class Derived>
inline typename Derived::PlainObject sat(const Eigen::MatrixBase<Derived>& s) {
  using Scalar = typename Derived::Scalar;
  return s.unaryExpr([](Scalar x) { return sat(x); });
}

/// Clamp to [-limit, limit].
template <class Scalar>
inline Scalar clampSymmetric(Scalar x, Scalar limit) {
  if (x > limit) return limit;
  if (x < -limit) return -limit;
  return x;
}

/// Skew-symmetric matrix S(a) with S(a) b = a x b (Fossen's Smtrx).
template <class Derived>
inline Matrix3<typename Derived::Scalar> Smtrx(const Eigen::MatrixBase<Derived>& a) {
  EIGEN_STATIC_ASSERT_VECTOR_SPECIFIC_SIZE(Derived, 3)
  using Scalar = typename Derived::Scalar;
  Matrix3<Scalar> S;
  S << Scalar(0), -a(2), a(1),  //
      a(2), Scalar(0), -a(0),   //
      -a(1), a(0), Scalar(0);
  return S;
}

/// Wraps an angle to [-pi, pi).
template <class Scalar>
inline Scalar wrapToPi(Scalar angle) {
  using std::floor;
  const Scalar kPi = Scalar(3.14159265358979323846);
  const Scalar kTwoPi = Scalar(2) * kPi;
  return angle - kTwoPi * floor((angle + kPi) / kTwoPi);
}

/// Pose error eta - eta_d with the three angle components wrapped to [-pi, pi).
template <class Scalar>
inline Vector6<Scalar> poseError(const Vector6<Scalar>& eta, const Vector6<Scalar>& eta_d) {
  Vector6<Scalar> e = eta - eta_d;
  for (int i = 3; i < 6; ++i) e(i) = wrapToPi(e(i));
  return e;
}

/// True when every coefficient is finite (no NaN, no +-inf).
template <class Derived>
inline bool allFinite(const Eigen::MatrixBase<Derived>& x) {
  return x.allFinite();
}

}  // namespace uuvtrack
