#pragma once
/// \file
/// Feasibility of a reference: the generalized force a vehicle needs to follow eta_d(t)
/// exactly, against the force it has, per channel (docs/simulator.md, "Feasibility check";
/// docs/equations.md, W-2). Host-only.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "config/scenario.hpp"
#include "uuvtrack/dynamics/model.hpp"
#include "uuvtrack/guidance/reference.hpp"
#include "uuvtrack/kinematics/euler_zyx.hpp"

namespace uuvtrack::sim {

/// The thrust the vehicle must command to move exactly along the reference at one instant:
/// nu_d = J^-1(eta_d) eta_d_dot, nu_d_dot = J^-1 eta_d_ddot + (d/dt J^-1) eta_d_dot, and
/// tau = A^-1 (M nu_d_dot + C(nu_d) nu_d + D(nu_d) nu_d + g(eta_d)), A the actuation (incl.
/// the propeller reaction torque). No disturbance. `VehicleModel` is any model with M(),
/// bias(eta, nu) = C nu + D nu + g and actuationInverse(f): Model (the paper's) or
/// GeneralModel.
template <class VehicleModel>
Vector6<double> requiredThrust(const VehicleModel& model, const Reference<double>& ref) {
  using Vec = Vector6<double>;
  const Matrix6<double> Ji = Jinv(ref.eta_d);
  const Vec nu_d = Ji * ref.eta_d_dot;
  // d/dt J^-1(eta_d) along eta_d_dot, by a central difference (J^-1 is smooth away from
  // theta = +-90 deg, which validate(Trajectory) keeps the references from).
  constexpr double h = 1e-6;
  const Matrix6<double> dJi =
      (Jinv(Vec(ref.eta_d + h * ref.eta_d_dot)) - Jinv(Vec(ref.eta_d - h * ref.eta_d_dot))) /
      (2 * h);
  const Vec nu_d_dot = Ji * ref.eta_d_ddot + dJi * ref.eta_d_dot;
  const Vec force = model.M() * nu_d_dot + model.bias(ref.eta_d, nu_d);
  return model.actuationInverse(force);
}

/// The largest |thrust| per channel a generalized disturbance with |tau_d,i| <= bound_i can
/// add to requiredThrust() (the worst sign on every channel, through A^-1, which is linear).
template <class VehicleModel>
Vector6<double> disturbanceThrust(const VehicleModel& model, const Vector6<double>& bound) {
  Vector6<double> out = Vector6<double>::Zero();
  for (int j = 0; j < 6; ++j) {
    Vector6<double> e = Vector6<double>::Zero();
    e(j) = 1;
    out += model.actuationInverse(e).cwiseAbs() * std::abs(bound(j));
  }
  return out;
}

/// One channel whose need exceeds what is available: where it first does, and by how much.
struct FeasibilityExcess {
  int channel = 0;        ///< 0..5: tau_u ... tau_r
  double time = 0;        ///< first sample with required > available [s]
  double required = 0;    ///< |requiredThrust| + disturbanceThrust at that sample [N, N m]
  double available = 0;   ///< [N, N m]
  double worst = 0;       ///< largest requirement over the run [N, N m]
  double worst_time = 0;  ///< [s]
};

/// Samples t = 0, dt, ..., < duration: per channel, the first sample where
/// |requiredThrust(reference(t))_i| + disturbanceThrust(bound)_i > available_i. `available`
/// is the force each channel can produce on its own (today the scenario's thrust limit;
/// later what a thruster allocation reaches). Channels that never exceed are not listed.
template <class VehicleModel>
std::vector<FeasibilityExcess> checkFeasibility(
    const VehicleModel& model, const std::function<Reference<double>(double)>& reference,
    const Vector6<double>& disturbance_bound, const Vector6<double>& available, double duration,
    double dt) {
  const Vector6<double> extra = disturbanceThrust(model, disturbance_bound);
  std::array<FeasibilityExcess, 6> found{};
  std::array<bool, 6> exceeded{};
  const long n = dt > 0 ? static_cast<long>(std::ceil(duration / dt - 1e-9)) : 0;
  for (long k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) * dt;
    const Vector6<double> need = requiredThrust(model, reference(t)).cwiseAbs() + extra;
    for (std::size_t i = 0; i < 6; ++i) {
      FeasibilityExcess& f = found[i];
      const int c = static_cast<int>(i);
      if (!exceeded[i] && need(c) > available(c)) {
        exceeded[i] = true;
        f.channel = c;
        f.time = t;
        f.required = need(c);
        f.available = available(c);
      }
      if (need(c) > f.worst) {
        f.worst = need(c);
        f.worst_time = t;
      }
    }
  }
  std::vector<FeasibilityExcess> out;
  for (std::size_t i = 0; i < 6; ++i)
    if (exceeded[i]) out.push_back(found[i]);
  return out;
}

/// checkFeasibility() of a scenario: its vehicle (the plant's model, paper or general),
/// trajectory, |disturbance amplitude| per channel, the current (the bias at the velocity
/// relative to the water), and per channel the thrust limit or, with thrusters, the force
/// the allocation reaches along that channel alone (the smaller of both signs), sampled
/// every control period.
std::vector<FeasibilityExcess> checkFeasibility(const Scenario& scenario);

/// The line printed for one excess (after "warning: ").
std::string feasibilityMessage(const FeasibilityExcess& excess);

/// How much constant disturbance one channel of an ISMC controller rejects with no steady
/// error (docs/equations.md C-6a). Both loops take a constant disturbance up with their
/// sliding terms, each bounded because sat(S) is (the integral h acts only through S): the
/// speed loop up to a_s = M_jj eps_j / alpha1_j of generalized force (the paper's condition
/// eq. (50) without its trigger term), the location loop up to a_l = eps_j / alpha1_j of rate,
/// which the speed loop's proportional term k_s = M_jj alpha2_j / alpha1_j turns into force.
/// A larger disturbance d leaves a rate error (d - a_s) / k_s and, past a_l, a pose error
/// ((d - a_s) / k_s - a_l) / K_l (K_l = alpha2 / alpha1 of the location loop): a quasi-static
/// bound (constant disturbance, level attitude, each channel alone), a warning, not a proof.
struct DisturbanceRejection {
  ControllerKind kind = ControllerKind::kDlismc;
  int channel = 0;                ///< 0..5: tau_u ... tau_r (and x ... psi)
  double speed = 0;               ///< a_s [N, N m]
  double location = 0;            ///< k_s a_l [N, N m]
  double disturbance = 0;         ///< |disturbance amplitude_j| of the scenario [N, N m]
  double location_rate = 0;       ///< K_l [1/s]
  double speed_gain = 0;          ///< k_s [N s/m, N m s]
  double location_authority = 0;  ///< a_l [m/s, rad/s]
  /// The largest constant disturbance rejected with no steady error [N, N m].
  double rejected() const { return speed + location; }
  /// rejected() / disturbance: the largest factor on the scenario's amplitude that the
  /// controller rejects (infinite without disturbance).
  double factor() const {
    return disturbance > 0 ? rejected() / disturbance : std::numeric_limits<double>::infinity();
  }
  bool met() const { return disturbance <= rejected(); }
  /// The steady pose error a constant disturbance d leaves [m, rad] (0 up to rejected()).
  double poseError(double d) const {
    const double rate = std::max(0.0, std::abs(d) - speed) / speed_gain;
    return std::max(0.0, rate - location_authority) / location_rate;
  }
};

/// The generalized force channels' names, tau_u ... tau_r.
inline constexpr const char* kThrustChannelNames[6] = {"tau_u", "tau_v", "tau_w",
                                                       "tau_p", "tau_q", "tau_r"};

/// disturbanceRejection(): per actuated channel of the scenario's edlismc and dlismc, with
/// M_jj of the controllers' model (paper), or of the general controller model's rigid-body
/// plus added mass. EDLISMC's hold error (the trigger term of eq. (50)) is not counted.
std::vector<DisturbanceRejection> disturbanceRejection(const Scenario& scenario);

/// The line printed for a channel whose disturbance is not rejected (after "warning: ").
std::string disturbanceRejectionMessage(const DisturbanceRejection& r);

}  // namespace uuvtrack::sim
