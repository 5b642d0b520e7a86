#pragma once
/// \file
/// Vehicle parameters of the 6-DoF UUV model, Table 1 of Ju et al. 2025.
#include "uuvtrack/core/describe.hpp"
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

/// Scenario-file names of ReactionTorque.
inline constexpr EnumTable<ReactionTorque, 3> kReactionTorqueNames = {{
    {ReactionTorque::kPaperFactor, "paper_factor",
     paramDoc("roll input (1 + KQ/KT) tau_p, eq. (6)")},
    {ReactionTorque::kMainPropeller, "main_propeller",
     paramDoc("the surge propeller adds (KQ/KT) tau_u to roll, eq. (2)")},
    {ReactionTorque::kNone, "none", paramDoc("no reaction torque")},
}};

/// Sign of the m0 zG acceleration coupling between sway and roll (eq. (6), rows 2 and 4).
enum class SwayRollCoupling : unsigned char {
  /// Fossen's rigid body: -m0 zG p_dot in sway, -m0 zG v_dot in roll (M[v,p] = -m0 zG).
  kFossen = 0,
  /// Eq. (47) as printed: +m0 zG in both rows (M[v,p] = +m0 zG).
  kPaperPrinted = 1,
};

/// Scenario-file names of SwayRollCoupling.
inline constexpr EnumTable<SwayRollCoupling, 2> kSwayRollCouplingNames = {{
    {SwayRollCoupling::kFossen, "fossen", paramDoc("M[v,p] = -m0 zG (Fossen's rigid body)")},
    {SwayRollCoupling::kPaperPrinted, "paper_printed",
     paramDoc("M[v,p] = +m0 zG, eq. (47) as printed")},
}};

/// Parameters of the model of eq. (6). Defaults are Table 1 of Ju et al. 2025. The thrust
/// limit is not a model parameter: it belongs to the actuators (ControllerParams::tau_max,
/// and the scenario's `thrust_limit` for the simulated plant).
/// Members are documented in describe() (docs/parameters.md).
template <class Scalar_>
struct VehicleParams {
  using Scalar = Scalar_;
  Scalar m0 = Scalar(125);
  Scalar zG = Scalar(0.05);
  Scalar g = Scalar(9.81);
  Scalar Ixx = Scalar(4.63);
  Scalar Iyy = Scalar(4.63);
  Scalar Izz = Scalar(4.63);
  Scalar Ip = Scalar(4.63);
  Scalar Iq = Scalar(4.63);
  Scalar Ir = Scalar(4.63);
  Scalar KQ = Scalar(0.027);
  Scalar KT = Scalar(0.063);
  Scalar dt1 = Scalar(148);
  Scalar dt2 = Scalar(100);
  Scalar d1 = Scalar(280);
  Scalar d2 = Scalar(230);
  Scalar coriolis_factor = Scalar(2);
  ReactionTorque reaction_torque = ReactionTorque::kPaperFactor;
  SwayRollCoupling sway_roll_coupling = SwayRollCoupling::kFossen;

  /// K_Q / K_T, eq. (2).
  Scalar torqueRatio() const { return KQ / KT; }

  /// The one description of the members (core/describe.hpp).
  template <class Self, class V>
  static void describe(Self& p, V& v) {
    const Scalar kMass(1e6), kDamping(1e7);
    v.number(UUVTRACK_NVP(p, m0), positive("kg", "mass including added mass, Table 1", kMass));
    v.number(UUVTRACK_NVP(p, zG),
             magnitude("m", "centre of gravity below the CO (z down), Table 1", Scalar(100)));
    v.number(UUVTRACK_NVP(p, g),
             positive("m/s^2", "gravitational acceleration, Table 1", Scalar(100)));
    v.number(UUVTRACK_NVP(p, Ixx), positive("kg m^2", "roll inertia, Table 1", kMass));
    v.number(UUVTRACK_NVP(p, Iyy), positive("kg m^2", "pitch inertia, Table 1", kMass));
    v.number(UUVTRACK_NVP(p, Izz), positive("kg m^2", "yaw inertia, Table 1", kMass));
    v.number(UUVTRACK_NVP(p, Ip),
             nonNegative("kg m^2", "gyroscopic coefficient I_p (= I_x), eq. (6)", kMass));
    v.number(UUVTRACK_NVP(p, Iq),
             nonNegative("kg m^2", "gyroscopic coefficient I_q (= I_y), eq. (6)", kMass));
    v.number(UUVTRACK_NVP(p, Ir),
             nonNegative("kg m^2", "gyroscopic coefficient I_r (= I_z), eq. (6)", kMass));
    v.number(UUVTRACK_NVP(p, KQ),
             nonNegative("-", "propeller torque coefficient, eq. (1), Table 1", Scalar(1e3)));
    v.number(UUVTRACK_NVP(p, KT),
             positive("-", "propeller thrust coefficient, eq. (1), Table 1", Scalar(1e3)));
    v.number(UUVTRACK_NVP(p, dt1),
             nonNegative("N s^2/m^2", "quadratic translational damping, Table 1", kDamping));
    v.number(UUVTRACK_NVP(p, dt2),
             nonNegative("N s/m", "linear translational damping, Table 1", kDamping));
    v.number(UUVTRACK_NVP(p, d1),
             nonNegative("N m s^2", "quadratic rotational damping, Table 1", kDamping));
    v.number(UUVTRACK_NVP(p, d2),
             nonNegative("N m s", "linear rotational damping, Table 1", kDamping));
    v.number(UUVTRACK_NVP(p, coriolis_factor),
             nonNegative("-",
                         "factor on the Coriolis velocity products, eq. (6): 2 as printed, 1 in "
                         "Fossen's rigid body (nu^T C nu = 0 for any, docs/equations.md M-3)",
                         Scalar(10)));
    v.choice(UUVTRACK_NVP(p, reaction_torque), kReactionTorqueNames,
             "how the propeller reaction torque enters roll, eq. (1)-(2), (6)");
    v.choice(UUVTRACK_NVP(p, sway_roll_coupling), kSwayRollCouplingNames,
             "sign of the m0 zG sway-roll coupling, eq. (6), (47)");
  }
};

/// Checks a VehicleParams: every field in its described range (finite; masses, inertias,
/// KT, g > 0; dampings, KQ >= 0), and M positive definite (m0 Ixx > (m0 zG)^2, same for
/// Iyy), reported on "zG".
template <class Scalar>
inline ValidationResult validate(const VehicleParams<Scalar>& p) {
  const ValidationResult fields = validateFields(p);
  if (!fields.ok) return fields;
  const Scalar mz = p.m0 * p.zG;
  if (!(p.m0 * p.Ixx > mz * mz) || !(p.m0 * p.Iyy > mz * mz))
    return ValidationResult::failure("zG", "too large: M must be positive definite");
  return ValidationResult::success();
}

}  // namespace uuvtrack
