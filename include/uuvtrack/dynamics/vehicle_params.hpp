#pragma once
/// \file
/// Vehicle parameters of the 6-DoF UUV model, Table 1 of Ju et al. 2025.
#include "uuvtrack/core/validation.hpp"

namespace uuvtrack {

/// How the propeller reaction torque, eq. (1)-(2), enters the roll equation.
enum class ReactionTorque : unsigned char {
  /// Paper, eq. (6): the roll input is (1 + K_Q/K_T) tau_p.
  kPaperFactor = 0,
  /// Physical reading: the main (surge) propeller adds a roll torque (K_Q/K_T) tau_u
  /// (eq. (2) with the propeller diameter D = 1 m, as the paper implicitly takes it).
  kMainPropeller = 1,
  /// No reaction torque: the roll input is tau_p.
  kNone = 2,
};

/// Sign of the m0 zG acceleration coupling between sway and roll (eq. (6), rows 2 and 4).
enum class SwayRollCoupling : unsigned char {
  /// Fossen's rigid body: -m0 zG p_dot in sway, -m0 zG v_dot in roll (M[v,p] = -m0 zG).
  kFossen = 0,
  /// Eq. (47) as printed: +m0 zG in both rows (M[v,p] = +m0 zG).
  kPaperPrinted = 1,
};

/// Parameters of the model of eq. (6). Defaults are Table 1 of Ju et al. 2025.
template <class Scalar_>
struct VehicleParams {
  using Scalar = Scalar_;
  Scalar m0 = Scalar(125);       ///< mass incl. added mass [kg], Table 1
  Scalar zG = Scalar(0.05);      ///< z of the centre of gravity below the CO [m], Table 1
  Scalar g = Scalar(9.81);       ///< gravitational acceleration [m/s^2], Table 1
  Scalar Ixx = Scalar(4.63);     ///< roll inertia [kg m^2], Table 1
  Scalar Iyy = Scalar(4.63);     ///< pitch inertia [kg m^2], Table 1
  Scalar Izz = Scalar(4.63);     ///< yaw inertia [kg m^2], Table 1
  Scalar Ip = Scalar(4.63);      ///< gyroscopic coefficient I_p (= I_x) [kg m^2], eq. (6)
  Scalar Iq = Scalar(4.63);      ///< gyroscopic coefficient I_q (= I_y) [kg m^2], eq. (6)
  Scalar Ir = Scalar(4.63);      ///< gyroscopic coefficient I_r (= I_z) [kg m^2], eq. (6)
  Scalar KQ = Scalar(0.027);     ///< propeller torque coefficient [-], eq. (1), Table 1
  Scalar KT = Scalar(0.063);     ///< propeller thrust coefficient [-], eq. (1), Table 1
  Scalar dt1 = Scalar(148);      ///< quadratic translational damping [N s^2/m^2], Table 1
  Scalar dt2 = Scalar(100);      ///< linear translational damping [N s/m], Table 1
  Scalar d1 = Scalar(280);       ///< quadratic rotational damping [N m s^2], Table 1
  Scalar d2 = Scalar(230);       ///< linear rotational damping [N m s], Table 1
  Scalar tau_max = Scalar(200);  ///< thrust limit per channel [N or N m], Sec. 5.1
  /// Factor on the velocity-product Coriolis terms, eq. (6): 2 as printed (Fossen's rigid
  /// body has 1). nu^T C(nu) nu = 0 for any value (docs/equations.md, M-3).
  Scalar coriolis_factor = Scalar(2);
  ReactionTorque reaction_torque = ReactionTorque::kPaperFactor;    ///< eq. (1)-(2), (6)
  SwayRollCoupling sway_roll_coupling = SwayRollCoupling::kFossen;  ///< eq. (6), (47)

  /// K_Q / K_T, eq. (2).
  Scalar torqueRatio() const { return KQ / KT; }
};

/// Checks a VehicleParams: every value finite; m0, inertias, KT, g, tau_max > 0; damping
/// coefficients >= 0; KQ >= 0; M positive definite (m0 Ixx > (m0 zG)^2, same for Iyy).
template <class Scalar>
inline ValidationResult validate(const VehicleParams<Scalar>& p) {
  struct Field {
    const char* name;
    Scalar value;
    bool positive;  // strictly positive, else non-negative
  };
  const Field fields[] = {
      {"m0", p.m0, true},           {"g", p.g, true},
      {"Ixx", p.Ixx, true},         {"Iyy", p.Iyy, true},
      {"Izz", p.Izz, true},         {"Ip", p.Ip, false},
      {"Iq", p.Iq, false},          {"Ir", p.Ir, false},
      {"KQ", p.KQ, false},          {"KT", p.KT, true},
      {"dt1", p.dt1, false},        {"dt2", p.dt2, false},
      {"d1", p.d1, false},          {"d2", p.d2, false},
      {"tau_max", p.tau_max, true}, {"coriolis_factor", p.coriolis_factor, false},
  };
  for (const Field& f : fields) {
    if (!isFiniteScalar(f.value)) return ValidationResult::failure(f.name, "must be finite");
    if (f.positive && !(f.value > Scalar(0)))
      return ValidationResult::failure(f.name, "must be > 0");
    if (!f.positive && f.value < Scalar(0))
      return ValidationResult::failure(f.name, "must be >= 0");
  }
  if (!isFiniteScalar(p.zG)) return ValidationResult::failure("zG", "must be finite");
  const Scalar mz = p.m0 * p.zG;
  if (!(p.m0 * p.Ixx > mz * mz) || !(p.m0 * p.Iyy > mz * mz))
    return ValidationResult::failure("zG", "too large: M must be positive definite");
  return ValidationResult::success();
}

}  // namespace uuvtrack
