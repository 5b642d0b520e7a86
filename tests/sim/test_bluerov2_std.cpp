// The standard BlueROV2: the C++ preset (uuvtrack/dynamics/presets/bluerov2.hpp) holds the
// numbers of vehicles/bluerov2.yaml as the simulator reads them, and the firmware image
// uuvtrack_fw_std6 (examples/firmware/src/std6_controller.hpp, std6_helix.hpp) runs the
// controller of scenarios/bluerov2_std_helix.yaml: its configuration, initial state,
// disturbance and reference are the file's. Firmware numbers are compared in float, its
// scalar: float(file value) == firmware value.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <string>

#include "config/scenario.hpp"
#include "std6_controller.hpp"
#include "std6_helix.hpp"
#include "uuvtrack/control/controller_validation.hpp"
#include "uuvtrack/dynamics/presets/bluerov2.hpp"

using namespace uuvtrack;
using namespace uuvtrack::sim;

namespace {

const std::filesystem::path kRoot = UUVTRACK_SOURCE_DIR;

Scenario vehicleOnly() {
  const std::string text =
      "name: t\nduration: 2\ncontrol_period: 0.1\ntrajectory:\n  type: setpoint\n"
      "  pose: [0, 0, 1, 0, 0, 0]\nvehicle_file: " +
      (kRoot / "vehicles/bluerov2.yaml").string() + "\n";
  return parseScenario(text, "s.yaml");
}

void checkSame(const char* what, const Vector6<double>& file, const Vector6<float>& fw) {
  INFO(what << ": file " << file.transpose() << ", firmware " << fw.transpose());
  CHECK(file.cast<float>() == fw);
}

}  // namespace

TEST_CASE("vehicles/bluerov2.yaml holds the standard BlueROV2 preset's numbers",
          "[sim][vehicle][bluerov2]") {
  const Scenario sc = vehicleOnly();
  REQUIRE(sc.vehicle_model == VehicleModelKind::kGeneral);
  REQUIRE(sc.has_thrusters);
  const auto preset = bluerov2Std<double>();
  const GeneralModel<double> file_model(sc.general_plant), preset_model(preset);
  CHECK((file_model.M() - preset_model.M()).cwiseAbs().maxCoeff() < 1e-12);
  CHECK((file_model.Dlin() - preset_model.Dlin()).cwiseAbs().maxCoeff() < 1e-12);
  CHECK((sc.general_plant.quadratic_damping - preset.quadratic_damping).cwiseAbs().maxCoeff() <
        1e-12);
  CHECK(sc.general_plant.m == preset.m);
  CHECK(sc.general_plant.W == preset.W);
  CHECK(sc.general_plant.B == preset.B);
  CHECK(sc.general_plant.xg == preset.xg);
  CHECK(sc.general_plant.yg == preset.yg);
  CHECK(sc.general_plant.zg == preset.zg);
  CHECK(sc.general_plant.xb == preset.xb);
  CHECK(sc.general_plant.yb == preset.yb);
  CHECK(sc.general_plant.zb == preset.zb);
  CHECK(sc.general_plant.coriolis_form == preset.coriolis_form);
  // The restoring forces agree at a tilted pose (weight, buoyancy and both centres).
  Vector6<double> eta;
  eta << 0, 0, 1, 0.2, -0.3, 0.1;
  CHECK((file_model.restoring(eta) - preset_model.restoring(eta)).cwiseAbs().maxCoeff() < 1e-12);

  REQUIRE(sc.thrusters.count == 6);
  const Eigen::Matrix<double, 6, 6> B_file = sc.thrusters.matrix().leftCols<6>();
  const auto B_preset = bluerov2StdThrusters<double>().matrix();
  CHECK((B_file - B_preset).cwiseAbs().maxCoeff() < 1e-12);
  CHECK(sc.thrusters.matrix().rightCols<10>().norm() == 0);  // no thruster beyond the list
  CHECK(B_preset.row(4).norm() < 1e-12);                     // no pitch moment
  const ActuatedDofs actuated = bluerov2StdActuated();
  for (int j = 0; j < 6; ++j) CHECK(sc.thrusters.actuated[j] == actuated[j]);
  CHECK_FALSE(actuated[4]);
  const auto t200 = t200At16V<double>();
  for (int k = 0; k < 6; ++k) {
    const auto& m = sc.thrusters[k].model;
    REQUIRE(m.points == 14);
    for (std::size_t i = 0; i < 14; ++i) {
      CHECK(m.curve[i].command == t200.curve[i].command);
      CHECK(std::abs(m.curve[i].thrust - t200.curve[i].thrust) < 1e-12);
    }
    CHECK(std::abs(m.forward_limit - t200.forward_limit) < 1e-12);
    CHECK(std::abs(m.reverse_limit - t200.reverse_limit) < 1e-12);
    CHECK(m.dead_band == t200.dead_band);
    CHECK(m.neutral == t200.neutral);
    CHECK(m.time_constant == t200.time_constant);
  }
}

TEST_CASE("Firmware std6: the configuration is scenarios/bluerov2_std_helix.yaml's",
          "[sim][firmware][bluerov2]") {
  const Scenario sc = loadScenario((kRoot / "scenarios/bluerov2_std_helix.yaml").string());
  REQUIRE(sc.has_thrusters);
  const ControllerParams<double>& file = sc.controller(ControllerKind::kEdlismc);
  const fw::std6::Config c = fw::std6::defaultConfig();
  const ControllerParams<float>& p = c.controller;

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
  CHECK(static_cast<float>(file.trigger.min_interval) == p.trigger.min_interval);
  CHECK(file.trigger.policy.kind == p.trigger.policy.kind);
  CHECK(static_cast<float>(file.trigger.policy.filter_time_constant) ==
        p.trigger.policy.filter_time_constant);
  CHECK(static_cast<float>(file.trigger.policy.theta) == p.trigger.policy.theta);
  CHECK(static_cast<float>(file.trigger.policy.lambda) == p.trigger.policy.lambda);
  // The thrusters: the vehicle file's thresholds, method, mask and geometry.
  CHECK(sc.thrusters.count == c.thrusters.count);
  CHECK(sc.thrusters.trigger == c.thrusters.trigger);
  CHECK(sc.thrusters.allocation == c.thrusters.allocation);
  CHECK(static_cast<float>(sc.thrusters.sigma) == c.thrusters.sigma);
  CHECK(static_cast<float>(sc.thrusters.xi) == c.thrusters.xi);
  for (int j = 0; j < 6; ++j) CHECK(sc.thrusters.actuated[j] == c.thrusters.actuated[j]);
  const Eigen::Matrix<float, 6, 6> B_file = sc.thrusters.matrix().leftCols<6>().cast<float>();
  CHECK((B_file - c.thrusters.matrix()).cwiseAbs().maxCoeff() < 1e-6f);
  for (int k = 0; k < 6; ++k) CHECK(sc.thrusters[k].model.time_constant == 0.0);  // no lag
  // The controller's model is the plant's (the file has no separate controller model).
  const GeneralModel<double> file_model(sc.general_controller_model);
  const GeneralModel<float> fw_model(c.vehicle);
  CHECK((file_model.M().cast<float>() - fw_model.M()).cwiseAbs().maxCoeff() < 1e-5f);
  CHECK((file_model.Dlin().cast<float>() - fw_model.Dlin()).cwiseAbs().maxCoeff() < 1e-6f);
  // The image runs the preset without validating it at run time: valid in full here.
  const ValidationResult vc = uuvtrack::validate(c.controller);
  INFO("controller: " << vc.field);
  CHECK(vc.ok);
  const ValidationResult vv = uuvtrack::validate(c.vehicle);
  INFO("vehicle: " << vv.field);
  CHECK(vv.ok);
  const ValidationResult vt = uuvtrack::validate(c.thrusters);
  INFO("thrusters: " << vt.field);
  CHECK(vt.ok);
}

TEST_CASE("Firmware std6: initial state, disturbance and helix are the scenario's",
          "[sim][firmware][bluerov2]") {
  const Scenario sc = loadScenario((kRoot / "scenarios/bluerov2_std_helix.yaml").string());
  fw::std6::Vec6 eta, nu;
  fw::std6::initialState(eta, nu);
  checkSame("eta0", sc.eta0, eta);
  checkSame("nu0", sc.nu0, nu);
  CHECK(static_cast<float>(sc.control_period) == fw::std6::kPeriod);
  CHECK(sc.samples == fw::std6::kSteps);
  CHECK(sc.current.type == CurrentKind::kNone);  // the firmware plant has no current
  CHECK(!sc.has_sensors);                        // exact measurements
  REQUIRE(sc.trajectory.type == TrajectoryType::kHelix);
  double max_d = 0, max_ref = 0;
  for (int k = 0; k <= fw::std6::kSteps; k += 7) {
    const float t = static_cast<float>(k) * fw::std6::kPeriod;
    const Vector6<double> d_file = sc.disturbance.evaluate(static_cast<double>(t));
    const Vector6<double> d_fw = fw::std6::disturbance(t).cast<double>();
    max_d = std::max(max_d, (d_file - d_fw).cwiseAbs().maxCoeff());
    const Reference<double> r_file = sc.trajectory.evaluate(static_cast<double>(t));
    const Reference<float> r_fw = fw::std6::reference(t);
    max_ref = std::max(max_ref, (r_file.eta_d - r_fw.eta_d.cast<double>()).cwiseAbs().maxCoeff());
    max_ref =
        std::max(max_ref, (r_file.eta_d_dot - r_fw.eta_d_dot.cast<double>()).cwiseAbs().maxCoeff());
    max_ref = std::max(max_ref,
                       (r_file.eta_d_ddot - r_fw.eta_d_ddot.cast<double>()).cwiseAbs().maxCoeff());
  }
  INFO("max |d_file - d_fw| = " << max_d << ", max |ref_file - ref_fw| = " << max_ref);
  // Bound as in test_firmware_scenario.cpp: float rounding of arguments up to 60 rad times
  // amplitudes up to 5 N is 2e-5; 1e-4 leaves a factor 5.
  CHECK(max_d <= 1e-4);
  CHECK(max_ref <= 1e-4);
}
