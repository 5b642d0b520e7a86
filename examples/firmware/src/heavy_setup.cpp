// The one-time code of the 8-thruster examples: configuration, validation, construction
// (heavy_controller.hpp) and the example's plant (heavy_helix.hpp). Compiled with -Os
// (CMakeLists.txt): it runs once or is not budgeted, so it is built for size; the budgeted
// controller step stays in the -O2 translation units that call update().
#include "heavy_controller.hpp"
#include "heavy_helix.hpp"
#include "rk4_step.hpp"

namespace fw {
namespace heavy {

/// The configuration of scenarios/bluerov2_helix.yaml (the `controllers.edlismc` section and
/// the `thrusters` thresholds of its vehicle file; heavy_controller.hpp lists the numbers) over
/// ControllerParams' defaults (the shipped default: T = 0.1 s and tau_max = 200, the scenario's
/// control_period and thrust_limit), as the simulator's reader does.
Config defaultConfig() {
  // Aggregate initialisation from prvalues: the presets are built in place (no copies of
  // the kilobyte-sized parameter sets on the stack).
  Config c{uuvtrack::ControllerParams<float>{}, uuvtrack::bluerov2HeavyWu2018<float>(),
           uuvtrack::makeThrusterSetup(uuvtrack::bluerov2HeavyThrusters<float>(),
                                       uuvtrack::t200At16V<float>())};
  // One table copied into the six vectors (smaller than 36 comma-initialised elements).
  static constexpr float kGains[6][6] = {
      {1.9f, 1.9f, 1.9f, 13.0f, 13.0f, 13.0f},            // location alpha1
      {0.456f, 0.456f, 0.456f, 10.304f, 3.904f, 4.647f},  // location alpha2
      {1.5f, 1.5f, 1.5f, 1.561f, 2.225f, 1.108f},         // location eps
      {1.0f, 1.0f, 1.0f, 1.0f, 1.0f, 1.0f},               // speed alpha1
      {2.963f, 3.135f, 3.565f, 4.256f, 2.318f, 2.817f},   // speed alpha2
      {1.088f, 1.398f, 1.331f, 6.349f, 6.519f, 5.998f}};  // speed eps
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
  c.controller.trigger.policy.filter_time_constant = 0.034f;
  c.thrusters.allocation = uuvtrack::SaturationMethod::kScale;
  c.thrusters.trigger = uuvtrack::ThrusterTrigger::kPerThruster;
  c.thrusters.sigma = 0.02f;
  c.thrusters.xi = 0.731f;
  return c;
}

/// The sections of ControllerParams that ThrusterIsmc and the per-thruster gate read,
/// described with the library's own ranges (ControllerParams::describe without `model`, the
/// paper's vehicle, which the general model replaces, and without the PID sections).
struct UsedControllerFields {
  using Scalar = float;
  const uuvtrack::ControllerParams<float>& p;

  template <class Self, class V>
  static void describe(Self& s, V& v) {
    using P = uuvtrack::ControllerParams<float>;
    v.number("period", s.p.period, P::periodSpec<float>());
    v.number("tau_max", s.p.tau_max, P::thrustLimitSpec<float>());
    v.number("cos_theta_min", s.p.cos_theta_min,
             uuvtrack::halfOpen("-", "gimbal-lock guard", 0.0f, 1.0f, true));
    v.section("ismc", s.p.ismc, "dual-loop ISMC");
    v.section("trigger", s.p.trigger, "event-trigger gate (min_interval and policy)");
  }
};

/// sigma and xi of ThrusterSetup, with the ranges of ThrusterSetup::describe.
struct UsedThrusterFields {
  using Scalar = float;
  const Setup& s;

  template <class Self, class V>
  static void describe(Self& t, V& v) {
    v.number("sigma", t.s.sigma,
             uuvtrack::halfOpen("-", "per-thruster relative trigger threshold", 0.0f, 1.0f, true));
    v.number("xi", t.s.xi, uuvtrack::nonNegative("N", "per-thruster absolute threshold", 1e6f));
  }
};

namespace {
uuvtrack::ValidationResult prefixed(const char* part, const uuvtrack::ValidationResult& inner) {
  uuvtrack::ValidationResult r = inner;
  uuvtrack::detail::FieldPath path;
  path.push(part);
  path.write(inner.field, r.field);
  return r;
}
}  // namespace

uuvtrack::ValidationResult validateTunable(const Config& c) {
  const UsedControllerFields used{c.controller};
  if (const auto r = uuvtrack::validateFields(used); !r.ok) return prefixed("controller", r);
  const UsedThrusterFields thr{c.thrusters};
  if (const auto r = uuvtrack::validateFields(thr); !r.ok) return prefixed("thrusters", r);
  if (!Controller::Output::Gate::carries(c.controller.trigger.policy.kind))
    return uuvtrack::ValidationResult::failure(
        "controller.trigger.policy.kind", "a rule this image does not compile (filtered only)");
  return uuvtrack::ValidationResult::success();
}

uuvtrack::ValidationResult validate(const Config& c) {
  if (const auto r = validateTunable(c); !r.ok) return r;
  if (const auto r = uuvtrack::validate(c.vehicle); !r.ok) return prefixed("vehicle", r);
  if (const auto r = uuvtrack::validate(c.thrusters); !r.ok) return prefixed("thrusters", r);
  return uuvtrack::ValidationResult::success();
}

/// Builds the controller of a validated configuration in `slot`. The law's parts (model,
/// actuation with its allocator) are built in static scratch storage first, so no
/// multi-kilobyte temporary is ever on the stack, and the law itself in place inside the
/// controller (Controller builds its law from the arguments after the setup: no copy).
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
             const uuvtrack::ThrusterConfig<Scalar, 8>& thrusters)
    : model_(vehicle), B_(thrusters.matrix()) {}

void Plant::step(Scalar t0, const Vec8& u, Vec6& eta, Vec6& nu) const {
  using Vec12 = Eigen::Matrix<Scalar, 12, 1>;
  const Vec6 tau = B_.lazyProduct(u);
  const Scalar h = kPeriod / Scalar(kSubsteps);
  const auto f = [&](Scalar t, const Vec12& x) {
    Vec12 x_dot;
    Vec6 eta_dot, nu_dot;
    derivative(t, tau, x.head<6>(), x.tail<6>(), eta_dot, nu_dot);
    x_dot.head<6>() = eta_dot;
    x_dot.tail<6>() = nu_dot;
    return x_dot;
  };
  Vec12 x;
  x.head<6>() = eta;
  x.tail<6>() = nu;
  for (int i = 0; i < kSubsteps; ++i) uuvtrack_support::rk4Step(f, t0 + Scalar(i) * h, h, x);
  eta = x.head<6>();
  nu = x.tail<6>();
}

void Plant::derivative(Scalar t, const Vec6& tau, const Vec6& eta, const Vec6& nu, Vec6& eta_dot,
                       Vec6& nu_dot) const {
  uuvtrack::etaDot(eta, nu, eta_dot);
  nu_dot = model_.accelerations(eta, nu, tau, disturbance(t));
}

}  // namespace heavy
}  // namespace fw
