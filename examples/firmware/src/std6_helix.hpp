#pragma once
// The standard BlueROV2 on the half-size helix of scenarios/bluerov2_std_helix.yaml, for the
// 6-thruster firmware image: initial state, disturbances, reference, and the plant the image
// integrates with a fixed step (the simulator uses CVODE or ERK instead). The plant is the
// general model of the vehicle (bluerov2Std(), the set the controller uses) driven by
// B u_sent, as in heavy_helix.hpp: within the T200's limits the simulator's thruster model
// gives back u itself, and the preset has no spin-up lag.
#include <cmath>

#include "uuvtrack/allocation/thruster_config.hpp"
#include "uuvtrack/core/types.hpp"
#include "uuvtrack/dynamics/general_model.hpp"
#include "uuvtrack/dynamics/general_params.hpp"
#include "uuvtrack/guidance/reference.hpp"
#include "uuvtrack/guidance/trajectory.hpp"
#include "uuvtrack/kinematics/euler_zyx.hpp"

namespace fw {
namespace std6 {

using Scalar = float;
using Vec6 = uuvtrack::Vector6<Scalar>;
using Vec6u = Eigen::Matrix<Scalar, 6, 1>;  ///< the six thrusts [N]

constexpr Scalar kPeriod = Scalar(0.1);  ///< control period T [s]
constexpr int kSteps = 1000;             ///< 100 s
constexpr int kSubsteps = 10;            ///< RK4 substeps per period (h = 0.01 s)
constexpr int kTraceEvery = 10;          ///< one trace line per second

/// eta(0) = [0.5, 5.5, 1.5, 0.05, 0, 0.05], nu(0) = 0 (bluerov2_std_helix.yaml).
inline void initialState(Vec6& eta, Vec6& nu) {
  eta << Scalar(0.5), Scalar(5.5), Scalar(1.5), Scalar(0.05), Scalar(0), Scalar(0.05);
  nu.setZero();
}

/// tau_d(t) = [5 sin 0.6t, 4.5 sin 0.5t, 4 sin 0.4t, 1 sin 0.45t, 0.25 sin 0.3t, 1.5 sin 0.1t]
/// (bluerov2_std_helix.yaml: the Heavy scenario's, except 0.25 N m in the passive pitch).
inline Vec6 disturbance(Scalar t) {
  using std::sin;
  Vec6 d;
  d << Scalar(5) * sin(Scalar(0.6) * t), Scalar(4.5) * sin(Scalar(0.5) * t),
      Scalar(4) * sin(Scalar(0.4) * t), Scalar(1) * sin(Scalar(0.45) * t),
      Scalar(0.25) * sin(Scalar(0.3) * t), Scalar(1.5) * sin(Scalar(0.1) * t);
  return d;
}

/// The helix of bluerov2_std_helix.yaml: radius 5 m around (0, 0), 0.025 pi rad/s, depth
/// 1 + 0.125 t, level (phi_d = theta_d = 0), heading psi_d = 0.025 pi t; the file's other
/// keys are HelixParams' defaults (the paper's).
inline uuvtrack::Reference<Scalar> reference(Scalar t) {
  uuvtrack::HelixParams<Scalar> helix{};
  helix.radius = Scalar(5);
  helix.climb_rate = Scalar(0.125);
  helix.theta = Scalar(0);
  return helix.evaluate(t);
}

/// The plant: eta_dot = J(eta) nu, nu_dot = M^-1 (B u + tau_d - C(nu) nu - D(nu) nu - g(eta)),
/// one control period with u held, classical RK4 (support/rk4_step.hpp) with fixed substeps.
/// Defined in std6_setup.cpp (-Os: the plant is not budgeted).
class Plant {
 public:
  Plant(const uuvtrack::GeneralVehicleParams<Scalar>& vehicle,
        const uuvtrack::ThrusterConfig<Scalar, 6>& thrusters);

  /// One control period from t0 [s] with the thrusts u [N] held: eta, nu advanced.
  void step(Scalar t0, const Vec6u& u, Vec6& eta, Vec6& nu) const;

 private:
  uuvtrack::GeneralModel<Scalar> model_;
  Eigen::Matrix<Scalar, 6, 6> B_;
};

}  // namespace std6
}  // namespace fw
