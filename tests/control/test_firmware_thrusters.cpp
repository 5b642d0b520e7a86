// The 8-thruster firmware controller (examples/firmware/src/heavy_controller.hpp) on the host:
// its configuration is valid in full (the image validates only what a caller may change),
// the image's construction (fw::heavy::build: the law built in place from parts in static
// storage) gives the numbers of makeThrusterIsmc bit for bit, and its float step follows the
// double one within float tolerance over a few seconds of a closed loop.
#include <cmath>
#include <cstring>

#include <catch2/catch.hpp>

#include "heavy_controller.hpp"
#include "uuvtrack/control/thruster_controller.hpp"
#include "uuvtrack/core/describe.hpp"
#include "uuvtrack/dynamics/general_model.hpp"
#include "uuvtrack/dynamics/presets/bluerov2_heavy.hpp"
#include "uuvtrack/guidance/trajectory.hpp"
#include "uuvtrack/kinematics/euler_zyx.hpp"

namespace {

using namespace uuvtrack;

/// The firmware configuration in scalar S (float values, cast: the same numbers).
template <class S>
struct Cast {
  ControllerParams<S> params;
  GeneralVehicleParams<S> vehicle;
  ThrusterSetup<S, 8, 14> setup;
};

template <class S>
Cast<S> castConfig(const fw::heavy::Config& c) {
  Cast<S> r;
  r.params = castParams<ControllerParams, S>(c.controller);
  r.vehicle = castParams<GeneralVehicleParams, S>(c.vehicle);
  r.setup = makeThrusterSetup(bluerov2HeavyThrusters<S>(), t200At16V<S>());
  r.setup.allocation = c.thrusters.allocation;
  r.setup.trigger = c.thrusters.trigger;
  r.setup.sigma = S(c.thrusters.sigma);
  r.setup.xi = S(c.thrusters.xi);
  return r;
}

template <class S>
ThrusterController<ThrusterIsmc<S, 8>, 8, 14> make(const Cast<S>& c, bool event_triggered) {
  return makeThrusterIsmc(c.params, c.vehicle, c.setup, event_triggered);
}

Reference<double> helixRef(double t) {
  HelixParams<double> h{};
  h.radius = 5;
  h.climb_rate = 0.125;
  h.theta = 0;
  return h.evaluate(t);
}

}  // namespace

TEST_CASE("Firmware thrusters: the configuration is valid in full", "[control][firmware]") {
  const fw::heavy::Config c = fw::heavy::defaultConfig();
  const ValidationResult full = fw::heavy::validate(c);
  INFO(full.field);
  CHECK(full.ok);
  CHECK(fw::heavy::validateTunable(c).ok);
  // The image runs the per-thruster gate with direction-preserving scaling.
  CHECK(c.thrusters.trigger == ThrusterTrigger::kPerThruster);
  CHECK(c.thrusters.allocation == SaturationMethod::kScale);
  // A bad tunable field is named with its prefix.
  fw::heavy::Config bad = c;
  bad.thrusters.sigma = 1.5f;
  const ValidationResult r = fw::heavy::validateTunable(bad);
  CHECK_FALSE(r.ok);
  CHECK(std::strcmp(r.field, "thrusters.sigma") == 0);
  bad = c;
  bad.controller.ismc.location.alpha1(4) = 0.0f;
  CHECK(std::strcmp(fw::heavy::validate(bad).field, "controller.ismc.location.alpha1") == 0);
  // The image compiles the filtered rule only: another policy is refused, by name.
  bad = c;
  bad.controller.trigger.policy.kind = TriggerPolicy::kConfirmed;
  CHECK(std::strcmp(fw::heavy::validateTunable(bad).field, "controller.trigger.policy.kind") == 0);
  bad.controller.trigger.policy.kind = TriggerPolicy::kStatic;
  CHECK(fw::heavy::validateTunable(bad).ok);
}

TEST_CASE("Firmware thrusters: float step follows double, the image's build equals the factory",
          "[control][firmware]") {
  const fw::heavy::Config c = fw::heavy::defaultConfig();
  const Cast<double> cd = castConfig<double>(c);
  const Cast<float> cf = castConfig<float>(c);
  // Time-triggered (DLISMC: every thruster every sample, so the gate's last-bit decisions
  // cannot make float and double send different commands) and event-triggered (compared
  // before the gate, u_computed).
  for (bool event_triggered : {false, true}) {
    auto dbl = make<double>(cd, event_triggered);
    auto flt = make<float>(cf, event_triggered);
    fw::StaticInstance<fw::heavy::Controller> slot;
    fw::heavy::Controller& image = fw::heavy::build(slot, c, event_triggered);
    const GeneralModel<double> plant(cd.vehicle);
    const auto B = cd.setup.matrix();
    Vector6<double> eta, nu = Vector6<double>::Zero();
    eta << 0.5, 5.5, 1.5, 0.05, 0, 0.05;
    double max_du = 0, max_u = 0;
    for (int k = 0; k < 50; ++k) {  // 5 s at 10 Hz
      const double t = 0.1 * k;
      const Reference<double> ref = helixRef(t);
      const auto u = dbl.update(t, eta, nu, ref);
      Reference<float> ref_f;
      ref_f.eta_d = ref.eta_d.cast<float>();
      ref_f.eta_d_dot = ref.eta_d_dot.cast<float>();
      ref_f.eta_d_ddot = ref.eta_d_ddot.cast<float>();
      const auto u_f =
          flt.update(static_cast<float>(t), eta.cast<float>(), nu.cast<float>(), ref_f);
      // Bit for bit: the image's construction is the factory's controller.
      CHECK(image.update(static_cast<float>(t), eta.cast<float>(), nu.cast<float>(), ref_f) == u_f);
      CHECK(image.outputStatus().sent == flt.outputStatus().sent);
      const Eigen::Matrix<double, 8, 1> uc = dbl.outputStatus().u_computed;
      const Eigen::Matrix<double, 8, 1> ucf = flt.outputStatus().u_computed.cast<double>();
      max_du = std::max(max_du, (uc - ucf).cwiseAbs().maxCoeff());
      max_u = std::max(max_u, uc.cwiseAbs().maxCoeff());
      // The double closed loop: the plant driven by B u_sent (Euler, 1 ms).
      const Vector6<double> tau = B * u;
      for (int n = 0; n < 100; ++n) {
        Vector6<double> eta_dot;
        etaDot(eta, nu, eta_dot);
        const Vector6<double> nu_dot =
            plant.accelerations(eta, nu, tau, Vector6<double>::Zero().eval());
        eta += 1e-3 * eta_dot;
        nu += 1e-3 * nu_dot;
      }
    }
    INFO("event_triggered " << event_triggered << ": max |u_float - u_double| = " << max_du
                            << " N of max |u| = " << max_u << " N");
    CHECK(max_u > 1.0);                     // the thrusters do work
    CHECK(max_du <= 1e-4 * (1.0 + max_u));  // float rounding of the allocation and the loops
  }
}
