// Closed-loop convergence of the four controllers on the model of dynamics/model.hpp:
// RK4 at 0.01 s substeps (plant.hpp), thrust held over each 0.1 s
// period, the paper's disturbance at half amplitude.
#include <catch2/catch.hpp>

#include <cstdio>
#include <cstdlib>
#include <type_traits>

#include "rk4_plant.hpp"
#include "run/kind_controller.hpp"
#include "uuvtrack/control/controller.hpp"

using namespace uuvtrack;
using namespace uuvtrack_test;

namespace {

// Gains written out here on purpose: this test pins its own set, so it does not move when the
// library defaults (controller_presets.hpp, tuned with scripts/tune.py, docs/lab/tuning.md) change.
template <class S>
ControllerParams<S> closedLoopParams(ControllerKind kind) {
  ControllerParams<S> p;
  p.kind = kind;
  p.period = S(0.1);
  p.tau_max = S(200);
  p.ismc.location.alpha1 = vec6<S>(1, 5);
  p.ismc.location.alpha2 = vec6<S>(0.5, 5);
  p.ismc.location.eps = vec6<S>(0.5, 1);
  p.ismc.speed.alpha1 = vec6<S>(5, 2);
  p.ismc.speed.alpha2 = vec6<S>(25, 10);
  p.ismc.speed.eps = vec6<S>(5, 10);
  p.trigger.sigma = vec6<S>(0.01, 0.01);
  p.trigger.xi = vec6<S>(10, 2);
  p.pid.kp = vec6<S>(1500, 1000);
  p.pid.ki = vec6<S>(300, 600);
  p.pid.kd = vec6<S>(800, 40);
  p.dlpid.kp_location = vec6<S>(0.3, 2.0);
  p.dlpid.ki_location = vec6<S>(0.02, 0.1);
  p.dlpid.kp_speed = vec6<S>(800, 100);
  p.dlpid.ki_speed = vec6<S>(800, 500);
  p.ismc.coupling = CouplingAcceleration::kMeasured;  // eq. (33)-(38) as printed
  p.trigger.policy = TriggerPolicyParams<S>::paper();
  return p;
}

struct Bounds {
  double pos;  // [m], largest norm of the position error over the last 20 s
  double ang;  // [rad], largest angle error over the last 20 s
};

template <class S>
void checkRun(ControllerKind kind, bool trajectory, const Bounds& b) {
  const ControllerParams<S> p = closedLoopParams<S>(kind);
  REQUIRE(validate(p).ok);
  sim::KindController<S> c(p);
  const Model<S> plant(p.model);
  PlantState<S> x;
  x.eta = vec6<S>(1.0, -1.0, 0.5, 0.1, 0.05, 0.2);  // 1.5 m and 0.2 rad off
  RunResult r;
  if (trajectory)
    r = runClosedLoop(
        c, plant, x, [](S t) { return slowTrajectory(t); }, S(100), S(20), S(0.5));
  else
    r = runClosedLoop(
        c, plant, x, [](S) { return Reference<S>(); }, S(60), S(20), S(0.5));
  if (std::getenv("UUVTRACK_PRINT") != nullptr)
    std::printf("%s %s %s: pos %.5f m ang %.5f rad max|tau| %.1f\n", controllerKindName(kind),
                trajectory ? "trajectory" : "setpoint",
                std::is_same<S, float>::value ? "float" : "double", r.max_pos_err_late,
                r.max_ang_err_late, r.max_abs_tau);
  CHECK(r.finite);
  CHECK(r.rejected == 0u);
  CHECK(r.max_pos_err_late < b.pos);
  CHECK(r.max_ang_err_late < b.ang);
  CHECK(r.max_abs_tau <= 200.0 + 1e-3);
}

}  // namespace

TEMPLATE_TEST_CASE("closed loop: EDLISMC converges", "[control]", float, double) {
  // The bounds of these four tests guard convergence with this file's own gains (a few times
  // what they reach), so that they do not move when the library's defaults are retuned.
  checkRun<TestType>(ControllerKind::kEdlismc, false, {0.01, 0.04});
  checkRun<TestType>(ControllerKind::kEdlismc, true, {0.01, 0.04});
}

TEMPLATE_TEST_CASE("closed loop: DLISMC converges", "[control]", float, double) {
  checkRun<TestType>(ControllerKind::kDlismc, false, {0.005, 0.005});
  checkRun<TestType>(ControllerKind::kDlismc, true, {0.005, 0.005});
}

TEMPLATE_TEST_CASE("closed loop: PID converges", "[control]", float, double) {
  checkRun<TestType>(ControllerKind::kPid, false, {0.02, 0.005});
  checkRun<TestType>(ControllerKind::kPid, true, {0.02, 0.005});
}

TEMPLATE_TEST_CASE("closed loop: DLPID converges", "[control]", float, double) {
  // The outer PI has poles at -0.1 and -0.2 1/s: the setpoint is still converging at
  // t = 40-60 s, hence its wider position bound.
  checkRun<TestType>(ControllerKind::kDlpid, false, {0.1, 0.005});
  checkRun<TestType>(ControllerKind::kDlpid, true, {0.03, 0.005});
}

TEMPLATE_TEST_CASE("closed loop: EDLISMC transmits less than DLISMC", "[control][trigger]", float,
                   double) {
  using S = TestType;
  unsigned counts[2] = {0, 0};
  const ControllerKind kinds[2] = {ControllerKind::kEdlismc, ControllerKind::kDlismc};
  for (int i = 0; i < 2; ++i) {
    sim::KindController<S> c(closedLoopParams<S>(kinds[i]));
    const Model<S> plant(c.params().model);
    PlantState<S> x;
    x.eta = vec6<S>(1.0, -1.0, 0.5, 0.1, 0.05, 0.2);
    runClosedLoop(
        c, plant, x, [](S t) { return slowTrajectory(t); }, S(100), S(20), S(0.5));
    for (int j = 0; j < 6; ++j) counts[i] += c.outputStatus().count[static_cast<std::size_t>(j)];
  }
  CHECK(counts[1] == 6000u);  // 1000 samples x 6 channels
  // The paper's promise (Table 3: EDLISMC sends 39.8 % of the updates), with room: half.
  CHECK(counts[0] < counts[1] / 2u);
}

TEMPLATE_TEST_CASE("the default parameters validate and converge (every kind)", "[control]", float,
                   double) {
  using S = TestType;
  for (int k = 0; k < 4; ++k) {
    const ControllerParams<S> p = defaultControllerParams<S>(static_cast<ControllerKind>(k));
    REQUIRE(validate(p).ok);
    sim::KindController<S> c(p);
    const Model<S> plant(p.model);
    PlantState<S> x;
    x.eta = vec6<S>(1.0, -1.0, 0.5, 0.1, 0.05, 0.2);
    const RunResult r = runClosedLoop(
        c, plant, x, [](S t) { return slowTrajectory(t); }, S(100), S(20), S(1));
    INFO(controllerKindName(p.kind));
    CHECK(r.finite);
    CHECK(r.max_pos_err_late < 0.05);
    CHECK(r.max_ang_err_late < 0.05);
  }
}
