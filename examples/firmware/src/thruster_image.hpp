#pragma once
// The skeleton of the thruster images (uuvtrack_fw_thr8, uuvtrack_fw_nav8, uuvtrack_fw_c_thr8,
// uuvtrack_fw_std6), written once over the thruster count N: the controller's types (the
// float EDLISMC, ThrusterIsmc: the dual loop on the general model, its speed loop told the
// force the allocation achieves, in front of N T200s, one trigger channel per thruster),
// the configuration, its construction, the image's mission (the half-size helix, its start
// and its disturbance) and the plant the image integrates with a fixed step (the simulator
// uses CVODE or ERK instead). A vehicle is a traits struct (heavy_controller.hpp,
// std6_controller.hpp): its N, its configuration function and its disturbance amplitudes.
// All of it from include/uuvtrack/ presets; nothing here is new control code.
//
// Where each part is compiled (the images' budgets depend on it, docs/firmware.md):
//   - build() and Plant: thruster_image_setup.hpp, instantiated in the vehicle's -Os
//     setup unit (heavy_setup.cpp, std6_setup.cpp): they run once or are not budgeted;
//   - controllerStep(): thruster_image_step.hpp, instantiated in the vehicle's -O2 step unit
//     (heavy_step.cpp, std6_step.cpp), out of line so that its instructions and its stack
//     use are its own;
//   - the program around them: thruster_run.hpp, in the image's -Os main.
#include <cmath>

#include "static_instance.hpp"
#include "uuvtrack/allocation/thruster_config.hpp"
#include "uuvtrack/allocation/thruster_setup.hpp"
#include "uuvtrack/control/actuation.hpp"
#include "uuvtrack/control/controller_params.hpp"
#include "uuvtrack/control/thruster_controller.hpp"
#include "uuvtrack/core/types.hpp"
#include "uuvtrack/dynamics/general_model.hpp"
#include "uuvtrack/dynamics/general_params.hpp"
#include "uuvtrack/guidance/reference.hpp"
#include "uuvtrack/guidance/trajectory.hpp"

namespace fw {
namespace image {

using Scalar = float;
using Vec6 = uuvtrack::Vector6<Scalar>;
using Model = uuvtrack::GeneralModel<Scalar>;

constexpr int kCurvePoints = 14;         ///< points of the T200 thrust curve
constexpr Scalar kPeriod = Scalar(0.1);  ///< control period T [s]
constexpr int kSteps = 1000;             ///< 100 s
constexpr int kSubsteps = 10;            ///< RK4 substeps per period (h = 0.01 s)
constexpr int kTraceEvery = 10;          ///< one trace line per second
// The gates compile the vehicle files' trigger rule (filtered) and no other.
constexpr uuvtrack::TriggerRuleSet kRules =
    uuvtrack::kTriggerRules<uuvtrack::TriggerPolicy::kFiltered>;

/// The controller of an image with N thrusters: Controller<ThrusterIsmc, ThrusterOutput>;
/// the trigger mode and the saturation method are the setup's, chosen at run time.
template <int N>
struct Thrusters {
  static constexpr int kThrusters = N;
  using Setup = uuvtrack::ThrusterSetup<Scalar, N, kCurvePoints>;
  using Law = uuvtrack::ThrusterIsmc<Scalar, N>;
  using Controller = uuvtrack::ThrusterController<Law, N, kCurvePoints, kRules>;
  using Actuation = uuvtrack::AllocatedActuation<Scalar, N>;
  using VecN = typename Controller::Command;
  using VecU = Eigen::Matrix<Scalar, N, 1>;  ///< the N thrusts [N]

  /// Everything the controller is built from: the gains, the controller's model of the
  /// vehicle, the thrusters.
  struct Config {
    uuvtrack::ControllerParams<Scalar> controller;
    uuvtrack::GeneralVehicleParams<Scalar> vehicle;
    Setup thrusters;
  };
};

/// What a vehicle file's `controllers.edlismc` section and `thrusters` thresholds set over
/// ControllerParams' defaults (T = 0.1 s, tau_max = 200: the scenarios' control_period and
/// thrust_limit): the gains (location alpha1, alpha2, eps; speed alpha1, alpha2, eps; each
/// x y z phi theta psi), the filtered rule's time constant [s] and the per-thruster sigma
/// and xi [N]. Coupling measured, trigger.min_interval 0 (one period), scaling and the
/// per-thruster gate are every vehicle file's.
struct Tuning {
  float gains[6][6];
  float filter_time_constant;
  float sigma;
  float xi;
};

/// Sets `tuning` on c (thruster_image_setup.hpp, inlined into the vehicle's -Os
/// defaultConfig()).
template <int N>
inline void tune(typename Thrusters<N>::Config& c, const Tuning& tuning);

/// Builds the controller of a validated configuration in `slot` (placement new, no heap;
/// the model and the allocation in static storage). event_triggered: the per-thruster gate
/// (EDLISMC), otherwise every thruster gets its command at every sample (DLISMC).
template <int N>
typename Thrusters<N>::Controller& build(StaticInstance<typename Thrusters<N>::Controller>& slot,
                                         const typename Thrusters<N>::Config& c,
                                         bool event_triggered);

/// One control period (law, allocation, per-thruster gate): controller.update(). Out of
/// line, in the vehicle's -O2 step unit.
template <int N>
const typename Thrusters<N>::VecN& controllerStep(typename Thrusters<N>::Controller& controller,
                                                  float t, const Vec6& eta, const Vec6& nu,
                                                  const uuvtrack::Reference<float>& ref);

/// eta(0) = [0.5, 5.5, 1.5, 0.05, 0, 0.05], nu(0) = 0 (the helix scenarios: about 0.9 m and
/// 3 deg off the start of the path).
inline void initialState(Vec6& eta, Vec6& nu) {
  eta << Scalar(0.5), Scalar(5.5), Scalar(1.5), Scalar(0.05), Scalar(0), Scalar(0.05);
  nu.setZero();
}

/// tau_d(t) = [a_1 sin 0.6t, a_2 sin 0.5t, a_3 sin 0.4t, a_4 sin 0.45t, a_5 sin 0.3t,
/// a_6 sin 0.1t] (the paper's frequencies) with the vehicle's amplitudes V::kDisturbance.
template <class V>
Vec6 disturbance(Scalar t) {
  using std::sin;
  const Scalar* a = V::kDisturbance;
  Vec6 d;
  d << a[0] * sin(Scalar(0.6) * t), a[1] * sin(Scalar(0.5) * t), a[2] * sin(Scalar(0.4) * t),
      a[3] * sin(Scalar(0.45) * t), a[4] * sin(Scalar(0.3) * t), a[5] * sin(Scalar(0.1) * t);
  return d;
}

/// The helix of the scenarios: radius 5 m around (0, 0), 0.025 pi rad/s, depth
/// 1 + 0.125 t, level (phi_d = theta_d = 0), heading psi_d = 0.025 pi t. The files' omega,
/// phase, x_c, y_c, z0, phi, psi0 and psi_rate are HelixParams' defaults (the paper's).
inline uuvtrack::Reference<Scalar> reference(Scalar t) {
  uuvtrack::HelixParams<Scalar> helix{};
  helix.radius = Scalar(5);
  helix.climb_rate = Scalar(0.125);
  helix.theta = Scalar(0);
  return helix.evaluate(t);
}

/// The plant of vehicle V: eta_dot = J(eta) nu, nu_dot = M^-1 (B u + tau_d - C(nu) nu -
/// D(nu) nu - g(eta)) with the general model (the set the controller uses), driven by
/// B u_sent: within the T200's limits the simulator's thruster model gives back u itself
/// (ThrusterModel::command, then steadyThrust), and the presets have no spin-up lag.
/// Integrated over one control period with u held, classical RK4 (support/rk4_step.hpp)
/// with fixed substeps. Defined in thruster_image_setup.hpp (-Os: the plant is not budgeted).
template <class V>
class Plant {
 public:
  static constexpr int N = V::kThrusters;
  using VecU = typename Thrusters<N>::VecU;

  Plant(const uuvtrack::GeneralVehicleParams<Scalar>& vehicle,
        const uuvtrack::ThrusterConfig<Scalar, N>& thrusters);

  /// One control period from t0 [s] with the thrusts u [N] held: eta, nu advanced.
  void step(Scalar t0, const VecU& u, Vec6& eta, Vec6& nu) const;

 private:
  void derivative(Scalar t, const Vec6& tau, const Vec6& eta, const Vec6& nu, Vec6& eta_dot,
                  Vec6& nu_dot) const;

  Model model_;
  Eigen::Matrix<Scalar, 6, N> B_;
};

}  // namespace image
}  // namespace fw
