#pragma once
// The checks the thruster firmware images (examples/firmware/src/thruster_image.hpp) share:
// an image's configuration, initial state, disturbance and reference against its scenario
// file, read with the simulator's reader (tests/sim/test_firmware_scenario.cpp for the
// BlueROV2 Heavy, tests/sim/test_bluerov2_std.cpp for the standard BlueROV2). Firmware
// numbers are compared in float, its scalar: float(file value) == firmware value.
#include <catch2/catch.hpp>

#include <algorithm>

#include "config/scenario.hpp"
#include "thruster_image.hpp"

namespace fw_checks {

/// The six entries of a double vector of the file, each rounded to float, against the
/// firmware's float vector: equal bit for bit.
inline void checkSame(const char* what, const uuvtrack::Vector6<double>& file,
                      const uuvtrack::Vector6<float>& fw) {
  INFO(what << ": file " << file.transpose() << ", firmware " << fw.transpose());
  CHECK(file.cast<float>() == fw);
}

/// The image's configuration c against the file's `controllers.edlismc` section (the parts
/// the controller reads) and its thrusters' trigger, method, thresholds and lag.
template <class Config>
void checkConfig(const uuvtrack::sim::Scenario& sc, const Config& c) {
  REQUIRE(sc.has_thrusters);
  const uuvtrack::ControllerParams<double>& file =
      sc.controller(uuvtrack::ControllerKind::kEdlismc);
  const uuvtrack::ControllerParams<float>& p = c.controller;
  CHECK(static_cast<float>(file.period) == p.period);
  CHECK(static_cast<float>(file.tau_max) == p.tau_max);
  CHECK(static_cast<float>(file.cos_theta_min) == p.cos_theta_min);
  checkSame("location.alpha1", file.ismc.location.alpha1, p.ismc.location.alpha1);
  checkSame("location.alpha2", file.ismc.location.alpha2, p.ismc.location.alpha2);
  checkSame("location.eps", file.ismc.location.eps, p.ismc.location.eps);
  checkSame("speed.alpha1", file.ismc.speed.alpha1, p.ismc.speed.alpha1);
  checkSame("speed.alpha2", file.ismc.speed.alpha2, p.ismc.speed.alpha2);
  checkSame("speed.eps", file.ismc.speed.eps, p.ismc.speed.eps);
  CHECK(file.ismc.compensate_reaction_torque == p.ismc.compensate_reaction_torque);
  CHECK(file.ismc.nu_d_dot == p.ismc.nu_d_dot);
  CHECK(file.ismc.coupling == p.ismc.coupling);
  CHECK(file.ismc.anti_windup == p.ismc.anti_windup);
  // The trigger: the per-thruster gate reads min_interval and the policy (the per-DoF sigma
  // and xi are not used with trigger: per_thruster); the images compile the filtered rule.
  CHECK(static_cast<float>(file.trigger.min_interval) == p.trigger.min_interval);
  CHECK(file.trigger.policy.kind == uuvtrack::TriggerPolicy::kFiltered);
  CHECK(file.trigger.policy.kind == p.trigger.policy.kind);
  CHECK(static_cast<float>(file.trigger.policy.filter_time_constant) ==
        p.trigger.policy.filter_time_constant);
  CHECK(static_cast<float>(file.trigger.policy.theta) == p.trigger.policy.theta);
  CHECK(static_cast<float>(file.trigger.policy.lambda) == p.trigger.policy.lambda);
  // The thrusters: the vehicle file's thresholds and method.
  CHECK(sc.thrusters.count == c.thrusters.count);
  CHECK(sc.thrusters.trigger == c.thrusters.trigger);
  CHECK(sc.thrusters.allocation == c.thrusters.allocation);
  CHECK(static_cast<float>(sc.thrusters.sigma) == c.thrusters.sigma);
  CHECK(static_cast<float>(sc.thrusters.xi) == c.thrusters.xi);
  for (int k = 0; k < sc.thrusters.count; ++k)
    CHECK(sc.thrusters[k].model.time_constant == 0.0);  // the firmware plant has no lag
}

/// The image's initial state, disturbance (of vehicle V) and helix against the file's.
template <class V>
void checkMission(const uuvtrack::sim::Scenario& sc) {
  using namespace uuvtrack;
  using namespace uuvtrack::sim;
  fw::image::Vec6 eta, nu;
  fw::image::initialState(eta, nu);
  checkSame("eta0", sc.eta0, eta);
  checkSame("nu0", sc.nu0, nu);
  CHECK(static_cast<float>(sc.control_period) == fw::image::kPeriod);
  CHECK(sc.samples == fw::image::kSteps);
  CHECK(sc.current.type == CurrentKind::kNone);  // no current (the firmware plant has none)
  CHECK(!sc.has_sensors);                        // exact measurements
  REQUIRE(sc.trajectory.type == TrajectoryType::kHelix);
  // Sampled over the run: the firmware's float disturbance and reference against the file's
  // double ones, to float rounding of the arguments (t up to 100 s).
  double max_d = 0, max_ref = 0;
  for (int k = 0; k <= fw::image::kSteps; k += 7) {
    const float t = static_cast<float>(k) * fw::image::kPeriod;
    const Vector6<double> d_file = sc.disturbance.evaluate(static_cast<double>(t));
    const Vector6<double> d_fw = fw::image::disturbance<V>(t).template cast<double>();
    max_d = std::max(max_d, (d_file - d_fw).cwiseAbs().maxCoeff());
    const Reference<double> r_file = sc.trajectory.evaluate(static_cast<double>(t));
    const Reference<float> r_fw = fw::image::reference(t);
    max_ref = std::max(max_ref, (r_file.eta_d - r_fw.eta_d.cast<double>()).cwiseAbs().maxCoeff());
    max_ref =
        std::max(max_ref, (r_file.eta_d_dot - r_fw.eta_d_dot.cast<double>()).cwiseAbs().maxCoeff());
    max_ref = std::max(max_ref,
                       (r_file.eta_d_ddot - r_fw.eta_d_ddot.cast<double>()).cwiseAbs().maxCoeff());
  }
  INFO("max |d_file - d_fw| = " << max_d << ", max |ref_file - ref_fw| = " << max_ref);
  // Bound: float's relative rounding (6e-8) of an argument up to 60 rad, times an amplitude
  // up to 5 N, is 2e-5 N; positions up to 14 m and the helix's phase up to 8 rad give a few
  // 1e-6 m. 1e-4 leaves a factor 5 over the larger.
  CHECK(max_d <= 1e-4);
  CHECK(max_ref <= 1e-4);
}

}  // namespace fw_checks
