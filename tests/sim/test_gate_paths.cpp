// The six-channel event-trigger gate means the same on every path of the simulator: the
// paper's model (KindController), the general model without thrusters (Controller<the
// general-model DualLoopIsmc, ForceOutput>) and the per-DoF gate of ThrusterOutput all
// build their gate with makeDofGate() (control/controller_gate.hpp). Checked here by the
// one rule that used to differ between them: the policy's limit events.
#include <catch2/catch.hpp>

#include <string>

#include "config/scenario.hpp"
#include "output/run_files.hpp"
#include "run/run.hpp"
#include "run/sim_controller.hpp"
#include "uuvtrack/dynamics/presets/paper_table1.hpp"

using namespace uuvtrack;
using namespace uuvtrack::sim;

namespace {

const std::string kRoot = UUVTRACK_SOURCE_DIR;

int totalTriggers(const RunResult& r) {
  int n = 0;
  for (int c : r.triggers) n += c;
  return n;
}

// EDLISMC's updates on `sc` with the trigger's limit events on and off.
std::pair<int, int> updatesWithAndWithoutLimitEvents(Scenario sc) {
  RunOptions options;
  options.keep_rows = false;
  auto& trigger = sc.controllers[static_cast<std::size_t>(ControllerKind::kEdlismc)].trigger;
  trigger.policy.event_at_limit = true;
  const RunResult with = runScenario(sc, ControllerKind::kEdlismc, options);
  trigger.policy.event_at_limit = false;
  const RunResult without = runScenario(sc, ControllerKind::kEdlismc, options);
  REQUIRE(with.ok);
  REQUIRE(without.ok);
  return {totalTriggers(with), totalTriggers(without)};
}

}  // namespace

TEST_CASE("event_at_limit acts on the paper model and on the general model alike",
          "[sim][trigger]") {
  // Scenario 1 starts 10 m off the helix: the law sits at the thrust limit for seconds, so
  // the limit events fire on any path that has them.
  const Scenario paper = loadScenario(kRoot + "/scenarios/scenario1.yaml");
  REQUIRE(paper.vehicle_model == VehicleModelKind::kPaper);
  const auto [paper_with, paper_without] = updatesWithAndWithoutLimitEvents(paper);
  CHECK(paper_with != paper_without);

  // The same vehicle in Fossen's general model, no thrusters: the six-channel gate of the
  // general-model law. Its limit events must act too (they were dropped on this path).
  Scenario general = paper;
  general.vehicle_model = VehicleModelKind::kGeneral;
  general.general_plant = paperTable1General<double>();
  general.general_controller_model = general.general_plant;
  const auto [general_with, general_without] = updatesWithAndWithoutLimitEvents(general);
  CHECK(general_with != general_without);
}
