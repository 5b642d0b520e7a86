#pragma once
/// \file
/// The reference a tracking controller follows at one instant.
#include "uuvtrack/core/types.hpp"

namespace uuvtrack {

/// Desired pose and its first two time derivatives, NED / ZYX Euler (Condition 5:
/// eta_d, eta_d_dot and eta_d_ddot bounded).
template <class Scalar_>
struct Reference {
  using Scalar = Scalar_;
  Vector6<Scalar> eta_d = Vector6<Scalar>::Zero();       ///< [m, rad]
  Vector6<Scalar> eta_d_dot = Vector6<Scalar>::Zero();   ///< [m/s, rad/s]
  Vector6<Scalar> eta_d_ddot = Vector6<Scalar>::Zero();  ///< [m/s^2, rad/s^2]
};

}  // namespace uuvtrack
