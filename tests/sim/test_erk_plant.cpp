// The ARKODE ERKStep plant (solver method erk): against CVODE at tight tolerances on a fixed
// thrust sequence, the reset at a thrust change (step size carried over), its right-hand
// side against CVODE's, and a closed-loop erk run of both paper scenarios.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "output/run_files.hpp"
#include "plant/erk_plant.hpp"
#include "plant/plant.hpp"
#include "run/run.hpp"
#include "run/sim_controller.hpp"

using namespace uuvtrack;
using namespace uuvtrack::sim;

namespace {

constexpr double kThrustLimit = 200;  // [N, N m], Sec. 5.1
const std::string kDir = std::string(UUVTRACK_SOURCE_DIR) + "/scenarios/";

Disturbance paperDisturbance() {
  Disturbance d;
  d.amplitude << 10, 9, 3, 4, 2, 6;
  d.omega << 0.6, 0.5, 0.4, 0.45, 0.3, 0.1;
  d.phase << 0, 0.3, 0, -0.2, 0, 1;
  return d;
}

Vec12 startState() {
  Vec12 x = Vec12::Zero();
  x.head<6>() << 1, 2, 3, 0.1, -0.05, 0.3;
  x.tail<6>() << 0.3, -0.1, 0.05, 0.02, -0.01, 0.04;
  return x;
}

/// Changes at every third sample; the first channel exceeds the limit at some (clipped).
Vector6<double> thrust(int k) {
  const double a = static_cast<double>(k / 3);
  Vector6<double> tau;
  tau << 150 + 80 * std::sin(a), -20, 15 * std::cos(a), 3, -2 + std::sin(a), 1;
  return tau;
}

SolverOptions erk(ErkTable table, double rtol, double atol) {
  SolverOptions o;
  o.method = SolverMethod::kErk;
  o.table = table;
  o.rtol = rtol;
  o.atol = atol;
  o.max_steps = 100000;
  return o;
}

}  // namespace

TEST_CASE("erk plant: matches CVODE at tight tolerances on a fixed thrust sequence",
          "[sim][plant][erk]") {
  const VehicleParams<double> v;
  SolverOptions tight;
  tight.rtol = 1e-12;
  tight.atol = 1e-14;
  tight.max_steps = 1000000;
  CvodePlant ref(v, paperDisturbance(), tight, 1e-3, kThrustLimit);
  const ErkTable table = GENERATE(ErkTable::kCashKarp645, ErkTable::kDormandPrince745,
                                  ErkTable::kVerner856, ErkTable::kFehlberg1378);
  INFO(erkTableName(table));
  ErkPlant plant(v, paperDisturbance(), erk(table, 1e-11, 1e-13), 1e-3, kThrustLimit);
  Vec12 xa = startState(), xb = startState();
  double worst = 0;
  for (int k = 0; k < 200; ++k) {  // 20 s
    REQUIRE(ref.advance(0.1 * k, 0.1 * (k + 1), thrust(k), xa).ok);
    REQUIRE(plant.advance(0.1 * k, 0.1 * (k + 1), thrust(k), xb).ok);
    worst = std::max(worst, (xa - xb).cwiseAbs().maxCoeff());
  }
  INFO("largest difference " << worst);
  CHECK(worst < 1e-8);
  CHECK(plant.stats().steps > 200);
  CHECK(plant.stats().rhs_evals > plant.stats().steps);
}

TEST_CASE("erk plant: the default setting keeps the pose within 1e-6 of CVODE at rtol 1e-12",
          "[sim][plant][erk]") {
  const VehicleParams<double> v;
  SolverOptions tight;
  tight.rtol = 1e-12;
  tight.atol = 1e-14;
  tight.max_steps = 1000000;
  CvodePlant ref(v, paperDisturbance(), tight, 1e-3, kThrustLimit);
  ErkPlant plant(v, paperDisturbance(), fastSolverOptions(), 1e-3, kThrustLimit);
  Vec12 xa = startState(), xb = startState();
  double worst = 0;
  for (int k = 0; k < 300; ++k) {
    REQUIRE(ref.advance(0.1 * k, 0.1 * (k + 1), thrust(k), xa).ok);
    REQUIRE(plant.advance(0.1 * k, 0.1 * (k + 1), thrust(k), xb).ok);
    worst = std::max(worst, (xa - xb).head<6>().cwiseAbs().maxCoeff());
  }
  // Open loop (nothing corrects the drift, unlike the closed-loop test below): the pose
  // after 30 s of a thrust sequence that saturates, within the 1e-6 m / rad bar.
  INFO("largest pose difference " << worst);
  CHECK(worst < 1e-6);
}

TEST_CASE("erk plant: a thrust change resets ERKStep with the step carried over",
          "[sim][plant][erk]") {
  const VehicleParams<double> v;
  ErkPlant plant(v, paperDisturbance(), fastSolverOptions(), 1e-3, kThrustLimit);
  Vec12 x = startState();
  for (int k = 0; k < 60; ++k) REQUIRE(plant.advance(0.1 * k, 0.1 * (k + 1), thrust(k), x).ok);
  // Thrust changes at k = 0, 3, 6, ...: 20 resets, 40 continuations.
  CHECK(plant.reinits() == 20);
  CHECK(plant.continuations() == 40);
  // The first step of a reset is the step of the previous interval, tiled to the period:
  // T / n for a whole n, not ERKStep's small first-step estimate.
  const double h = plant.initStep();
  REQUIRE(h > 0);
  const double n = 0.1 / h;
  CHECK(n == Approx(std::round(n)).margin(1e-9));
  CHECK(h > 0.005);
  // A reset costs about a period's worth of steps, not a restart from a tiny step: the
  // steps per period stay near the continuations'.
  const long steps_before = plant.stats().steps;
  const Vec12 x_before = x;
  const long resets_before = plant.reinits();
  REQUIRE(plant.advance(6.0, 6.1, thrust(60) * 1.01, x).ok);  // a change: reset
  CHECK(plant.reinits() == resets_before + 1);
  const long reset_steps = plant.stats().steps - steps_before;
  CHECK(reset_steps <= 2 * static_cast<long>(std::round(n)) + 2);  // a rejection or two
  // CVODE restarted at the same state and thrust climbs from order 1 and a small step.
  CvodePlant cv(v, paperDisturbance(), SolverOptions{}, 1e-3, kThrustLimit);
  Vec12 xc = x_before;
  REQUIRE(cv.advance(6.0, 6.1, thrust(60) * 1.01, xc).ok);
  INFO("ERK reset " << reset_steps << " steps, CVODE re-init " << cv.stats().steps);
  CHECK(3 * reset_steps < cv.stats().steps);
  // Reset and continuation agree: the same interval integrated after a reset at the same
  // state and thrust (a different time so the plant cannot continue) matches closely.
  ErkPlant other(v, paperDisturbance(), fastSolverOptions(), 1e-3, kThrustLimit);
  Vec12 y = startState(), z = startState();
  REQUIRE(other.advance(0.0, 0.1, thrust(0), y).ok);
  REQUIRE(other.advance(0.1, 0.2, thrust(0), y).ok);  // continues
  CHECK(other.continuations() == 1);
  ErkPlant fresh(v, paperDisturbance(), fastSolverOptions(), 1e-3, kThrustLimit);
  REQUIRE(fresh.advance(0.0, 0.1, thrust(0), z).ok);
  REQUIRE(fresh.advance(0.1, 0.2, thrust(0) * (1 + 1e-15), z).ok);  // forces a reset
  CHECK(fresh.reinits() == 2);
  CHECK((y - z).cwiseAbs().maxCoeff() < 1e-6);
}

TEST_CASE("erk plant: the fast right-hand side equals CVODE's", "[sim][plant][erk]") {
  const VehicleParams<double> v;
  const Disturbance d = paperDisturbance();
  SolverOptions adams;
  const CvodePlant cv(v, d, adams, 1e-3, kThrustLimit);
  const ErkPlant ek(v, d, fastSolverOptions(), 1e-3, kThrustLimit);
  for (int k = 0; k < 50; ++k) {
    const double t = 0.37 * k;
    Vec12 x = startState() * (1 + 0.01 * k);
    const Vec12 a = cv.derivative(t, x, thrust(k));
    const Vec12 b = ek.derivative(t, x, thrust(k));
    CHECK((a - b).cwiseAbs().maxCoeff() <= 1e-12 * (1 + a.cwiseAbs().maxCoeff()));
  }
  // Within a period (the series form of the disturbance) and beyond kSeriesArg (std::sin).
  PlantRhs rhs(v, d, 1e-3);
  const Vector6<double> tau = thrust(4).cwiseMin(kThrustLimit);
  rhs.beginPeriod(12.3, tau);
  for (const double dt : {0.0, 0.013, 0.05, 0.1, 0.2, 1.0, 7.0}) {
    const double t = 12.3 + dt;
    CHECK((rhs.disturbanceAt(t) - d.evaluate(t)).cwiseAbs().maxCoeff() < 1e-13);
    Vec12 a = Vec12::Zero(), b = Vec12::Zero();
    RhsFlags f;
    const Vec12 x = startState();
    REQUIRE(rhs.exact(t, x.data(), a.data(), tau, f) == 0);
    REQUIRE(rhs.fast(t, x.data(), b.data(), f) == 0);
    CHECK((a - b).cwiseAbs().maxCoeff() <= 1e-13 * (1 + a.cwiseAbs().maxCoeff()));
  }
  CHECK(rhs.blockMinv());
}

TEST_CASE("erk plant: the disturbance's per-period polynomial is within a few ulp",
          "[sim][plant][erk]") {
  // Against amplitude sin(a + omega d) in long double, a = omega t0 + phase rounded as in
  // beginPeriod (the anchor's own rounding is the same for every form): truncation
  // (below 5.4e-18 amplitude at |omega d| = kSeriesArg) and the rounding of the
  // coefficients and of Horner's rule.
  Disturbance d = paperDisturbance();
  d.omega(5) = -0.7;  // a negative frequency, and the largest one (it sets the span)
  const VehicleParams<double> v;
  PlantRhs rhs(v, d, 1e-3);
  const double span = PlantRhs::kSeriesArg / 0.7;
  double worst = 0;  // relative to the amplitude
  for (int p = 0; p < 40; ++p) {
    const double t0 = 0.05 + 2.6 * p * (1 + 1e-3 * p);  // up to 105 s, every phase
    rhs.beginPeriod(t0, Vector6<double>::Zero());
    for (int j = -50; j <= 50; ++j) {
      const double t = t0 + 0.999 * span * j / 50.0;  // inside the span
      const Vector6<double> got = rhs.disturbanceAt(t);
      for (int i = 0; i < 6; ++i) {
        const double a = d.omega(i) * t0 + d.phase(i);
        const long double x = static_cast<long double>(d.omega(i)) * (t - t0);
        const long double ref = d.amplitude(i) * std::sin(static_cast<long double>(a) + x);
        worst = std::max(worst, static_cast<double>(std::abs(got(i) - ref)) / d.amplitude(i));
      }
    }
  }
  CHECK(worst <= 3e-16);  // relative to the amplitude: a little over one ulp (2.2e-16)
  // Beyond the span: libm's sin of the whole argument (what Disturbance::evaluate does).
  rhs.beginPeriod(10.0, Vector6<double>::Zero());
  for (const double t : {10.0 + 1.01 * span, 10.0 - 1.01 * span, 17.0})
    CHECK((rhs.disturbanceAt(t) - d.evaluate(t)).cwiseAbs().maxCoeff() == 0.0);
  // Still water: no frequency, the constant term (amplitude sin(phase)) everywhere.
  Disturbance still = d;
  still.omega.setZero();
  PlantRhs flat(v, still, 1e-3);
  flat.beginPeriod(3.0, Vector6<double>::Zero());
  CHECK((flat.disturbanceAt(1e4) - still.evaluate(1e4)).cwiseAbs().maxCoeff() == 0.0);
}

TEST_CASE("erk plant: fastSinCos is within an ulp or two of libm", "[sim][plant][erk]") {
  double worst = 0;
  for (int i = -200000; i <= 200000; ++i) {
    const double x = i * 1.37e-4 * (1 + (i % 7) * 1e-3);  // +-27 rad, every quadrant
    double s = 0, c = 0;
    fastSinCos(x, s, c);
    worst = std::max({worst, std::abs(s - std::sin(x)), std::abs(c - std::cos(x))});
  }
  CHECK(worst <= 3e-16);
  double s = 0, c = 0;
  fastSinCos(1e6 + 0.5, s, c);  // beyond the reduction's range: libm
  CHECK(s == std::sin(1e6 + 0.5));
  CHECK(c == std::cos(1e6 + 0.5));
  fastSinCos(std::nan(""), s, c);
  CHECK(std::isnan(s));
  CHECK(std::isnan(c));
}

TEST_CASE("erk plant: a non-finite state and the gimbal guard fail the advance",
          "[sim][plant][erk]") {
  const VehicleParams<double> v;
  ErkPlant plant(v, paperDisturbance(), fastSolverOptions(), 1e-3, kThrustLimit);
  Vec12 x = startState();
  x(3) = std::nan("");
  const AdvanceResult r = plant.advance(0, 0.1, thrust(0), x);
  CHECK_FALSE(r.ok);
  Vec12 g = startState();
  g(4) = 1.5707963;  // theta at pi/2
  const AdvanceResult r2 = plant.advance(0.1, 0.2, thrust(0), g);
  CHECK_FALSE(r2.ok);
  CHECK(r2.message.find("gimbal") != std::string::npos);
  SolverOptions adams;
  CHECK_THROWS_AS(ErkPlant(v, paperDisturbance(), adams, 1e-3, kThrustLimit),
                  std::invalid_argument);
}

TEST_CASE("erk plant: both RHS forms reject every non-finite entry and no finite one",
          "[sim][plant][erk]") {
  // The finiteness check is a sum of x_j * 0: each of +inf, -inf and NaN in each place
  // (also +inf and -inf together, whose sum alone would cancel) fails; large and signed-zero
  // finite states pass.
  const VehicleParams<double> v;
  PlantRhs rhs(v, paperDisturbance(), 1e-3);
  const Vector6<double> tau = thrust(1).cwiseMin(kThrustLimit);
  rhs.beginPeriod(0.05, tau);
  const double inf = std::numeric_limits<double>::infinity();
  auto rejected = [&](const Vec12& x) {
    Vec12 a, b;
    RhsFlags fe, ff;
    const int re = rhs.exact(0.05, x.data(), a.data(), tau, fe);
    const int rf = rhs.fast(0.05, x.data(), b.data(), ff);
    CHECK(re == rf);
    CHECK(fe.non_finite == ff.non_finite);
    return rf != 0 && ff.non_finite;
  };
  for (int j = 0; j < 12; ++j)
    for (const double bad : {inf, -inf, std::nan("")}) {
      Vec12 x = startState();
      x(j) = bad;
      INFO("entry " << j << " = " << bad);
      CHECK(rejected(x));
    }
  Vec12 both = startState();
  both(0) = inf;
  both(7) = -inf;
  CHECK(rejected(both));
  Vec12 big = startState();
  big(0) = 1e300;
  big(1) = -1e300;
  big(2) = -0.0;
  CHECK_FALSE(rejected(big));
}

TEST_CASE("closed loop: an erk scenario meets the paper's claims", "[sim][closed_loop][erk]") {
  for (const char* name : {"scenario1", "scenario2"}) {
    Scenario sc = loadScenario(kDir + name + ".yaml");
    REQUIRE(sc.has_claims);
    sc.solver = fastSolverOptions(sc.solver);
    const RunResult r = runScenario(sc, ControllerKind::kEdlismc);
    INFO(name);
    REQUIRE(r.ok);
    CHECK(withinClaims(r.errors, sc.claims));
    CHECK(r.solver.steps > 0);
    // DLISMC (time-triggered): the erk run stays within 1e-6 m and rad of CVODE at rtol
    // 1e-12 at every sample (docs/performance.md, "Accuracy study").
    Scenario tight = loadScenario(kDir + name + ".yaml");
    tight.solver.rtol = 1e-12;
    tight.solver.atol = 1e-14;
    tight.solver.max_steps = 1000000;
    const RunResult ref = runScenario(tight, ControllerKind::kDlismc);
    const RunResult fast = runScenario(sc, ControllerKind::kDlismc);
    REQUIRE(fast.rows.size() == ref.rows.size());
    double pos = 0, ang = 0;
    for (std::size_t k = 0; k < ref.rows.size(); ++k) {
      const Vec6 d = fast.rows[k].eta - ref.rows[k].eta;
      pos = std::max(pos, d.head<3>().cwiseAbs().maxCoeff());
      ang = std::max(ang, d.tail<3>().cwiseAbs().maxCoeff());
    }
    INFO("position " << pos << " m, angle " << ang << " rad");
    CHECK(pos < 1e-6);
    CHECK(ang < 1e-6);
  }
}

TEST_CASE("scenario: solver method erk with a table by name, and summary.json records it",
          "[sim][scenario][erk]") {
  const std::string base =
      "name: e\nduration: 1\ncontrol_period: 0.1\n"
      "trajectory: {type: setpoint, pose: [1, 0, 0, 0, 0, 0]}\n";
  const Scenario sc = parseScenario(
      base + "solver: {method: erk, table: ARKODE_DORMAND_PRINCE_7_4_5, rtol: 1.0e-7}\n", "e.yaml");
  CHECK(sc.solver.method == SolverMethod::kErk);
  CHECK(sc.solver.table == ErkTable::kDormandPrince745);
  CHECK(sc.solver.rtol == 1e-7);
  const Scenario def = parseScenario(base + "solver: {method: erk}\n", "e.yaml");
  CHECK(def.solver.table == ErkTable::kCashKarp645);
  // The dump names the table for erk only (CVODE scenarios dump as before).
  CHECK(dumpScenario(sc).find("ARKODE_DORMAND_PRINCE_7_4_5") != std::string::npos);
  CHECK(dumpScenario(parseScenario(base, "e.yaml")).find("table") == std::string::npos);
  CHECK(parseScenario(dumpScenario(sc), "dump.yaml").solver.table == sc.solver.table);
  try {
    parseScenario(base + "solver:\n  method: erk\n  table: RK4\n", "e.yaml");
    FAIL("a bad table name was accepted");
  } catch (const ScenarioError& e) {
    const std::string what = e.what();
    CHECK(what.find("e.yaml:7: key 'solver.table'") != std::string::npos);
    CHECK(what.find("ARKODE_CASH_KARP_6_4_5") != std::string::npos);
  }
  const RunResult r = runScenario(sc, ControllerKind::kDlismc);
  REQUIRE(r.ok);
  const auto j = summaryJson(sc, r);
  CHECK(j["solver"]["integrator"] == "ARKODE ERKStep");
  CHECK(j["solver"]["method"] == "erk");
  CHECK(j["solver"]["table"] == "ARKODE_DORMAND_PRINCE_7_4_5");
  CHECK(j["solver"]["rtol"] == 1e-7);
  const Scenario cv = parseScenario(base, "c.yaml");
  const auto jc = summaryJson(cv, runScenario(cv, ControllerKind::kPid));
  CHECK(jc["solver"]["integrator"] == "CVODE");
  CHECK(jc["solver"]["method"] == "adams");
  CHECK(jc["solver"]["table"].is_null());
}
