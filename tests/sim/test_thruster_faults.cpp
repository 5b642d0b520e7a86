// Thruster faults of a scenario (`faults:`): the plant applies dead / stuck / fraction from
// `from`; a told controller redistributes and sends the dead nothing, an untold one goes on
// commanding it; bad entries are refused at their keys; the dump reads back; summary.json
// lists the faults as applied.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <string>

#include "config/scenario.hpp"
#include "output/run_files.hpp"
#include "run/run.hpp"
#include "scenario_support.hpp"

using namespace uuvtrack;
using namespace uuvtrack::sim;
using Catch::Matchers::Contains;

namespace {

namespace fs = std::filesystem;
const fs::path kRoot = UUVTRACK_SOURCE_DIR;

// The BlueROV2 station-keeping scenario shortened to 10 s, with one fault.
Scenario stationWith(int thruster, FaultKind kind, double from, bool told, double fraction = 0.5) {
  Scenario sc = loadScenario((kRoot / "scenarios/bluerov2_station.yaml").string());
  sc.duration = 10;
  sc.samples = 100;
  sc.fault_count = 1;
  ThrusterFault& f = sc.faults[0];
  f.thruster = thruster;
  f.kind = kind;
  f.from = from;
  f.told = told;
  f.fraction = fraction;
  return sc;
}

RunResult runRows(const Scenario& sc, ControllerKind kind = ControllerKind::kDlismc) {
  RunOptions o;
  o.keep_rows = true;
  const RunResult r = runScenario(sc, kind, o);
  REQUIRE(r.ok);
  REQUIRE(r.faults.size() == 1);
  return r;
}

// A scenario text on the Heavy's vehicle file with `extra` keys.
std::string heavyWith(const std::string& extra) {
  return "name: t\nduration: 10\ncontrol_period: 0.1\ntrajectory:\n  type: setpoint\n"
         "  pose: [0, 0, 1, 0, 0, 0]\nvehicle_file: " +
         (kRoot / "vehicles/bluerov2_heavy.yaml").string() + "\n" + extra;
}

std::string errorOf(const std::string& text) { return uuvtrack_test::scenarioError(text); }

}  // namespace

TEST_CASE("Faults: the plant applies dead, stuck and fraction from `from`", "[sim][faults]") {
  const double from = 4.0;
  const std::size_t i = 2;  // thruster 3 (horizontal)
  SECTION("dead") {
    const RunResult r = runRows(stationWith(3, FaultKind::kDead, from, false));
    CHECK(r.faults[0].applied == Approx(from));
    bool used_before = false;
    for (const SampleRow& row : r.rows) {
      if (row.t < from - 1e-9)
        used_before = used_before || row.thrust[i] != 0.0;
      else
        CHECK(row.thrust[i] == 0.0);
    }
    CHECK(used_before);
  }
  SECTION("stuck") {
    const RunResult r = runRows(stationWith(3, FaultKind::kStuck, from, false));
    const double held = r.faults[0].stuck_thrust;
    CHECK(held != 0.0);
    for (const SampleRow& row : r.rows)
      if (row.t >= from - 1e-9) CHECK(row.thrust[i] == held);
  }
  SECTION("fraction") {
    // The T200s have no lag: the thrust at a sample is the steady thrust of the previous
    // sample's command (within the dead band of 0.39 N), times the fraction after `from`.
    const RunResult r = runRows(stationWith(3, FaultKind::kFraction, from, false, 0.3));
    int checked = 0;
    for (std::size_t k = 1; k < r.rows.size(); ++k) {
      const double u = r.rows[k - 1].u_sent[i];
      if (std::abs(u) < 1.0) continue;
      const double gain = r.rows[k - 1].t >= from - 1e-9 ? 0.3 : 1.0;
      CHECK(std::abs(r.rows[k].thrust[i] - gain * u) <= gain * 0.4 + 1e-6 * std::abs(u));
      ++checked;
    }
    CHECK(checked > 20);
  }
}

TEST_CASE("Faults: told, the dead thruster is sent nothing, untold, it is still commanded",
          "[sim][faults]") {
  const double from = 4.0;
  const std::size_t i = 0;
  const RunResult told = runRows(stationWith(1, FaultKind::kDead, from, true));
  const RunResult untold = runRows(stationWith(1, FaultKind::kDead, from, false));
  // DLISMC sends every thruster every sample: told, thruster 1 gets the 40 samples before
  // the fault only; untold, all 100.
  CHECK(told.thruster_commands[i] == 40);
  CHECK(untold.thruster_commands[i] == 100);
  CHECK(told.thruster_commands[1] == 100);
  for (const SampleRow& row : told.rows)
    if (row.t >= from - 1e-9) {
      CHECK(row.u_sent[i] == 0.0);
      CHECK_FALSE(row.thruster_sent[i]);
    }
  bool commanded = false;
  for (const SampleRow& row : untold.rows)
    if (row.t >= from - 1e-9) commanded = commanded || row.u_sent[i] != 0.0;
  CHECK(commanded);
  CHECK(told.out_of_service_slots == 60);
  CHECK(untold.out_of_service_slots == 0);
  // 40 + 7 x 100 commands: all of the 800 - 60 slots in service, 92.5 % of all 800.
  CHECK(told.inServiceCommandFraction() == Approx(1.0));
  CHECK(told.thrusterCommandFraction() == Approx(740.0 / 800.0));
  CHECK(told.warnings.empty());
  // Told, the others make up for it: the pose error at the end stays at the healthy run's
  // order (the remaining thrusters span surge, sway and yaw).
  Scenario healthy = stationWith(1, FaultKind::kDead, from, true);
  healthy.fault_count = 0;
  RunOptions o;
  const RunResult h = runScenario(healthy, ControllerKind::kDlismc, o);
  CHECK(told.errors[ErrorFigure::kPosition].final_max <=
        2 * h.errors[ErrorFigure::kPosition].final_max + 1e-3);
}

TEST_CASE("Faults: thrusters that cannot produce the actuated DoFs give a warning",
          "[sim][faults]") {
  Scenario sc = stationWith(1, FaultKind::kDead, 2.0, true);
  sc.fault_count = 4;  // every horizontal thruster dead: no surge, sway or yaw
  for (int k = 1; k < 4; ++k) {
    sc.faults[static_cast<std::size_t>(k)] = sc.faults[0];
    sc.faults[static_cast<std::size_t>(k)].thruster = k + 1;
  }
  RunOptions o;
  const RunResult r = runScenario(sc, ControllerKind::kDlismc, o);
  REQUIRE(r.ok);
  REQUIRE(r.faults.size() == 4);
  // One horizontal thruster lost: the other three still span surge, sway and yaw; from the
  // second on they do not, and each such fault is reported.
  CHECK(r.faults[0].full_rank);
  for (std::size_t k = 1; k < 4; ++k) CHECK_FALSE(r.faults[k].full_rank);
  REQUIRE(r.warnings.size() == 3);
  CHECK_THAT(r.warnings[0], Contains("thruster 2") && Contains("cannot produce"));
  CHECK_THAT(r.warnings[2], Contains("thruster 4") && Contains("cannot produce"));
  for (int t = 0; t < 4; ++t) CHECK(r.thruster_commands[static_cast<std::size_t>(t)] == 20);
}

TEST_CASE("Faults: bad entries are refused at their keys", "[sim][faults]") {
  CHECK(errorOf(heavyWith("faults:\n  - {thruster: 1, from: 5}\n")).empty());
  CHECK_THAT(errorOf(heavyWith("faults:\n  - {thruster: 0, from: 5}\n")),
             Contains("faults[0].thruster") && Contains(">= 1"));
  CHECK_THAT(errorOf(heavyWith("faults:\n  - {thruster: 9, from: 5}\n")),
             Contains("faults[0].thruster") && Contains("thrusters.count"));
  CHECK_THAT(errorOf(heavyWith("faults:\n  - {from: 5}\n")),
             Contains("faults[0].thruster") && Contains("required"));
  CHECK_THAT(errorOf(heavyWith("faults:\n  - {thruster: 2, kind: fraction, fraction: 1.5}\n")),
             Contains("faults[0].fraction"));
  CHECK_THAT(errorOf(heavyWith("faults:\n  - {thruster: 2, kind: fraction}\n")),
             Contains("faults[0].kind") && Contains("needs `fraction`"));
  CHECK_THAT(errorOf(heavyWith("faults:\n  - {thruster: 2, fraction: 0.5}\n")),
             Contains("faults[0].fraction") && Contains("only with kind: fraction"));
  CHECK_THAT(errorOf(heavyWith("faults:\n  - {thruster: 2, kind: broken}\n")),
             Contains("faults[0].kind"));
  CHECK_THAT(errorOf(heavyWith("faults:\n  - {thruster: 2, from: 10}\n")),
             Contains("faults[0].from") && Contains("end of the run"));
  CHECK_THAT(errorOf(heavyWith("faults:\n  - {thruster: 2}\n  - {thruster: 2, from: 3}\n")),
             Contains("faults[1].thruster") && Contains("already has a fault"));
  CHECK_THAT(errorOf(heavyWith("faults:\n  - {thruster: 2, colour: red}\n")),
             Contains("faults[0].colour") && Contains("unknown key"));
  // A paper vehicle has no thrusters to fail.
  const std::string paper =
      "name: t\nduration: 10\ncontrol_period: 0.1\ntrajectory:\n  type: setpoint\n"
      "  pose: [0, 0, 1, 0, 0, 0]\nfaults:\n  - {thruster: 1, from: 5}\n";
  CHECK_THAT(errorOf(paper), Contains("key 'faults'") && Contains("need thrusters"));
}

TEST_CASE("Faults: the dump reads back, summary.json lists them as applied", "[sim][faults]") {
  const Scenario sc = loadScenario((kRoot / "scenarios/bluerov2_fault.yaml").string());
  REQUIRE(sc.fault_count == 1);
  Scenario with_more = sc;
  with_more.fault_count = 3;
  with_more.faults[1] = sc.faults[0];
  with_more.faults[1].thruster = 6;
  with_more.faults[1].kind = FaultKind::kFraction;
  with_more.faults[1].fraction = 0.25;
  with_more.faults[1].told = false;
  with_more.faults[2] = sc.faults[0];
  with_more.faults[2].thruster = 7;
  with_more.faults[2].kind = FaultKind::kStuck;
  with_more.faults[2].from = 20;
  const std::string text = dumpScenario(with_more);
  const Scenario back = parseScenario(text, "dump.yaml");
  REQUIRE(back.fault_count == 3);
  for (std::size_t k = 0; k < 3; ++k) {
    INFO("fault " << k);
    CHECK(back.faults[k].thruster == with_more.faults[k].thruster);
    CHECK(back.faults[k].from == with_more.faults[k].from);
    CHECK(back.faults[k].kind == with_more.faults[k].kind);
    CHECK(back.faults[k].told == with_more.faults[k].told);
    if (back.faults[k].kind == FaultKind::kFraction)
      CHECK(back.faults[k].fraction == with_more.faults[k].fraction);
  }
  CHECK(dumpScenarioJson(back) == dumpScenarioJson(with_more));

  Scenario short_run = with_more;
  short_run.duration = 60;
  short_run.samples = 600;
  RunOptions o;
  o.keep_rows = false;
  const RunResult r = runScenario(short_run, ControllerKind::kEdlismc, o);
  REQUIRE(r.ok);
  const auto j = summaryJson(short_run, r);
  const auto& faults = j["thrusters"]["faults"];
  REQUIRE(faults.size() == 3);
  CHECK(faults[0]["thruster"] == 1);
  CHECK(faults[0]["kind"] == "dead");
  CHECK(faults[0]["applied_s"].get<double>() >= faults[0]["from_s"].get<double>());
  CHECK(faults[1]["kind"] == "fraction");
  CHECK(faults[1]["fraction"] == 0.25);
  CHECK(faults[1]["told"] == false);
  CHECK(faults[2]["kind"] == "stuck");
  CHECK(faults[2].contains("stuck_thrust_n"));
  CHECK(j["thrusters"].contains("command_fraction_in_service"));
}

TEST_CASE("Faults: told, the errors meet the claims, untold, the same fault is worse",
          "[sim][faults]") {
  // scenarios/bluerov2_fault.yaml (told) and bluerov2_fault_untold.yaml: one fault, the
  // switch `told` the only difference. Told, the allocation redistributes over the three
  // horizontal thrusters that remain and the time-triggered laws meet the file's claims
  // (twice DLISMC's figures on it, scripts/derive_claims.py); EDLISMC meets its position and
  // linear-velocity claims (its attitude ripple misses the others, docs/vehicles.md).
  // Untold, the allocation goes on using thruster 1's column: every law ends at least 1.5
  // times the told run's final position error, and the time-triggered ones miss a claim of
  // the told file.
  const Scenario told = loadScenario((kRoot / "scenarios/bluerov2_fault.yaml").string());
  const Scenario untold = loadScenario((kRoot / "scenarios/bluerov2_fault_untold.yaml").string());
  REQUIRE(told.fault_count == 1);
  REQUIRE(untold.fault_count == 1);
  REQUIRE(told.has_claims);
  CHECK(told.faults[0].told);
  CHECK_FALSE(untold.faults[0].told);
  // The same fault, mission and gains otherwise.
  CHECK(untold.faults[0].thruster == told.faults[0].thruster);
  CHECK(untold.faults[0].kind == told.faults[0].kind);
  CHECK(untold.faults[0].from == told.faults[0].from);
  CHECK(untold.duration == told.duration);
  CHECK(untold.eta0 == told.eta0);
  RunOptions o;
  o.keep_rows = false;
  for (const ControllerKind kind : kAllControllers) {
    const RunResult a = runScenario(told, kind, o);
    const RunResult b = runScenario(untold, kind, o);
    INFO(controllerKindName(kind));
    REQUIRE(a.ok);
    REQUIRE(b.ok);
    const double pos_told = a.errors[ErrorFigure::kPosition].final_max;
    const double pos_untold = b.errors[ErrorFigure::kPosition].final_max;
    INFO("final position error told " << pos_told << " m, untold " << pos_untold << " m");
    if (kind == ControllerKind::kEdlismc) {
      CHECK(pos_told <= told.claims[ErrorFigure::kPosition]);
      CHECK(a.errors[ErrorFigure::kLinearVelocity].final_max <=
            told.claims[ErrorFigure::kLinearVelocity]);
    } else {
      CHECK(withinClaims(a.errors, told.claims));
      CHECK_FALSE(withinClaims(b.errors, told.claims));
    }
    CHECK(pos_untold >= 1.5 * pos_told);
  }
}

TEST_CASE("Faults: told, the allocation keeps the direction of a request it must shorten",
          "[sim][faults]") {
  // Thruster 1 dead from the start, the controller told, and the vehicle 1 m further off
  // than the station scenario's start: PID asks more surge and sway than the three
  // horizontal thrusters that remain give. The allocation (`scale`) shortens the request
  // and keeps its direction: B u = s tau with 0 < s <= 1, the dead thruster gets nothing,
  // every limit holds.
  Scenario sc = stationWith(1, FaultKind::kDead, 0.0, true);
  sc.eta0(0) -= 1.0;
  sc.eta0(1) += 1.0;
  const RunResult r = runRows(sc, ControllerKind::kPid);
  CHECK(r.faults[0].full_rank);
  int shortened = 0;
  for (const SampleRow& row : r.rows) {
    INFO("t = " << row.t);
    CHECK(row.u_sent[0] == 0.0);
    const double asked = row.tau_computed.norm();
    const double given = row.tau_sent.norm();
    if (asked < 1e-9) continue;
    CHECK(row.tau_sent.dot(row.tau_computed) >= (1 - 1e-9) * asked * given);
    CHECK(given <= asked * (1 + 1e-9));
    if (given < 0.99 * asked) ++shortened;
    for (int i = 0; i < sc.thrusters.count; ++i) {
      const auto& m = sc.thrusters[i].model;
      CHECK(row.u_sent[static_cast<std::size_t>(i)] <= m.forward_limit * (1 + 1e-9));
      CHECK(row.u_sent[static_cast<std::size_t>(i)] >= -m.reverse_limit * (1 + 1e-9));
    }
  }
  // The case is exercised: some samples ask more than the thrusters give.
  CHECK(shortened > 0);
}
