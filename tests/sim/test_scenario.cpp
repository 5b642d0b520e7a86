// The scenario reader: the paper's set-ups, and every bad input named by file, line and key.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "scenario.hpp"

using namespace uuvtrack;
using namespace uuvtrack::sim;
using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;

namespace {

const std::string kDir = std::string(UUVTRACK_SOURCE_DIR) + "/scenarios/";
constexpr double kPi = 3.14159265358979323846;

// Line numbers below refer to this text (1-based).
const std::string kBase =
    "name: t\n"                  // 1
    "duration: 10\n"             // 2
    "control_period: 0.1\n"      // 3
    "trajectory:\n"              // 4
    "  type: setpoint\n"         // 5
    "  pose: [0, 0, 0, 0, 0, 0]\n";  // 6

std::string errorOf(const std::string& text) {
  try {
    parseScenario(text, "bad.yaml");
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "(no error)";
}

std::string replaceLine(const std::string& text, int line, const std::string& with) {
  std::string out;
  int n = 1;
  std::size_t start = 0;
  while (start < text.size()) {
    const std::size_t end = text.find('\n', start);
    const std::string l = text.substr(start, end - start);
    out += (n == line ? with : l) + "\n";
    start = end + 1;
    ++n;
  }
  return out;
}

}  // namespace

TEST_CASE("scenario files: the paper's set-ups", "[sim][scenario]") {
  const Scenario s1 = loadScenario(kDir + "scenario1.yaml");
  CHECK(s1.name == "scenario1");
  CHECK(s1.samples == 1000);
  CHECK(s1.control_period == 0.1);
  CHECK(s1.thrust_limit == 200);
  Vec6 eta0;
  eta0 << 10, 5, 10, 0.1, 0, 0.1;
  CHECK((s1.eta0 - eta0).norm() == 0.0);
  CHECK(s1.nu0.norm() == 0.0);
  Vec6 amp, om;
  amp << 10, 9, 3, 4, 2, 6;
  om << 0.6, 0.5, 0.4, 0.45, 0.3, 0.1;
  CHECK((s1.disturbance.amplitude - amp).norm() == 0.0);
  CHECK((s1.disturbance.omega - om).norm() == 0.0);
  REQUIRE(s1.trajectory.type == TrajectoryType::kHelix);
  CHECK(s1.trajectory.helix.omega == Approx(0.025 * kPi).epsilon(1e-15));
  CHECK(s1.trajectory.helix.psi_rate == Approx(0.025 * kPi).epsilon(1e-15));
  CHECK(s1.trajectory.helix.theta == Approx(std::atan(1 / kPi)).epsilon(1e-15));
  for (ControllerKind k : kAllControllers) {
    CHECK(s1.controller(k).kind == k);
    CHECK(s1.controller(k).period == 0.1);
    CHECK(s1.controller(k).tau_max == 200);
  }
  const Scenario s1c = loadScenario(kDir + "scenario1c.yaml");
  CHECK(s1c.trajectory.helix.theta == Approx(-std::atan(1 / kPi)).epsilon(1e-15));
  CHECK(s1c.trajectory.helix.psi_rate == Approx(-0.025 * kPi).epsilon(1e-15));

  const Scenario s2 = loadScenario(kDir + "scenario2.yaml");
  REQUIRE(s2.trajectory.type == TrajectoryType::kPlanarSine);
  CHECK(s2.trajectory.sine.heading == SineHeading::kCosine);
  CHECK(s2.trajectory.sine.speed == 0.25);
  CHECK(s2.trajectory.sine.amplitude == 10);
  CHECK((s2.eta0 - eta0).norm() == 0.0);
  const Scenario s2t = loadScenario(kDir + "scenario2t.yaml");
  CHECK(s2t.trajectory.sine.heading == SineHeading::kTangent);
  CHECK(loadScenario(kDir + "line.yaml").trajectory.type == TrajectoryType::kStraightLine);
  const Scenario sp = loadScenario(kDir + "setpoint.yaml");
  CHECK(sp.trajectory.setpoint.pose(5) == Approx(kPi / 4).epsilon(1e-15));
}

TEST_CASE("scenario overrides: presets, per-channel lists, vehicle and controller model", "[sim][scenario]") {
  const std::string text = kBase +
                           "vehicle: {m0: 150, reaction_torque: none}\n"
                           "controller_model: {m0: 140}\n"
                           "controllers:\n"
                           "  edlismc:\n"
                           "    preset: table2\n"
                           "    trigger: {sigma: 0.05, xi: [10, 10, 10, 1, 1, 1]}\n"
                           "  pid: {kp: 700}\n";
  const Scenario s = parseScenario(text, "ok.yaml");
  CHECK(s.plant.m0 == 150);
  CHECK(s.plant.reaction_torque == ReactionTorque::kNone);
  const ControllerParams<double>& e = s.controller(ControllerKind::kEdlismc);
  CHECK(e.model.m0 == 140);
  CHECK(e.model.reaction_torque == ReactionTorque::kNone);  // inherited from vehicle
  CHECK(e.ismc.location.alpha2(2) == 9e5);                  // Table 2
  CHECK(e.trigger.sigma(4) == 0.05);
  CHECK(e.trigger.xi(3) == 1);
  CHECK(s.controller(ControllerKind::kPid).pid.kp(5) == 700);
  CHECK(s.controller(ControllerKind::kDlismc).ismc.location.alpha2(2) != 9e5);  // default
}

TEST_CASE("scenario errors name the file, the line and the key", "[sim][scenario]") {
  REQUIRE(errorOf(kBase) == "(no error)");
  // A value out of range.
  CHECK(errorOf(replaceLine(kBase, 3, "control_period: 0")) == "bad.yaml:3: key 'control_period': must be > 0");
  // Not a whole number of periods.
  CHECK_THAT(errorOf(replaceLine(kBase, 3, "control_period: 0.3")),
             StartsWith("bad.yaml:2: key 'duration': must be a whole number of control periods"));
  // An unknown key (a typo).
  CHECK_THAT(errorOf(replaceLine(kBase, 3, "contol_period: 0.1")),
             StartsWith("bad.yaml:3: key 'contol_period': unknown key"));
  // Non-finite values.
  CHECK(errorOf(replaceLine(kBase, 2, "duration: .nan")) == "bad.yaml:2: key 'duration': must be finite, got '.nan'");
  CHECK_THAT(errorOf(replaceLine(kBase, 6, "  pose: [0, 0, .inf, 0, 0, 0]")),
             StartsWith("bad.yaml:6: key 'trajectory.pose[2]': must be finite"));
  // Wrong types.
  CHECK(errorOf(replaceLine(kBase, 3, "control_period: [0.1]")) ==
        "bad.yaml:3: key 'control_period': expected a number");
  CHECK(errorOf(replaceLine(kBase, 3, "control_period: fast")) ==
        "bad.yaml:3: key 'control_period': expected a number, got 'fast'");
  CHECK(errorOf(replaceLine(kBase, 6, "  pose: [0, 0, 0]")) ==
        "bad.yaml:6: key 'trajectory.pose': expected 6 values, got 3");
  CHECK_THAT(errorOf(replaceLine(kBase, 5, "  type: spiral")),
             StartsWith("bad.yaml:5: key 'trajectory.type': 'spiral' is not one of"));
  // A required key missing.
  CHECK(errorOf(replaceLine(kBase, 1, "description: no name")) == "bad.yaml:1: key 'name': required key missing");
  // Elements of a block list are located on their own line.
  CHECK(errorOf(kBase + "disturbance:\n  amplitude:\n    - 1\n    - 2\n    - .inf\n    - 4\n    - 5\n    - 6\n") ==
        "bad.yaml:11: key 'disturbance.amplitude[2]': must be finite, got '.inf'");
  // validate(VehicleParams) mapped back to the YAML node.
  CHECK(errorOf(kBase + "vehicle:\n  dt1: 148\n  m0: -1\n") == "bad.yaml:9: key 'vehicle.m0': must be > 0");
  CHECK(errorOf(kBase + "controller_model:\n  zG: 10\n") ==
        "bad.yaml:8: key 'controller_model.zG': too large: M must be positive definite");
  // validate(ControllerParams) mapped back, with the channel.
  CHECK(errorOf(kBase + "controllers:\n  edlismc:\n    location:\n      alpha1: [1, 1, 0, 1, 1, 1]\n") ==
        "bad.yaml:10: key 'controllers.edlismc.location.alpha1[2]': must be > 0");
  CHECK(errorOf(kBase + "controllers:\n  edlismc:\n    trigger: {sigma: 1.5}\n") ==
        "bad.yaml:9: key 'controllers.edlismc.trigger.sigma[0]': must be in [0, 1)");
  CHECK(errorOf(kBase + "controllers:\n  dlpid:\n    ki_speed:\n      - 1\n      - 1\n      - -3\n      - 1\n      - 1\n      - 1\n") ==
        "bad.yaml:12: key 'controllers.dlpid.ki_speed[2]': must be >= 0");
  CHECK_THAT(errorOf(kBase + "controllers:\n  pid: {preset: table2}\n"),
             StartsWith("bad.yaml:8: key 'controllers.pid.preset': preset 'table2' exists only"));
  CHECK_THAT(errorOf(kBase + "controllers:\n  lqr: {}\n"), StartsWith("bad.yaml:8: key 'controllers.lqr': unknown key"));
  CHECK_THAT(errorOf(kBase + "controllers:\n  pid: {kp: 1, trigger: {xi: 1}}\n"),
             StartsWith("bad.yaml:8: key 'controllers.pid.trigger': unknown key"));
  // A key used twice.
  CHECK_THAT(errorOf(kBase + "duration: 20\n"), StartsWith("bad.yaml:7: key 'duration': duplicate key"));
  // Solver settings.
  CHECK_THAT(errorOf(kBase + "solver: {method: rk4}\n"), StartsWith("bad.yaml:7: key 'solver.method': 'rk4'"));
  CHECK(errorOf(kBase + "solver: {max_steps: 10.5}\n") == "bad.yaml:7: key 'solver.max_steps': must be an integer");
  // Not a folder name.
  CHECK_THAT(errorOf(replaceLine(kBase, 1, "name: ../x")), StartsWith("bad.yaml:1: key 'name': must be a folder name"));
  // YAML syntax.
  CHECK_THAT(errorOf(kBase + "vehicle: [1, 2\n"), StartsWith("bad.yaml:") && Contains("YAML syntax error"));
}

TEST_CASE("scenario numbers may be written as multiples of pi", "[sim][scenario]") {
  const std::string t = replaceLine(kBase, 6, "  pose: [0, 0, 0, -pi/2, 0.25*pi, 2pi]");
  const Scenario s = parseScenario(t, "pi.yaml");
  CHECK(s.trajectory.setpoint.pose(3) == Approx(-kPi / 2).epsilon(1e-15));
  CHECK(s.trajectory.setpoint.pose(4) == Approx(kPi / 4).epsilon(1e-15));
  CHECK(s.trajectory.setpoint.pose(5) == Approx(2 * kPi).epsilon(1e-15));
  CHECK_THAT(errorOf(replaceLine(kBase, 6, "  pose: [0, 0, 0, pi/0, 0, 0]")),
             StartsWith("bad.yaml:6: key 'trajectory.pose[3]': expected a number"));
}
