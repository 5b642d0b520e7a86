// The feasibility check (src/run/feasibility.hpp): the force a reference needs against the
// thrust limit. Hand-worked cases, the inverse dynamics against a finite difference of the
// velocity along the reference, no warning for the paper scenarios, and the warning of
// `uuvsim validate` for a helix too fast for the drag (tests/data/helix_too_fast.yaml).
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "config/scenario.hpp"
#include "run/feasibility.hpp"
#include "uuvsim_runner.hpp"
#include "uuvtrack/dynamics/general_model.hpp"
#include "uuvtrack/dynamics/presets/paper_table1.hpp"
#include "uuvtrack/kinematics/euler_zyx.hpp"

using namespace uuvtrack;
using namespace uuvtrack::sim;
namespace fs = std::filesystem;

namespace {

const fs::path kRoot = UUVTRACK_SOURCE_DIR;

std::string validateLog(const fs::path& file, int& code) {
  const uuvtrack_test::TempFolder box("feas");
  const uuvtrack_test::UuvsimResult r =
      uuvtrack_test::callUuvsim(box.dir, "validate '" + file.string() + "'");
  code = r.code;
  return r.output;
}

}  // namespace

TEST_CASE("feasibility: required thrust by hand", "[sim][feasibility]") {
  const VehicleParams<double> v;  // Table 1
  const Model<double> model(v);
  // Straight and level at 0.5 m/s north: only the surge damping, (dt1 |u| + dt2) u.
  Reference<double> line;
  line.eta_d << 3, 1, 2, 0, 0, 0;
  line.eta_d_dot << 0.5, 0, 0, 0, 0, 0;
  const Vec6 tau = requiredThrust(model, line);
  CHECK(tau(0) == Approx(148 * 0.25 + 100 * 0.5).epsilon(1e-12));  // 87 N
  CHECK(tau.tail<5>().cwiseAbs().maxCoeff() <= 1e-9);
  // Holding a roll of 0.2 rad: the restoring moment zG m0 g cos(theta) sin(phi), through
  // the paper's reaction-torque factor (1 + KQ/KT) of the roll input.
  VehicleParams<double> pf = v;
  pf.reaction_torque = ReactionTorque::kPaperFactor;
  const Model<double> paper(pf);
  Reference<double> roll;
  roll.eta_d << 0, 0, 0, 0.2, 0, 0;
  const double moment = v.zG * v.m0 * v.g * std::sin(0.2);
  CHECK(requiredThrust(paper, roll)(3) == Approx(moment / (1 + pf.torqueRatio())).epsilon(1e-12));
  // The disturbance bound goes through the same A^-1, the worst sign on every channel.
  const Vec6 d = disturbanceThrust(paper, Vec6::Constant(10));
  CHECK(d(0) == Approx(10));
  CHECK(d(3) == Approx(10 / (1 + pf.torqueRatio())));
}

TEST_CASE("feasibility: inverse dynamics match a finite difference of nu_d", "[sim][feasibility]") {
  // Along the paper's helix, where the attitude and J(eta_d) change: M d(nu_d)/dt + C + D + g
  // with d(nu_d)/dt by central differences of nu_d = J^-1(eta_d) eta_d_dot.
  const Scenario sc = loadScenario((kRoot / "scenarios" / "scenario1.yaml").string());
  const Model<double> model(sc.plant);
  const double h = 1e-5;
  for (double t : {0.0, 13.7, 42.0, 77.5}) {
    auto nu_d = [&](double s) {
      const Reference<double> r = sc.trajectory.evaluate(s);
      return Vec6(Jinv(r.eta_d) * r.eta_d_dot);
    };
    const Reference<double> r = sc.trajectory.evaluate(t);
    const Vec6 nu_dot = (nu_d(t + h) - nu_d(t - h)) / (2 * h);
    const Vec6 expected = model.actuationInverse(model.M() * nu_dot + model.bias(r.eta_d, nu_d(t)));
    INFO("t = " << t);
    CHECK((requiredThrust(model, r) - expected).cwiseAbs().maxCoeff() <= 1e-6);
  }
}

TEST_CASE("feasibility: the general model gives the same need for the Table 1 vehicle",
          "[sim][feasibility]") {
  // The check takes any model with M(), bias() and actuationInverse(): Table 1 as a general
  // parameter set (coriolis factor 1, no reaction torque; docs/equations.md G-6) needs the
  // same thrust as the paper Model along the paper's helix.
  VehicleParams<double> vp;
  vp.coriolis_factor = 1;
  vp.reaction_torque = ReactionTorque::kNone;
  const Model<double> paper(vp);
  const GeneralModel<double> general(generalFromPaper(vp));
  const Scenario sc = loadScenario((kRoot / "scenarios" / "scenario1.yaml").string());
  for (double t = 0; t < 100; t += 7.3) {
    const Reference<double> r = sc.trajectory.evaluate(t);
    INFO("t = " << t);
    CHECK((requiredThrust(general, r) - requiredThrust(paper, r)).cwiseAbs().maxCoeff() <= 1e-9);
  }
  const auto reference = [&sc](double t) { return sc.trajectory.evaluate(t); };
  CHECK(
      checkFeasibility(general, reference, Vec6::Constant(10), Vec6::Constant(150), 100, 0.1)
          .size() ==
      checkFeasibility(paper, reference, Vec6::Constant(10), Vec6::Constant(150), 100, 0.1).size());
}

TEST_CASE("feasibility: no warning for the scenarios of the repository", "[sim][feasibility]") {
  for (const auto& entry : fs::directory_iterator(kRoot / "scenarios")) {
    if (entry.path().extension() != ".yaml") continue;
    const Scenario sc = loadScenario(entry.path().string());
    INFO(entry.path().filename().string());
    CHECK(checkFeasibility(sc).empty());
  }
}

TEST_CASE("feasibility: a helix too fast for the thrust limit", "[sim][feasibility]") {
  const Scenario sc = loadScenario((kRoot / "tests" / "data" / "helix_too_fast.yaml").string());
  const std::vector<FeasibilityExcess> excess = checkFeasibility(sc);
  // Surge and sway exceed (1.2 m/s against the Table 1 drag); heave and the moments do not.
  REQUIRE(excess.size() == 2);
  CHECK(excess[0].channel == 0);
  CHECK(excess[1].channel == 1);
  CHECK(excess[0].time == 0.0);  // along x at t = 0: x_d_dot = R omega
  for (const FeasibilityExcess& e : excess) {
    CHECK(e.available == 200);
    CHECK(e.required > 200);
    // The largest need: the drag at 1.2 m/s and the disturbance bound, 148 * 1.2^2 +
    // 100 * 1.2 + 10 = 343 N (the acceleration m R omega^2 = 18 N peaks 90 deg later and adds
    // under 0.1 N at the peak; the heading is fixed, so no Coriolis term).
    CHECK(e.worst == Approx(343.1).epsilon(0.002));
  }
  CHECK(feasibilityMessage(excess[0]).find("on tau_u from t = 0 s: required") != std::string::npos);
}

TEST_CASE("feasibility: the disturbance bound alone can exceed", "[sim][feasibility]") {
  const Scenario sc = parseScenario(
      "name: d\n"
      "duration: 2\n"
      "disturbance: {amplitude: [0, 0, 250, 0, 0, 0], omega: 0.1}\n"
      "trajectory: {type: setpoint, pose: [0, 0, 1, 0, 0, 0]}\n",
      "d.yaml");
  const std::vector<FeasibilityExcess> excess = checkFeasibility(sc);
  REQUIRE(excess.size() == 1);
  CHECK(excess[0].channel == 2);
  CHECK(excess[0].required == Approx(250));
}

TEST_CASE("feasibility: uuvsim validate warns and still exits 0", "[sim][feasibility][cli]") {
  int code = -1;
  const std::string log = validateLog(kRoot / "tests" / "data" / "helix_too_fast.yaml", code);
  CHECK(code == 0);
  CHECK(log.find("helix_too_fast.yaml: ok") != std::string::npos);
  CHECK(log.find("warning: reference needs more than the available force on tau_u from t = 0 s") !=
        std::string::npos);
  CHECK(log.find("on tau_v") != std::string::npos);
  CHECK(log.find("on tau_w") == std::string::npos);
  const std::string paper = validateLog(kRoot / "scenarios" / "scenario1.yaml", code);
  CHECK(code == 0);
  CHECK(paper.find("warning") == std::string::npos);
}

TEST_CASE("feasibility: uuvsim run warns before running, and the warning is right",
          "[sim][feasibility][cli]") {
  const uuvtrack_test::TempFolder box("feas_run");
  const fs::path out = box.dir / "out";
  const uuvtrack_test::UuvsimResult r = uuvtrack_test::callUuvsim(
      box.dir, "run '" + (kRoot / "tests" / "data" / "helix_too_fast.yaml").string() +
                   "' --controller edlismc --out '" + out.string() + "'");
  CHECK(r.code == 0);
  CHECK(r.output.find("helix_too_fast.yaml: warning: reference needs more than the available "
                      "force on tau_u") != std::string::npos);
  // The run goes on, saturated, and misses the path by metres: the warning was due.
  std::ifstream summary(out / "helix_too_fast" / "edlismc" / "summary.json");
  REQUIRE(summary);
  const nlohmann::json j = nlohmann::json::parse(summary);
  CHECK(j["status"] == "ok");
  CHECK(j["errors"]["position_m"]["final_max"].get<double>() > 1.0);
}

TEST_CASE(
    "feasibility: with thrusters the allocation's reach is the limit, with a current the water",
    "[sim][feasibility][vehicle]") {
  // The Heavy's helix at twice the radius and four times the turn rate: 3.1 m/s along the
  // path, whose drag (about 190 N) is far more
  // surge than the four horizontal T200s give (about 113 N along x with scaling, the reverse
  // limit 39.9 N binding). available is that reach, not thrust_limit (200 N).
  Scenario sc = loadScenario(std::string(UUVTRACK_SOURCE_DIR) + "/scenarios/bluerov2_helix.yaml");
  REQUIRE(checkFeasibility(sc).empty());
  sc.trajectory.helix.radius = 10;
  sc.trajectory.helix.omega *= 4;
  sc.trajectory.helix.psi_rate *= 4;
  const std::vector<FeasibilityExcess> fast = checkFeasibility(sc);
  REQUIRE_FALSE(fast.empty());
  CHECK(fast[0].channel == 0);
  CHECK(fast[0].available == Approx(4 * 39.91306 * std::sqrt(0.5)).epsilon(1e-3));
  // A 1 m/s current against the paper's scenario 2 (x_d = 0.25 t): the damping at the
  // relative velocity needs more surge than at rest in still water.
  Scenario s2 = loadScenario(std::string(UUVTRACK_SOURCE_DIR) + "/scenarios/scenario2.yaml");
  REQUIRE(checkFeasibility(s2).empty());
  s2.current.type = CurrentKind::kConstant;
  s2.current.speed = 1.0;
  s2.current.direction = 3.14159265358979;  // towards the south: against the motion
  const std::vector<FeasibilityExcess> against = checkFeasibility(s2);
  REQUIRE_FALSE(against.empty());
  CHECK(against[0].channel == 0);
}
