// The 8-thruster firmware example (examples/firmware/src/heavy_controller.hpp, thruster_image.hpp)
// runs the controller of scenarios/bluerov2_helix.yaml: its configuration, initial state,
// disturbance and reference are the file's, read with the simulator's scenario reader. Each
// number is compared in float, the firmware's scalar: float(file value) == firmware value.
#include <catch2/catch.hpp>

#include <filesystem>

#include "config/scenario.hpp"
#include "firmware_image_checks.hpp"
#include "heavy_controller.hpp"

using namespace uuvtrack;
using namespace uuvtrack::sim;

TEST_CASE("Firmware thrusters: the configuration is scenarios/bluerov2_helix.yaml's",
          "[sim][firmware]") {
  const Scenario sc = loadScenario(
      (std::filesystem::path(UUVTRACK_SOURCE_DIR) / "scenarios/bluerov2_helix.yaml").string());
  fw_checks::checkConfig(sc, fw::heavy::defaultConfig());
}

TEST_CASE("Firmware thrusters: initial state, disturbance and helix are the scenario's",
          "[sim][firmware]") {
  const Scenario sc = loadScenario(
      (std::filesystem::path(UUVTRACK_SOURCE_DIR) / "scenarios/bluerov2_helix.yaml").string());
  fw_checks::checkMission<fw::heavy::Vehicle>(sc);
}
