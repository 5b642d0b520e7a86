// Vehicles in files (vehicles/*.yaml) and the simulator's general model with thrusters: the
// files agree with the C++ presets, their errors name the vehicle file, the thruster lag is
// integrated exactly, and a run reports per-thruster statistics.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "config/scenario.hpp"
#include "output/run_files.hpp"
#include "plant/plant.hpp"
#include "run/run.hpp"
#include "run/sim_controller.hpp"
#include "scenario_support.hpp"
#include "uuvtrack/dynamics/presets/bluerov2_heavy.hpp"

using namespace uuvtrack;
using namespace uuvtrack::sim;
using Catch::Matchers::Contains;

namespace {

namespace fs = std::filesystem;
const fs::path kRoot = UUVTRACK_SOURCE_DIR;

// A scenario text that names a vehicle file (absolute path) plus `extra` keys.
std::string scenarioWith(const fs::path& vehicle, const std::string& extra = "") {
  return "name: t\nduration: 2\ncontrol_period: 0.1\ntrajectory:\n  type: setpoint\n"
         "  pose: [0, 0, 1, 0, 0, 0]\nvehicle_file: " +
         vehicle.string() + "\n" + extra;
}

std::string errorOf(const std::string& text) { return uuvtrack_test::scenarioError(text); }

// A temporary vehicle file (removed by the destructor).
struct TempFile {
  fs::path path;
  TempFile(const std::string& name, const std::string& text)
      : path(fs::temp_directory_path() / name) {
    std::ofstream(path) << text;
  }
  ~TempFile() {
    std::error_code ec;
    fs::remove(path, ec);
  }
};

}  // namespace

TEST_CASE("vehicles/bluerov2_heavy.yaml holds the C++ presets' numbers", "[sim][vehicle]") {
  const Scenario sc = parseScenario(scenarioWith(kRoot / "vehicles/bluerov2_heavy.yaml"), "s.yaml");
  REQUIRE(sc.vehicle_model == VehicleModelKind::kGeneral);
  REQUIRE(sc.has_thrusters);
  const auto preset = bluerov2HeavyWu2018<double>();
  const GeneralModel<double> file_model(sc.general_plant), preset_model(preset);
  CHECK((file_model.M() - preset_model.M()).cwiseAbs().maxCoeff() < 1e-12);
  CHECK((file_model.Dlin() - preset_model.Dlin()).cwiseAbs().maxCoeff() < 1e-12);
  CHECK((sc.general_plant.quadratic_damping - preset.quadratic_damping).cwiseAbs().maxCoeff() <
        1e-12);
  CHECK(sc.general_plant.W == preset.W);
  CHECK(sc.general_plant.B == preset.B);
  CHECK(sc.general_plant.zb == preset.zb);  // [vb]: CB 1 cm above CG
  REQUIRE(sc.thrusters.count == 8);
  const Eigen::Matrix<double, 6, 8> B_file = sc.thrusters.matrix().leftCols<8>();
  const auto B_preset = bluerov2HeavyThrusters<double>().matrix();
  CHECK((B_file - B_preset).cwiseAbs().maxCoeff() < 1e-12);
  CHECK(sc.thrusters.matrix().rightCols<8>().norm() == 0);  // no thruster beyond the list
  const auto t200 = t200At16V<double>();
  for (int k = 0; k < 8; ++k) {
    const auto& m = sc.thrusters[k].model;
    REQUIRE(m.points == 14);
    for (std::size_t i = 0; i < 14; ++i) {
      CHECK(m.curve[i].command == t200.curve[i].command);
      CHECK(std::abs(m.curve[i].thrust - t200.curve[i].thrust) < 1e-12);
    }
    CHECK(std::abs(m.forward_limit - t200.forward_limit) < 1e-12);
    CHECK(std::abs(m.reverse_limit - t200.reverse_limit) < 1e-12);
    CHECK(m.dead_band == t200.dead_band);
  }
  // The controllers' model defaults to the plant's.
  CHECK((GeneralModel<double>(sc.general_controller_model).M() - file_model.M()).norm() == 0);
}

TEST_CASE("vehicles/paper_table1.yaml is Table 1 (the VehicleParams defaults)", "[sim][vehicle]") {
  const Scenario sc = parseScenario(scenarioWith(kRoot / "vehicles/paper_table1.yaml"), "s.yaml");
  CHECK(sc.vehicle_model == VehicleModelKind::kPaper);
  CHECK_FALSE(sc.has_thrusters);
  const VehicleParams<double> d;
  const Model<double> a(sc.plant), b(d);
  CHECK((a.M() - b.M()).norm() == 0);
  CHECK(sc.plant.dt1 == d.dt1);
  CHECK(sc.plant.d2 == d.d2);
  CHECK(sc.plant.KQ == d.KQ);
  CHECK(sc.plant.coriolis_factor == d.coriolis_factor);
  CHECK(sc.plant.reaction_torque == d.reaction_torque);
}

TEST_CASE("Vehicle files: the scenario overrides, errors name the vehicle file", "[sim][vehicle]") {
  // An override in the scenario wins over the file.
  const Scenario sc =
      parseScenario(scenarioWith(kRoot / "vehicles/bluerov2_heavy.yaml",
                                 "general_vehicle:\n  m: 14\nthrusters:\n  sigma: 0.3\n"),
                    "s.yaml");
  CHECK(sc.general_plant.m == 14);
  CHECK(sc.general_plant.Ix == Approx(0.16));  // still the file's
  CHECK(sc.thrusters.sigma == 0.3);

  // A bad value inside the vehicle file: its own name and line.
  const TempFile bad("uuvtrack_bad_vehicle.yaml",
                     "vehicle_model: general\n"
                     "general_vehicle:\n"
                     "  preset: bluerov2_heavy\n"
                     "  m: -3\n");
  const std::string e = errorOf(scenarioWith(bad.path));
  CHECK_THAT(e, Contains(bad.path.string() + ":4: key 'general_vehicle.m'"));
  CHECK_THAT(e, Contains("must be > 0"));

  // A cross-field failure of a value set in the vehicle file, reported there.
  const TempFile asym("uuvtrack_asym_vehicle.yaml",
                      "vehicle_model: general\n"
                      "general_vehicle:\n"
                      "  preset: bluerov2_heavy\n"
                      "  added_mass:\n"
                      "    row1: [5.5, 1, 0, 0, 0, 0]\n");
  CHECK_THAT(errorOf(scenarioWith(asym.path)), Contains(asym.path.string() + ":4:"));
  CHECK_THAT(errorOf(scenarioWith(asym.path)), Contains("symmetric"));
  // An inertia that is not positive definite: the product of inertia that makes it so, at
  // its line in the vehicle file (not line 1 and the added mass).
  const TempFile inertia("uuvtrack_inertia_vehicle.yaml",
                         "vehicle_model: general\n"
                         "general_vehicle:\n"
                         "  preset: bluerov2_heavy\n"
                         "  Ixz: -0.17\n");
  CHECK_THAT(errorOf(scenarioWith(inertia.path)),
             Contains(inertia.path.string() +
                      ":4: key 'general_vehicle.Ixz': product of inertia too large for its "
                      "moments: Ixz^2 must be < Ix Iz"));

  // Unknown keys, a missing file, and sections of the other model.
  const TempFile unknown("uuvtrack_unknown_vehicle.yaml", "vehicle_model: general\nwheels: 4\n");
  CHECK_THAT(errorOf(scenarioWith(unknown.path)), Contains(":2: key 'wheels': unknown key"));
  CHECK_THAT(errorOf(scenarioWith(kRoot / "vehicles/none.yaml")),
             Contains("cannot open the vehicle file"));
  CHECK_THAT(errorOf(scenarioWith(kRoot / "vehicles/bluerov2_heavy.yaml", "vehicle:\n  m0: 3\n")),
             Contains("key 'vehicle': not used with vehicle_model: general"));
  CHECK_THAT(errorOf(scenarioWith(kRoot / "vehicles/paper_table1.yaml",
                                  "thrusters:\n  preset: bluerov2_heavy\n")),
             Contains("key 'thrusters': not used with vehicle_model: paper"));
  // A thruster geometry that cannot produce every force.
  CHECK_THAT(errorOf(scenarioWith(kRoot / "vehicles/bluerov2_heavy.yaml",
                                  "thrusters:\n  count: 4\n  list:\n"
                                  "    - {x: 1, y: 1, dx: 1}\n    - {x: 1, y: -1, dx: 1}\n"
                                  "    - {x: -1, y: 1, dx: 1}\n    - {x: -1, y: -1, dx: 1}\n")),
             Contains("cannot produce every actuated force"));
}

TEST_CASE("Dump of a vehicle-file scenario reads back to the same run", "[sim][vehicle]") {
  const Scenario a = loadScenario((kRoot / "scenarios/bluerov2_helix.yaml").string());
  const Scenario b = parseScenario(dumpScenario(a), "dump.yaml");
  CHECK(b.vehicle_model == VehicleModelKind::kGeneral);
  CHECK(b.has_thrusters);
  CHECK(b.vehicle_file.empty());  // the dump holds the values, not the file name
  RunOptions o;
  o.keep_rows = false;
  const RunResult ra = runScenario(a, ControllerKind::kEdlismc, o);
  const RunResult rb = runScenario(b, ControllerKind::kEdlismc, o);
  CHECK(ra.thruster_commands == rb.thruster_commands);
  CHECK(ra.final_state == rb.final_state);
}

TEST_CASE("Plant: the thruster spin-up transient is b exp(-(t - t0) / T)", "[sim][vehicle]") {
  PlantVehicle v;
  v.kind = VehicleModelKind::kGeneral;
  v.general = bluerov2HeavyWu2018<double>();
  PlantRhs rhs(v, Disturbance{}, 1e-3);
  Vector6<double> b;
  b << 4, -2, 1, 0.5, -0.25, 0.125;
  const double t0 = 3, tc = 0.2;
  rhs.addTransient(b, t0, tc);
  CHECK((rhs.transientAt(t0) - b).norm() < 1e-15);
  CHECK((rhs.transientAt(t0 + tc) - b * std::exp(-1.0)).norm() < 1e-14);
  // The acceleration it adds is M^-1 b at t0 (the state at rest, level).
  const Vector12<double> x = Vector12<double>::Zero();
  Vector12<double> with, without;
  RhsFlags flags;
  const Vector6<double> tau = Vector6<double>::Zero();
  REQUIRE(rhs.exact(t0, x.data(), with.data(), tau, flags) == 0);
  rhs.clearTransient();
  REQUIRE(rhs.exact(t0, x.data(), without.data(), tau, flags) == 0);
  const Vector6<double> added = (with - without).tail<6>();
  const Vector6<double> expected = rhs.generalModel().solveM(b);
  CHECK((added - expected).norm() < 1e-12 * (1 + expected.norm()));
}

TEST_CASE("A thruster run: summary and CSV carry the per-thruster figures", "[sim][vehicle]") {
  Scenario sc = loadScenario((kRoot / "scenarios/bluerov2_helix.yaml").string());
  sc.duration = 5;
  sc.samples = 50;
  const RunResult run = runScenario(sc, ControllerKind::kEdlismc);
  REQUIRE(run.ok);
  REQUIRE(run.has_thrusters);
  int sent = 0;
  for (const SampleRow& r : run.rows)
    for (bool b : r.thruster_sent) sent += b ? 1 : 0;
  int total = 0;
  for (int c : run.thruster_commands) total += c;
  CHECK(total == sent);
  CHECK(total >= 8);  // the first sample sends every thruster
  CHECK(total <= 8 * 50);
  for (const SampleRow& r : run.rows)
    for (double u : r.u_sent) {
      CHECK(u <= sc.thrusters[0].model.forward_limit + 1e-9);
      CHECK(u >= -sc.thrusters[0].model.reverse_limit - 1e-9);
    }
  const auto j = summaryJson(sc, run);
  REQUIRE(j.contains("thrusters"));
  CHECK(j["thrusters"]["count"] == 8);
  CHECK(j["thrusters"]["triggers"].size() == 8);
  CHECK(j["thrusters"]["saturated_fraction"].size() == 8);
  CHECK(j["thrusters"]["command_fraction"].get<double>() == Approx(total / 400.0));
  const std::string header = csvHeader(8);
  CHECK_THAT(header, Contains(",u1[N],"));
  CHECK_THAT(header, Contains(",thrust8[N],"));
  CHECK_THAT(header, Contains(",trig_t8"));
  // Time constant: the plant's thrust lags the command by exp(-T / tc) per period.
  Scenario lag = sc;
  for (int i = 0; i < lag.thrusters.count; ++i) lag.thrusters[i].model.time_constant = 0.1;
  const RunResult rl = runScenario(lag, ControllerKind::kDlismc);
  REQUIRE(rl.ok);
  const SampleRow& r1 = rl.rows[1];
  const SampleRow& r0 = rl.rows[0];
  // thrust(t1) = ss(u0) + (thrust(t0) - ss(u0)) e^-1 with thrust(t0) = 0 and ss(u0) = u0
  // (inside the table, the inverse curve and the curve cancel).
  for (std::size_t i = 0; i < 8; ++i)
    CHECK(r1.thrust[i] == Approx(r0.u_sent[i] * (1 - std::exp(-1.0))).margin(1e-9));
}

TEST_CASE("BlueROV2 scenarios: claims from DLISMC, EDLISMC tracks with few commands",
          "[sim][vehicle]") {
  // Every scenarios/bluerov2_*.yaml (the Heavy's and the standard vehicle's): the claims are
  // at most twice what the time-triggered DLISMC reaches on the file (scripts/derive_claims.py;
  // the ctest scenario_claims_fresh checks they are current), so DLISMC meets them. EDLISMC,
  // with the same gains, tracks position and linear velocity within them with at most a
  // quarter of the thruster commands; its attitude figures do not yet meet them (the hold
  // ripple, docs/vehicles.md).
  int files = 0;
  for (const auto& entry : fs::directory_iterator(kRoot / "scenarios")) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("bluerov2_", 0) != 0) continue;
    ++files;
    const Scenario sc = loadScenario(entry.path().string());
    REQUIRE(sc.has_claims);
    RunOptions o;
    o.keep_rows = false;
    const RunResult d = runScenario(sc, ControllerKind::kDlismc, o);
    const RunResult e = runScenario(sc, ControllerKind::kEdlismc, o);
    INFO(name);
    REQUIRE(d.ok);
    REQUIRE(e.ok);
    CHECK(withinClaims(d.errors, sc.claims));
    for (const ErrorFigure f : kAllErrorFigures)  // the stated margin: at most 2x DLISMC
      CHECK(sc.claims[f] <= 2 * d.errors[f].final_max * (1 + 1e-12));
    CHECK(e.errors[ErrorFigure::kPosition].final_max <= sc.claims[ErrorFigure::kPosition]);
    CHECK(e.errors[ErrorFigure::kLinearVelocity].final_max <=
          sc.claims[ErrorFigure::kLinearVelocity]);
    const double fraction = e.thrusterCommandFraction();
    CHECK(fraction <= 0.25);
    // The gate works: more than the first sample's commands (it sends every thruster),
    // not a stuck or silent controller.
    CHECK(fraction > 1.0 / static_cast<double>(sc.samples));
  }
  CHECK(files >= 5);
}

TEST_CASE("BlueROV2 Heavy: the righting moment makes EDLISMC's commands robust to round-off",
          "[sim][vehicle]") {
  // With CG and CB at one point a 1e-13 rad pitch grew to 7.6e-3 rad through the Munk
  // moment and the thruster command count doubled with round-off. With the CB of
  // vehicles/bluerov2_heavy.yaml ([vb]) a 1e-9 rad pitch seed moves it by at most 5 %.
  for (const char* file : {"bluerov2_helix.yaml", "bluerov2_sine.yaml", "bluerov2_station.yaml"}) {
    const Scenario sc = loadScenario((kRoot / "scenarios" / file).string());
    Scenario seeded = sc;
    seeded.eta0(4) += 1e-9;
    RunOptions o;
    o.keep_rows = false;
    const RunResult a = runScenario(sc, ControllerKind::kEdlismc, o);
    const RunResult b = runScenario(seeded, ControllerKind::kEdlismc, o);
    REQUIRE(a.ok);
    REQUIRE(b.ok);
    INFO(file << ": " << a.thrusterCommandFraction() << " vs " << b.thrusterCommandFraction());
    CHECK(std::abs(b.thrusterCommandFraction() / a.thrusterCommandFraction() - 1) <= 0.05);
  }
}

TEST_CASE("A vehicle file carries the gains tuned for it, default gains are flagged",
          "[sim][vehicle]") {
  // The Heavy's scenarios give no `controllers:` of their own: they run the vehicle file's.
  const Scenario helix = loadScenario((kRoot / "scenarios/bluerov2_helix.yaml").string());
  const Scenario bare =
      parseScenario(scenarioWith(kRoot / "vehicles/bluerov2_heavy.yaml"), "s.yaml");
  for (ControllerKind kind : kAllControllers) {
    const ControllerParams<double>& a = helix.controller(kind);
    const ControllerParams<double>& b = bare.controller(kind);
    CHECK(a.ismc.location.alpha1 == b.ismc.location.alpha1);
    CHECK(a.ismc.speed.eps == b.ismc.speed.eps);
    CHECK(a.pid.kp == b.pid.kp);
    CHECK(a.dlpid.kp_speed == b.dlpid.kp_speed);
    // Not the repository's defaults (made for the paper's 125 kg vehicle), in the gains the
    // kind runs.
    const ControllerParams<double> d = defaultControllerParams<double>(kind);
    if (kind == ControllerKind::kPid)
      CHECK(b.pid.kp != d.pid.kp);
    else if (kind == ControllerKind::kDlpid)
      CHECK(b.dlpid.kp_speed != d.dlpid.kp_speed);
    else
      CHECK(b.ismc.location.alpha1 != d.ismc.location.alpha1);
  }
  CHECK(bare.warnings.empty());
  CHECK(helix.warnings.empty());
  // A scenario's own section still overrides the vehicle's values, key by key.
  const Scenario over =
      parseScenario(scenarioWith(kRoot / "vehicles/bluerov2_heavy.yaml",
                                 "controllers:\n  dlismc:\n    location:\n      eps: 2\n"),
                    "s.yaml");
  CHECK(over.controller(ControllerKind::kDlismc).ismc.location.eps(0) == 2);
  CHECK(over.controller(ControllerKind::kDlismc).ismc.speed.eps ==
        bare.controller(ControllerKind::kDlismc).ismc.speed.eps);
  // A general vehicle whose files give no gains runs the defaults, with a warning per kind.
  const Scenario none = parseScenario(
      "name: t\nduration: 2\ncontrol_period: 0.1\ntrajectory:\n  type: setpoint\n"
      "  pose: [0, 0, 1, 0, 0, 0]\nvehicle_model: general\n"
      "general_vehicle:\n  preset: bluerov2_heavy\n",
      "s.yaml");
  REQUIRE(none.warnings.size() == 4);
  CHECK_THAT(none.warnings[0], Contains("controllers.edlismc: no gains for this vehicle"));
}

TEST_CASE("A scenario that names a vehicle file and no controllers tracks with its gains",
          "[sim][vehicle]") {
  // Per vehicle with tuned gains, a bare scenario (the vehicle file, a station-keeping
  // mission of its own and the tuned station scenario's disturbance, no `controllers:`)
  // runs the file's gains, and every kind ends within twice the final position error it
  // reaches on the tuned scenario.
  struct Case {
    const char* vehicle;
    const char* tuned;
  };
  for (const Case c : {Case{"bluerov2_heavy.yaml", "bluerov2_station.yaml"},
                       Case{"bluerov2.yaml", "bluerov2_std_station.yaml"}}) {
    const Scenario tuned = loadScenario((kRoot / "scenarios" / c.tuned).string());
    Scenario bare = parseScenario(
        "name: bare\nduration: 60\ncontrol_period: 0.1\n"
        "initial_state:\n  eta: [0.3, 0.2, 1.2, 0, 0, 0.2]\n"
        "trajectory:\n  type: setpoint\n  pose: [-0.2, 0.5, 1.8, 0, 0, -pi/3]\n"
        "vehicle_file: " +
            (kRoot / "vehicles" / c.vehicle).string() + "\n",
        "bare.yaml");
    REQUIRE(bare.warnings.empty());  // no "no gains for this vehicle"
    bare.disturbance = tuned.disturbance;
    RunOptions o;
    o.keep_rows = false;
    for (const ControllerKind kind : kAllControllers) {
      INFO(c.vehicle << ", " << controllerKindName(kind));
      const RunResult a = runScenario(tuned, kind, o);
      const RunResult b = runScenario(bare, kind, o);
      REQUIRE(a.ok);
      REQUIRE(b.ok);
      INFO("final position error: tuned scenario " << a.errors[ErrorFigure::kPosition].final_max
                                                   << " m, bare "
                                                   << b.errors[ErrorFigure::kPosition].final_max);
      CHECK(b.errors[ErrorFigure::kPosition].final_max <=
            2 * a.errors[ErrorFigure::kPosition].final_max);
    }
  }
}
