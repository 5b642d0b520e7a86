#pragma once
/// \file
/// Small helpers shared by the controllers: input checks and thrust clipping.
#include <array>
#include <cmath>
#include <cstddef>

#include "uuvtrack/core/math.hpp"
#include "uuvtrack/core/types.hpp"
#include "uuvtrack/guidance/reference.hpp"

namespace uuvtrack {

/// True when a controller may use this sample: t finite and after the previous accepted
/// sample (when there is one), eta, nu and the three reference vectors all finite.
template <class Scalar>
inline bool controlInputsValid(Scalar t, bool has_previous, Scalar t_previous,
                               const Vector6<Scalar>& eta, const Vector6<Scalar>& nu,
                               const Reference<Scalar>& ref) {
  using std::isfinite;
  if (!isfinite(t)) return false;
  if (has_previous && !(t > t_previous)) return false;
  return eta.allFinite() && nu.allFinite() && ref.eta_d.allFinite() && ref.eta_d_dot.allFinite() &&
         ref.eta_d_ddot.allFinite();
}

/// Clips every channel of tau_raw to [-tau_max, tau_max]; saturated[i] is set when
/// |tau_raw_i| >= tau_max.
template <class Scalar>
inline void clipThrust(const Vector6<Scalar>& tau_raw, Scalar tau_max, Vector6<Scalar>& tau,
                       std::array<bool, 6>& saturated) {
  using std::abs;
  for (int i = 0; i < 6; ++i) {
    saturated[static_cast<std::size_t>(i)] = abs(tau_raw(i)) >= tau_max;
    tau(i) = clampSymmetric(tau_raw(i), tau_max);
  }
}

}  // namespace uuvtrack
