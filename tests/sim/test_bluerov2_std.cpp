// The standard BlueROV2: the C++ preset (uuvtrack/dynamics/presets/bluerov2.hpp) holds the
// numbers of vehicles/bluerov2.yaml as the simulator reads them, and the firmware image
// uuvtrack_fw_std6 (examples/firmware/src/std6_controller.hpp, thruster_image.hpp) runs the
// controller of scenarios/bluerov2_std_helix.yaml: its configuration, initial state,
// disturbance and reference are the file's. Firmware numbers are compared in float, its
// scalar: float(file value) == firmware value.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <string>

#include "config/scenario.hpp"
#include "firmware_image_checks.hpp"
#include "std6_controller.hpp"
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

using fw_checks::checkSame;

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
  const fw::std6::Config c = fw::std6::defaultConfig();
  fw_checks::checkConfig(sc, c);
  // The thrusters beyond the shared checks: the vehicle file's mask and geometry.
  for (int j = 0; j < 6; ++j) CHECK(sc.thrusters.actuated[j] == c.thrusters.actuated[j]);
  const Eigen::Matrix<float, 6, 6> B_file = sc.thrusters.matrix().leftCols<6>().cast<float>();
  CHECK((B_file - c.thrusters.matrix()).cwiseAbs().maxCoeff() < 1e-6f);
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
  fw_checks::checkMission<fw::std6::Vehicle>(sc);
}
