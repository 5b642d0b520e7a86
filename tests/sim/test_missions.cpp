// Missions beyond the paper: the lawnmower survey (scenarios/lawnmower.yaml, a waypoint
// reference) and the claims of its `claims:` block for EDLISMC (docs/simulator.md,
// "Lawnmower survey").
#include <catch2/catch.hpp>

#include <string>

#include "config/scenario.hpp"
#include "output/run_files.hpp"
#include "run/feasibility.hpp"
#include "run/run.hpp"
#include "run/sim_controller.hpp"

using namespace uuvtrack;
using namespace uuvtrack::sim;

TEST_CASE("missions: EDLISMC meets the lawnmower claims", "[sim][closed_loop][waypoints]") {
  const Scenario sc = loadScenario(std::string(UUVTRACK_SOURCE_DIR) + "/scenarios/lawnmower.yaml");
  REQUIRE(sc.has_claims);
  REQUIRE(sc.trajectory.type == TrajectoryType::kWaypoints);
  CHECK(sc.trajectory.waypoints.count == 10);
  CHECK(checkFeasibility(sc).empty());
  // The final window lies in the cruise of the last leg: a tracking figure.
  const auto& w = sc.trajectory.waypoints;
  double last_start = 0;
  for (int i = 0; i + 2 < w.count; ++i) last_start += w.leg(i).duration();
  const auto last = w.leg(w.count - 2);
  CHECK(sc.duration - kFinalWindow >= last_start + last.ramp);
  CHECK(sc.duration <= last_start + last.ramp + last.cruise);

  const RunResult r = runScenario(sc, ControllerKind::kEdlismc);
  REQUIRE(r.ok);
  for (const ErrorFigure f : kAllErrorFigures) {
    INFO(errorFigureName(f).key << ": final_max " << r.errors[f].final_max << " (claim "
                                << sc.claims[f] << ")");
    CHECK(r.errors[f].final_max <= sc.claims[f]);
  }
  // Event triggering transmits on every channel (the first sample always does) and less
  // than the time-triggered count on this mission too.
  int triggers = 0;
  for (int c : r.triggers) {
    CHECK(c >= 1);
    triggers += c;
  }
  CHECK(triggers < 6 * sc.samples);
}
