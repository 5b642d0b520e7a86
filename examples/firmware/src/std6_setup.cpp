// The one-time code of the standard BlueROV2 image: configuration and construction
// (std6_controller.hpp) and the image's plant (std6_helix.hpp). Compiled with -Os
// (CMakeLists.txt): it runs once or is not budgeted; the budgeted step is in std6_step.cpp.
#include "rk4_step.hpp"
#include "std6_controller.hpp"
#include "std6_helix.hpp"

namespace fw {
namespace std6 {

/// The configuration of scenarios/bluerov2_std_helix.yaml over ControllerParams' defaults,
/// as the simulator's reader builds it: the vehicle file's `controllers.edlismc` section and
/// its `thrusters` (six T200s, pitch passive, scaling, per-thruster gate, sigma, xi).
Config defaultConfig() {
  // The presets built in place (no copies of the parameter sets on the stack).
  Config c{uuvtrack::ControllerParams<float>{}, uuvtrack::bluerov2Std<float>(),
           uuvtrack::makeThrusterSetup(uuvtrack::bluerov2StdThrusters<float>(),
                                       uuvtrack::t200At16V<float>())};
  // vehicles/bluerov2.yaml `controllers.edlismc` (searched for this vehicle,
  // docs/lab/bluerov2-gains.md).
  static constexpr float kGains[6][6] = {
      {1.9f, 1.9f, 1.9f, 13.0f, 13.0f, 13.0f},            // location alpha1
      {0.456f, 0.456f, 0.456f, 10.3f, 3.904f, 4.647f},    // location alpha2
      {1.5f, 1.5f, 1.5f, 1.973f, 2.225f, 1.108f},         // location eps
      {1.0f, 1.0f, 1.0f, 1.0f, 1.0f, 1.0f},               // speed alpha1
      {2.7f, 2.856f, 3.248f, 3.947f, 2.318f, 2.533f},     // speed alpha2
      {1.088f, 1.398f, 1.331f, 6.349f, 6.519f, 5.967f}};  // speed eps
  using Gains = Eigen::Map<const uuvtrack::Vector6<float>>;
  uuvtrack::DualLoopIsmcParams<float>& g = c.controller.ismc;
  g.location.alpha1 = Gains(kGains[0]);
  g.location.alpha2 = Gains(kGains[1]);
  g.location.eps = Gains(kGains[2]);
  g.speed.alpha1 = Gains(kGains[3]);
  g.speed.alpha2 = Gains(kGains[4]);
  g.speed.eps = Gains(kGains[5]);
  g.coupling = uuvtrack::CouplingAcceleration::kMeasured;  // the file's `coupling: measured`
  // trigger.min_interval: 0, ControllerParams' default (the file's).
  c.controller.trigger.policy.kind = uuvtrack::TriggerPolicy::kFiltered;
  c.controller.trigger.policy.filter_time_constant = 0.02355f;
  c.thrusters.actuated = uuvtrack::bluerov2StdActuated();  // `actuated: {theta: false}`
  c.thrusters.allocation = uuvtrack::SaturationMethod::kScale;
  c.thrusters.trigger = uuvtrack::ThrusterTrigger::kPerThruster;
  c.thrusters.sigma = 0.01f;
  c.thrusters.xi = 0.911f;
  return c;
}

/// As heavy::build(): the law's parts in static scratch storage, then the controller with
/// its law in place (no multi-kilobyte temporary on the stack).
Controller& build(StaticInstance<Controller>& slot, const Config& c, bool event_triggered) {
  static StaticInstance<Model> model;  // trivial: zero-initialised, no guard, no destructor
  static StaticInstance<uuvtrack::Allocator<float, kThrusters>> allocator;
  static StaticInstance<Actuation> actuation;
  model.emplace(c.vehicle);
  allocator.emplaceFrom([&] { return c.thrusters.allocator(); });
  actuation.emplace(allocator.get(), c.controller.tau_max, c.thrusters.allocation);
  return slot.emplace(c.controller, c.thrusters, event_triggered, model.get(), actuation.get());
}

Plant::Plant(const uuvtrack::GeneralVehicleParams<Scalar>& vehicle,
             const uuvtrack::ThrusterConfig<Scalar, 6>& thrusters)
    : model_(vehicle), B_(thrusters.matrix()) {}

void Plant::step(Scalar t0, const Vec6u& u, Vec6& eta, Vec6& nu) const {
  using Vec12 = Eigen::Matrix<Scalar, 12, 1>;
  const Vec6 tau = B_.lazyProduct(u);
  const Scalar h = kPeriod / Scalar(kSubsteps);
  const auto f = [&](Scalar t, const Vec12& x) {
    Vec12 x_dot;
    const Vec6 e = x.head<6>(), n = x.tail<6>();
    Vec6 eta_dot;
    uuvtrack::etaDot(e, n, eta_dot);
    x_dot.head<6>() = eta_dot;
    x_dot.tail<6>() = model_.accelerations(e, n, tau, disturbance(t));
    return x_dot;
  };
  Vec12 x;
  x.head<6>() = eta;
  x.tail<6>() = nu;
  for (int i = 0; i < kSubsteps; ++i) uuvtrack_support::rk4Step(f, t0 + Scalar(i) * h, h, x);
  eta = x.head<6>();
  nu = x.tail<6>();
}

}  // namespace std6
}  // namespace fw
