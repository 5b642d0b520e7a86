#pragma once
/// \file
/// Named parameter sets: a working default per controller kind, and the paper's Table 2.
#include "uuvtrack/control/controller_params.hpp"

namespace uuvtrack {

namespace detail {
template <class Scalar>
inline Vector6<Scalar> vec6(double a, double b, double c, double d, double e, double f) {
  Vector6<Scalar> v;
  v << Scalar(a), Scalar(b), Scalar(c), Scalar(d), Scalar(e), Scalar(f);
  return v;
}
template <class Scalar>
inline Vector6<Scalar> vec6(double translational, double rotational) {
  return vec6<Scalar>(translational, translational, translational, rotational, rotational,
                      rotational);
}
}  // namespace detail

/// The default parameter set, tuned for the 0.1 s sampled loop (docs/tuning.md gives the
/// reasoning, the searches and the trade-off table). Every section is filled; `kind` selects
/// which one runs. The ISMC gains and the trigger come from `scripts/tune.py robust`: a
/// search against the Monte-Carlo set of the README (plant +-20 %, disturbance x0.5 to x2,
/// noise, initial offsets) that compares EDLISMC with DLISMC on the same gains, with a
/// penalty on the nominal updates; the coupling, heave, sigma and the pitch and yaw xi were
/// then moved by hand and measured the same way (docs/tuning.md, "The fourth round"). With it
/// EDLISMC meets every error claim of Sec. 5.2 in both paper scenarios (worst final_max / claim
/// 0.62 with CVODE) sending 9.5 % and 9.2 % of the time-triggered updates, and in 1000 Monte-Carlo
/// runs (seed 1) succeeds within 2.5 points of DLISMC while sending a median 11-12 %.
///
/// Location loop (rates alpha2/alpha1 and eps in 1/s; 1/alpha1 = boundary layer width):
/// translation K = 0.17, eps = 1.44 (0.8 in heave), layer 0.78 m; roll K = 2.37,
/// eps = 2.31; pitch and yaw K = 1.66, eps = 1.32-1.33, layers 0.21-0.27 rad. The slower
/// pitch and yaw loops are what cut the updates: behind the gate the angle loops run a limit
/// cycle whose period these two rates set (docs/tuning.md, "What sets the nominal updates"). Speed
/// loop: translation K = 0.743 1/s (0.3 in heave), eps = 2.0 1/s, alpha1 = 3.89 (well below the
/// zero-order-hold limit of about 20 1/s); rotation K = 42.5 1/s, eps = 1.0-1.7 1/s,
/// alpha1 = 12.8-13.9: the rotational time constant I/d2 = 0.02 s is shorter than the
/// period, so the sampled rate loop needs K + eps near d2/I = 50 1/s to move the rate most of
/// the way in one sample (a continuous-time gain of 5 1/s left a +-200 N m yaw limit cycle
/// in scenario 2). The speed loop leaves out the m0 zG coupling terms (coupling kNone,
/// docs/equations.md D-6).
/// Trigger: the `confirmed` rule with 2 samples and events at the thrust limit
/// (docs/equations.md T-3a, T-5); sigma = 0.03 on the forces, 0.02 on the moments; xi per
/// channel, 7.33 / 7.33 / 4.68 N and 0.681 / 0.71 / 0.8 N m (Table 2's xi = 10 on the
/// moments would allow 0.05 rad/s of rate
/// error, docs/equations.md E-3).
/// PID and DLPID: found by scripts/tune_baselines.py to meet the nominal claims of both
/// paper scenarios (the paper gives no gains, docs/equations.md E-5).
template <class Scalar>
inline ControllerParams<Scalar> defaultControllerParams(ControllerKind kind) {
  using detail::vec6;
  ControllerParams<Scalar> p;
  p.kind = kind;
  p.period = Scalar(0.1);
  p.tau_max = Scalar(200);
  // alpha2 = alpha1 K, the products as tune.py writes them (6 significant figures); per
  // axis (u v w p q r) where the search moved one axis (docs/tuning.md).
  p.ismc.location.alpha1 = vec6<Scalar>(1.28, 1.28, 1.28, 4.81, 4.81, 3.69);
  p.ismc.location.alpha2 = vec6<Scalar>(0.2176, 0.2176, 0.2176, 11.3997, 7.9846, 6.1254);
  p.ismc.location.eps = vec6<Scalar>(1.44, 1.44, 0.8, 2.31, 1.32, 1.33);
  p.ismc.speed.alpha1 = vec6<Scalar>(3.89, 3.89, 3.89, 13.9, 12.8, 12.8);
  p.ismc.speed.alpha2 = vec6<Scalar>(2.89027, 2.89027, 1.167, 590.75, 544, 544);
  p.ismc.speed.eps = vec6<Scalar>(2, 2, 2, 1.68, 1.46, 1.02);
  // The m0 zG terms left out of the speed loop (docs/equations.md D-6, docs/tuning.md "The
  // fourth round"): with them every roll event moved the sway force and back.
  p.ismc.coupling = CouplingAcceleration::kNone;
  p.trigger.sigma = vec6<Scalar>(0.03, 0.02);
  p.trigger.xi = vec6<Scalar>(7.33, 7.33, 4.68, 0.681, 0.71, 0.8);
  p.trigger.min_interval = Scalar(0);
  p.trigger.policy.kind = TriggerPolicy::kConfirmed;
  p.trigger.policy.confirm_samples = Scalar(2);
  p.trigger.policy.event_at_limit = true;
  // Baselines: scripts/tune_baselines.py (nominal claims of both scenarios, PID also ranked
  // by Monte-Carlo success; docs/tuning.md "Baselines").
  p.pid.kp = vec6<Scalar>(2110.0, 535.0);
  p.pid.ki = vec6<Scalar>(353.0, 2490.0);
  p.pid.kd = vec6<Scalar>(753.0, 34.6);
  p.dlpid.kp_location = vec6<Scalar>(0.204, 2.49);
  p.dlpid.ki_location = vec6<Scalar>(0.0136, 0.00866);
  p.dlpid.kp_speed = vec6<Scalar>(1420.0, 65.5);
  p.dlpid.ki_speed = vec6<Scalar>(8610.0, 494.0);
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
  using detail::vec6;
  ControllerParams<Scalar> p = defaultControllerParams<Scalar>(ControllerKind::kEdlismc);
  p.ismc.location.alpha1 = vec6<Scalar>(1e-5, 1e-5, 1e-4, 0.01, 0.01, 10);
  p.ismc.location.alpha2 = vec6<Scalar>(1e5, 1e5, 9e5, 5, 0.5, 5);
  p.ismc.location.eps = Scalar(0.1) * p.ismc.location.alpha1;
  p.ismc.speed.alpha1 = vec6<Scalar>(0.001, 0.001, 0.001, 0.01, 1, 0.001);
  p.ismc.speed.alpha2 = vec6<Scalar>(100, 0.1, 0.1, 0.5, 1, 1.2);
  p.trigger.sigma = vec6<Scalar>(0.01, 0.01);
  p.trigger.xi = vec6<Scalar>(10.0, 10.0);
  p.trigger.policy = TriggerPolicyParams<Scalar>();   // the paper's static rule
  p.ismc.coupling = CouplingAcceleration::kMeasured;  // eq. (33)-(38) as printed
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

/// Parses a name of kControllerKindNames ("edlismc", "dlismc", "pid", "dlpid": exact,
/// lower case). Returns false (kind unchanged) for anything else.
inline bool controllerKindFromName(const char* name, ControllerKind& kind) {
  if (name == nullptr) return false;
  for (const auto& entry : kControllerKindNames) {
    const char* a = entry.name;
    const char* b = name;
    while (*a != '\0' && *a == *b) {
      ++a;
      ++b;
    }
    if (*a == *b) {
      kind = entry.value;
      return true;
    }
  }
  return false;
}

/// The name of a kind in kControllerKindNames ("unknown" for an out-of-range value).
inline const char* controllerKindName(ControllerKind kind) {
  const auto* entry = findEnum(kControllerKindNames, kind);
  return entry != nullptr ? entry->name : "unknown";
}

}  // namespace uuvtrack
