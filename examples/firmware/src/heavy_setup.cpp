// The one-time code of the 8-thruster examples: configuration, validation, construction
// (heavy_controller.hpp) and the instantiations of the skeleton's one-time code
// (thruster_image_setup.hpp: build(), the plant). Compiled with -Os
// (CMakeLists.txt): it runs once or is not budgeted, so it is built for size; the budgeted
// controller step stays in the -O2 translation units that call update().
#include "heavy_controller.hpp"
#include "thruster_image_setup.hpp"

namespace fw {
namespace heavy {

/// The configuration of scenarios/bluerov2_helix.yaml (the `controllers.edlismc` section and
/// the `thrusters` thresholds of its vehicle file; heavy_controller.hpp lists the numbers) over
/// ControllerParams' defaults (the shipped default: T = 0.1 s and tau_max = 200, the scenario's
/// control_period and thrust_limit), as the simulator's reader does.
Config defaultConfig() {
  static constexpr image::Tuning kTuning = {
      {{1.9f, 1.9f, 1.9f, 13.0f, 13.0f, 13.0f},            // location alpha1
       {0.456f, 0.456f, 0.456f, 10.304f, 3.904f, 4.647f},  // location alpha2
       {1.5f, 1.5f, 1.5f, 1.561f, 2.225f, 1.108f},         // location eps
       {1.0f, 1.0f, 1.0f, 1.0f, 1.0f, 1.0f},               // speed alpha1
       {2.963f, 3.135f, 3.565f, 4.256f, 2.318f, 2.817f},   // speed alpha2
       {1.088f, 1.398f, 1.331f, 6.349f, 6.519f, 5.998f}},  // speed eps
      0.034f,   // trigger.policy.filter_time_constant [s]
      0.02f,    // thrusters.sigma
      0.731f};  // thrusters.xi [N]
  // Aggregate initialisation from prvalues: the presets are built in place (no copies of
  // the kilobyte-sized parameter sets on the stack).
  Config c{uuvtrack::ControllerParams<float>{}, uuvtrack::bluerov2HeavyWu2018<float>(),
           uuvtrack::makeThrusterSetup(uuvtrack::bluerov2HeavyThrusters<float>(),
                                       uuvtrack::t200At16V<float>())};
  image::tune<kThrusters>(c, kTuning);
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

}  // namespace heavy

// The skeleton's one-time code for this vehicle, here at -Os.
namespace image {
template Thrusters<8>::Controller& build<8>(StaticInstance<Thrusters<8>::Controller>& slot,
                                            const Thrusters<8>::Config& c, bool event_triggered);
template class Plant<heavy::Vehicle>;
}  // namespace image
}  // namespace fw
