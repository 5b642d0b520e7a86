#pragma once
/// \file
/// Named parameter sets: the shipped default with a kind, the paper's Table 2, and the one
/// registry of preset names.
#include "uuvtrack/control/controller_params.hpp"

namespace uuvtrack {

/// The shipped default with `kind` set: ControllerParams<Scalar>{} (its member initializers
/// are the default; docs/equations.md C-8 explains each group, docs/lab/tuning.md how they were
/// found). Every section is filled whatever the kind.
template <class Scalar>
inline ControllerParams<Scalar> defaultControllerParams(ControllerKind kind) {
  ControllerParams<Scalar> p;
  p.kind = kind;
  return p;
}

/// The paper's Table 2 (kind kEdlismc): alpha1, alpha2 of both loops as printed,
/// sigma = 0.01, xi = 10 on every channel. The paper gives no eps; here
///  - location: eps = 0.1 alpha1 (eps/alpha1 = 0.1, as docs/equations.md E-7);
///  - speed: twice the bound of the paper's condition eq. (50),
///    eps_j = 2 alpha1_j (sigma tau_M + xi + tau_dM,j [+ tau_fM for roll]) / M_jj,
///    with tau_M = 200, tau_dM = the disturbance amplitudes of Sec. 5.1 (10, 9, 3, 4, 2, 6),
///    tau_fM = (K_Q/K_T) tau_M (the residual reaction torque of eq. (48)) and M_jj from
///    the model (m0 and the inertias of Table 1).
/// These gains are far beyond what the 0.1 s zero-order hold can stabilise (docs/equations.md E-7);
/// the preset exists to show that.
template <class Scalar>
inline ControllerParams<Scalar> table2ControllerParams() {
  ControllerParams<Scalar> p;
  p.ismc.location.alpha1 = vec6<Scalar>(1e-5, 1e-5, 1e-4, 0.01, 0.01, 10);
  p.ismc.location.alpha2 = vec6<Scalar>(1e5, 1e5, 9e5, 5, 0.5, 5);
  p.ismc.location.eps = Scalar(0.1) * p.ismc.location.alpha1;
  p.ismc.speed.alpha1 = vec6<Scalar>(0.001, 0.001, 0.001, 0.01, 1, 0.001);
  p.ismc.speed.alpha2 = vec6<Scalar>(100, 0.1, 0.1, 0.5, 1, 1.2);
  p.trigger.sigma = vec6<Scalar>(0.01, 0.01);
  p.trigger.xi = vec6<Scalar>(10.0, 10.0);
  p.trigger.policy = TriggerPolicyParams<Scalar>::paper();  // the static rule, eq. (39)-(41)
  p.ismc.coupling = CouplingAcceleration::kMeasured;        // eq. (33)-(38) as printed
  const Vector6<Scalar> tau_dM = vec6<Scalar>(10, 9, 3, 4, 2, 6);
  const Scalar tau_M = Scalar(200);
  const Vector6<Scalar> m_jj =
      vec6<Scalar>(p.model.m0, p.model.m0, p.model.m0, p.model.Ixx, p.model.Iyy, p.model.Izz);
  for (int j = 0; j < 6; ++j) {
    Scalar bound = p.trigger.sigma(j) * tau_M + p.trigger.xi(j) + tau_dM(j);
    if (j == 3) bound += p.model.torqueRatio() * tau_M;
    p.ismc.speed.eps(j) = Scalar(2) * p.ismc.speed.alpha1(j) * bound / m_jj(j);
  }
  return p;
}

/// The named parameter sets a scenario file or a Python dict may start from (`preset:`).
enum class ControllerPreset : unsigned char {
  kDefault = 0,  ///< ControllerParams{}: the shipped default
  kTable2 = 1,   ///< table2ControllerParams(): the paper's Table 2 (ISMC kinds only)
};
/// The one registry of controller presets: the scenario reader, the dump and Python use it.
inline constexpr EnumTable<ControllerPreset, 2> kControllerPresetNames = {{
    {ControllerPreset::kDefault, "default", paramDoc("the shipped default (ControllerParams{})")},
    {ControllerPreset::kTable2, "table2",
     paramDoc("the paper's Table 2 with the static rule (edlismc and dlismc only)")},
}};

/// Whether `preset` exists for `kind` (table2 gives ISMC gains only).
constexpr bool presetAppliesTo(ControllerPreset preset, ControllerKind kind) {
  return preset != ControllerPreset::kTable2 || kind == ControllerKind::kEdlismc ||
         kind == ControllerKind::kDlismc;
}

/// The parameters of `preset` with `kind` set (presetAppliesTo(preset, kind) assumed).
template <class Scalar>
inline ControllerParams<Scalar> controllerPreset(ControllerPreset preset, ControllerKind kind) {
  ControllerParams<Scalar> p = preset == ControllerPreset::kTable2
                                   ? table2ControllerParams<Scalar>()
                                   : ControllerParams<Scalar>{};
  p.kind = kind;
  return p;
}

/// Parses a name of kControllerKindNames ("edlismc", "dlismc", "pid", "dlpid": exact,
/// lower case). Returns false (kind unchanged) for anything else.
inline bool controllerKindFromName(const char* name, ControllerKind& kind) {
  const auto* entry = findEnumByName(kControllerKindNames, name);
  if (entry != nullptr) kind = entry->value;
  return entry != nullptr;
}

/// The name of a kind in kControllerKindNames ("unknown" for an out-of-range value).
inline const char* controllerKindName(ControllerKind kind) {
  const auto* entry = findEnum(kControllerKindNames, kind);
  return entry != nullptr ? entry->name : "unknown";
}

}  // namespace uuvtrack
