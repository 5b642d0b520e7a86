// The scenario reader: the paper's set-ups, and every bad input named by file, line and key.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "config/scenario.hpp"

using namespace uuvtrack;
using namespace uuvtrack::sim;
using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;

namespace {

const std::string kDir = std::string(UUVTRACK_SOURCE_DIR) + "/scenarios/";
constexpr double kPi = 3.14159265358979323846;

// Line numbers below refer to this text (1-based).
const std::string kBase =
    "name: t\n"                      // 1
    "duration: 10\n"                 // 2
    "control_period: 0.1\n"          // 3
    "trajectory:\n"                  // 4
    "  type: setpoint\n"             // 5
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

TEST_CASE("scenario overrides: presets, per-channel lists, vehicle and controller model",
          "[sim][scenario]") {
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

TEST_CASE("scenario errors: a valid base text has none", "[sim][scenario]") {
  // The malformed files and the line and key each error must name are one table:
  // tests/badinput/cases.tsv, checked by tests/sim/test_badinput.cpp.
  CHECK(errorOf(kBase) == "(no error)");
  CHECK(errorOf(replaceLine(kBase, 3, "control_period: 0")) ==
        "bad.yaml:3: key 'control_period': must be > 0");
}

TEST_CASE("scenario numbers may be written as multiples of pi", "[sim][scenario]") {
  const std::string t = replaceLine(kBase, 6, "  pose: [0, 0, 0, -pi/2, 0.25*pi, 2pi]");
  const Scenario s = parseScenario(t, "pi.yaml");
  CHECK(s.trajectory.setpoint.pose(3) == Approx(-kPi / 2).epsilon(1e-15));
  CHECK(s.trajectory.setpoint.pose(4) == Approx(kPi / 4).epsilon(1e-15));
  CHECK(s.trajectory.setpoint.pose(5) == Approx(2 * kPi).epsilon(1e-15));
}

TEST_CASE("scenario claims: an optional block of four bounds", "[sim][scenario]") {
  const Scenario s1 = loadScenario(kDir + "scenario1.yaml");
  REQUIRE(s1.has_claims);
  CHECK(s1.claims[ErrorFigure::kPosition] == 0.05);
  CHECK(s1.claims[ErrorFigure::kAngle] == 0.005);
  CHECK(s1.claims[ErrorFigure::kLinearVelocity] == 0.2);
  CHECK(s1.claims[ErrorFigure::kAngularVelocity] == 0.02);
  const Scenario s2 = loadScenario(kDir + "scenario2.yaml");
  REQUIRE(s2.has_claims);
  CHECK(s2.claims[ErrorFigure::kAngle] == 0.01);
  CHECK(s2.claims[ErrorFigure::kAngularVelocity] == 0.05);
  CHECK_FALSE(parseScenario(kBase, "x.yaml").has_claims);
}

TEST_CASE("scenario errors: messages never carry raw bytes", "[sim][scenario]") {
  const std::string msg =
      errorOf(replaceLine(kBase, 3, std::string("control_period: \x01\x7f") + "\xc3\xa9"));
  CHECK_THAT(
      msg, StartsWith(
               "bad.yaml:3: key 'control_period': expected a number, got '\\x01\\x7f\\xc3\\xa9'"));
  const std::string long_value(100000, '7');
  CHECK(errorOf(replaceLine(kBase, 3, "control_period: " + long_value + "x")).size() < 400u);
}
