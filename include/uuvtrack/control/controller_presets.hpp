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

/// A parameter set that works for every kind (first guess, to be tuned by the simulator
/// work; docs/equations-control.md gives the reasoning). Every section is filled; `kind`
/// selects which one runs.
///
/// Location loop: alpha2/alpha1 = 0.5 1/s (translation) and 1 1/s (rotation); inside the
/// boundary layer the error poles are -alpha2/alpha1 and -eps, so eps = the same rate;
/// boundary layer 1/alpha1 = 1 m and 0.2 rad.
/// Speed loop: alpha2/alpha1 = 5 1/s on every channel (far below the sampled-loop limit of
/// about 23 1/s translational, 100 1/s rotational, NOTES E-7); eps/alpha1 = 1 m/s^2 and
/// 5 rad/s^2, above the disturbance per inertia (0.08 m/s^2, 0.9 rad/s^2) plus the trigger
/// dead band per inertia (xi/M_jj = 0.08 m/s^2, 0.43 rad/s^2).
/// Trigger: sigma = 0.01 (Table 2); xi = 10 N on forces (Table 2), 2 N m on moments (10 N m
/// would allow 0.04 rad/s of rate error, NOTES E-3).
/// PID and DLPID: the gains of NOTES E-5.
template <class Scalar>
inline ControllerParams<Scalar> defaultControllerParams(ControllerKind kind) {
  using detail::vec6;
  ControllerParams<Scalar> p;
  p.kind = kind;
  p.period = Scalar(0.1);
  p.tau_max = Scalar(200);
  p.ismc.location.alpha1 = vec6<Scalar>(1.0, 5.0);
  p.ismc.location.alpha2 = vec6<Scalar>(0.5, 5.0);
  p.ismc.location.eps = vec6<Scalar>(0.5, 1.0);
  p.ismc.speed.alpha1 = vec6<Scalar>(5.0, 2.0);
  p.ismc.speed.alpha2 = vec6<Scalar>(25.0, 10.0);
  p.ismc.speed.eps = vec6<Scalar>(5.0, 10.0);
  p.trigger.sigma = vec6<Scalar>(0.01, 0.01);
  p.trigger.xi = vec6<Scalar>(10.0, 2.0);
  p.trigger.min_interval = Scalar(0);
  p.pid.kp = vec6<Scalar>(1500.0, 1000.0);
  p.pid.ki = vec6<Scalar>(300.0, 600.0);
  p.pid.kd = vec6<Scalar>(800.0, 40.0);
  p.dlpid.kp_location = vec6<Scalar>(0.3, 2.0);
  p.dlpid.ki_location = vec6<Scalar>(0.02, 0.1);
  p.dlpid.kp_speed = vec6<Scalar>(800.0, 100.0);
  p.dlpid.ki_speed = vec6<Scalar>(800.0, 500.0);
  return p;
}

/// The paper's Table 2 (kind kEdlismc): alpha1, alpha2 of both loops as printed,
/// sigma = 0.01, xi = 10 on every channel. The paper gives no eps; here
///  - location: eps = 0.1 alpha1 (eps/alpha1 = 0.1, as NOTES E-7);
///  - speed: twice the bound of the paper's condition eq. (50),
///    eps_j = 2 alpha1_j (sigma tau_M + xi + tau_dM,j [+ tau_fM for roll]) / M_jj,
///    with tau_M = 200, tau_dM = the disturbance amplitudes of Sec. 5.1 (10, 9, 3, 4, 2, 6),
///    tau_fM = (K_Q/K_T) tau_M (the residual reaction torque of eq. (48)) and M_jj from
///    the model (m0 and the inertias of Table 1).
/// These gains are far beyond what the 0.1 s zero-order hold can stabilise (NOTES E-7);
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
  const Vector6<Scalar> tau_dM = vec6<Scalar>(10, 9, 3, 4, 2, 6);
  const Scalar tau_M = Scalar(200);
  const Vector6<Scalar> m_jj = vec6<Scalar>(p.model.m0, p.model.m0, p.model.m0, p.model.Ixx,
                                            p.model.Iyy, p.model.Izz);
  for (int j = 0; j < 6; ++j) {
    Scalar bound = p.trigger.sigma(j) * tau_M + p.trigger.xi(j) + tau_dM(j);
    if (j == 3) bound += p.model.torqueRatio() * tau_M;
    p.ismc.speed.eps(j) = Scalar(2) * p.ismc.speed.alpha1(j) * bound / m_jj(j);
  }
  return p;
}

/// Parses "edlismc", "dlismc", "pid", "dlpid" (exact, lower case). Returns false (kind
/// unchanged) for anything else.
inline bool controllerKindFromName(const char* name, ControllerKind& kind) {
  struct Entry {
    const char* name;
    ControllerKind kind;
  };
  static const Entry kEntries[] = {{"edlismc", ControllerKind::kEdlismc},
                                   {"dlismc", ControllerKind::kDlismc},
                                   {"pid", ControllerKind::kPid},
                                   {"dlpid", ControllerKind::kDlpid}};
  if (name == nullptr) return false;
  for (const Entry& e : kEntries) {
    const char* a = e.name;
    const char* b = name;
    while (*a != '\0' && *a == *b) {
      ++a;
      ++b;
    }
    if (*a == *b) {
      kind = e.kind;
      return true;
    }
  }
  return false;
}

/// The name controllerKindFromName() accepts ("unknown" for an out-of-range value).
inline const char* controllerKindName(ControllerKind kind) {
  switch (kind) {
    case ControllerKind::kEdlismc:
      return "edlismc";
    case ControllerKind::kDlismc:
      return "dlismc";
    case ControllerKind::kPid:
      return "pid";
    case ControllerKind::kDlpid:
      return "dlpid";
  }
  return "unknown";
}

}  // namespace uuvtrack
