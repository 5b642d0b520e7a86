// Thruster faults the controller is told of (Allocator::setHealth,
// Controller::setThrusterHealth): a dead thruster's column leaves the pseudo-inverse and the
// request is redistributed over the thrusters that remain; a fraction scales its column; the
// law's allocation and the output's change together; a dead thruster is sent nothing more.
#include <cmath>
#include <limits>
#include <type_traits>

#include <catch2/catch.hpp>

#include "uuvtrack/control/controller_presets.hpp"
#include "uuvtrack/control/pid.hpp"
#include "uuvtrack/control/thruster_controller.hpp"
#include "uuvtrack/dynamics/presets/bluerov2_heavy.hpp"

namespace {

using namespace uuvtrack;

template <class S>
double tol() {
  return std::is_same<S, float>::value ? 1e-4 : 1e-10;
}

template <class S>
ThrusterSetup<S, 8, 14> heavySetup() {
  return makeThrusterSetup(bluerov2HeavyThrusters<S>(), t200At16V<S>());
}

template <class S>
Vector6<S> surge(S x) {
  Vector6<S> t = Vector6<S>::Zero();
  t(0) = x;
  return t;
}

template <class S>
double relMiss(const Vector6<S>& achieved, const Vector6<S>& tau) {
  return static_cast<double>((achieved - tau).norm() / tau.norm());
}

}  // namespace

TEMPLATE_TEST_CASE(
    "Allocator: a thruster limited to 0 N silences kScale, told dead, surge is "
    "delivered",
    "[allocation][faults]", float, double) {
  using S = TestType;
  const auto setup = heavySetup<S>();
  const Allocator<S, 8> healthy = setup.allocator();
  REQUIRE(healthy.ok());

  // The silent case: thruster 1's limits at about 0 N, the rest as built. The
  // unconstrained solution asks thrust of it, so scaling shortens every axis to about 0.
  using VecN = Eigen::Matrix<S, 8, 1>;
  VecN fwd = healthy.forwardLimit(), rev = healthy.reverseLimit();
  fwd(0) = S(1e-6);
  rev(0) = S(1e-6);
  const Allocator<S, 8> limited(setup.matrix(), VecN::Ones(), fwd, rev);
  const auto silent = limited.allocate(surge(S(50)), SaturationMethod::kScale);
  CHECK(static_cast<double>(silent.achieved.norm()) < 1e-3);

  // Told: thruster 1 dead. Its column is out of the pseudo-inverse; the three horizontal
  // thrusters that remain produce surge, sway and yaw (full rank).
  Allocator<S, 8> told = healthy;
  CHECK(told.setHealth(0, S(0)));
  CHECK(told.fullRank());
  CHECK(told.health()(0) == S(0));
  CHECK(told.pinv().row(0).norm() == S(0));
  for (const SaturationMethod m : {SaturationMethod::kScale, SaturationMethod::kRedistribute}) {
    INFO("method " << static_cast<int>(m));
    // Within the remaining capacity: delivered exactly on every axis.
    const auto small = told.allocate(surge(S(20)), m);
    CHECK_FALSE(small.saturated);
    CHECK(small.u(0) == S(0));
    CHECK(relMiss(small.achieved, surge(S(20))) < tol<S>());
    CHECK(relMiss(Vector6<S>(told.B() * small.u), surge(S(20))) < tol<S>());
    // 50 N: beyond what three thrusters give in pure surge; kScale keeps the direction
    // (B u parallel to tau), and more than nothing is delivered; the limits hold.
    const auto big = told.allocate(surge(S(50)), m);
    CHECK(big.u(0) == S(0));
    CHECK(static_cast<double>(big.achieved(0)) > 10.0);
    if (m == SaturationMethod::kScale)
      CHECK(relMiss(big.achieved, Vector6<S>(big.scale * surge(S(50)))) < tol<S>());
    for (int i = 0; i < 8; ++i) {
      CHECK(big.u(i) <= told.forwardLimit()(i));
      CHECK(big.u(i) >= -told.reverseLimit()(i));
    }
  }

  // Healthy again: the allocator as built.
  told.resetHealth();
  CHECK(told.fullRank());
  CHECK(static_cast<double>((told.pinv() - healthy.pinv()).norm()) <
        tol<S>() * static_cast<double>(healthy.pinv().norm()));
}

TEMPLATE_TEST_CASE("Allocator: a fraction scales the column, too few thrusters fall back",
                   "[allocation][faults]", float, double) {
  using S = TestType;
  const Allocator<S, 8> healthy = heavySetup<S>().allocator();
  Vector6<S> tau;
  tau << S(15), S(-8), S(12), S(0.4), S(-0.2), S(1.5);

  // Thruster 2 gives half its commanded thrust: B's column halved, B u = tau with that B,
  // and its thrust (half its command) within half its limits.
  Allocator<S, 8> half = healthy;
  CHECK(half.setHealth(1, S(0.5)));
  CHECK(static_cast<double>((half.effectiveB().col(1) - S(0.5) * healthy.B().col(1)).norm()) <
        tol<S>());
  const auto r = half.allocate(tau, SaturationMethod::kScale);
  CHECK_FALSE(r.saturated);
  CHECK(relMiss(r.achieved, tau) < tol<S>());
  CHECK(std::abs(static_cast<double>(S(0.5) * r.u(1))) <=
        0.5 * static_cast<double>(healthy.forwardLimit()(1)));

  // All four horizontal thrusters dead: surge, sway and yaw cannot be produced. fullRank()
  // says so; the allocation still gives finite thrusts, none to the dead, and the heave,
  // roll and pitch the vertical thrusters reach.
  Allocator<S, 8> vertical_only = healthy;
  bool full = true;
  for (int i = 0; i < 4; ++i) full = vertical_only.setHealth(i, S(0));
  CHECK_FALSE(full);
  CHECK_FALSE(vertical_only.fullRank());
  const auto v = vertical_only.allocate(tau, SaturationMethod::kScale);
  CHECK(v.u.allFinite());
  for (int i = 0; i < 4; ++i) CHECK(v.u(i) == S(0));
  for (int j : {2, 3, 4})
    CHECK(std::abs(static_cast<double>(v.achieved(j) - tau(j))) <
          1e-3 * static_cast<double>(tau.norm()));
  CHECK(std::abs(static_cast<double>(v.achieved(0))) < 1e-3);
}

TEMPLATE_TEST_CASE(
    "Controller::setThrusterHealth: law and output together, the dead get "
    "nothing",
    "[control][faults]", float, double) {
  using S = TestType;
  const auto params = defaultControllerParams<S>(ControllerKind::kDlismc);
  auto c = makeThrusterIsmc(params, bluerov2HeavyWu2018<S>(), heavySetup<S>(), false);
  Reference<S> ref;
  ref.eta_d.setZero();
  ref.eta_d(0) = S(1);
  ref.eta_d_dot.setZero();
  ref.eta_d_ddot.setZero();
  const Vector6<S> zero = Vector6<S>::Zero();
  c.update(S(0), zero, zero, ref);
  CHECK(c.outputStatus().u_sent(2) != S(0));  // thruster 3 is used for surge

  CHECK(c.setThrusterHealth(2, S(0)));
  CHECK(c.output().allocator().health()(2) == S(0));
  CHECK(c.law().speed().actuation().allocator().health()(2) == S(0));
  CHECK(c.output().failed(2));
  const auto commands = c.outputStatus().commands[2];
  for (int k = 1; k < 5; ++k) {
    c.update(S(k) * params.period, zero, zero, ref);
    CHECK(c.outputStatus().u_sent(2) == S(0));
    CHECK_FALSE(c.outputStatus().sent[2]);
    CHECK(c.outputStatus().sent[0]);  // the others go on
    // The law's achieved force and the output's sent force agree: one allocation.
    CHECK(relMiss(c.law().speed().actuation().last().achieved, c.outputStatus().tau_sent) <
          tol<S>());
  }
  CHECK(c.outputStatus().commands[2] == commands);
  // The surge request is still produced by the others (B u = the law's force).
  CHECK(static_cast<double>(c.outputStatus().tau_sent(0)) > 0.0);

  // A law without an allocation of its own (PID): only the output changes.
  ThrusterController<Pid<S>, 8, 14> pid(defaultControllerParams<S>(ControllerKind::kPid),
                                        heavySetup<S>(), false);
  CHECK(pid.setThrusterHealth(0, S(0.25)));
  CHECK(pid.output().allocator().health()(0) == S(0.25));
  CHECK_FALSE(pid.output().failed(0));
}

TEMPLATE_TEST_CASE("Allocator: a stuck thruster's known thrust is fed forward",
                   "[allocation][faults]", float, double) {
  // Thruster 5 (vertical) holds 20 N whatever it is sent. Told it is stuck at 20 N, the
  // allocation gives it nothing and the others the rest of the request: the force the
  // thrusters really give (B_healthy u + b_5 20 N) is the request. Told it is dead, the
  // allocation ignores its 20 N, which the vehicle then receives as a disturbance.
  using S = TestType;
  const auto setup = heavySetup<S>();
  Allocator<S, 8> stuck = setup.allocator();
  Allocator<S, 8> dead = setup.allocator();
  const S held(20);
  REQUIRE(stuck.setStuck(4, held));
  REQUIRE(dead.setHealth(4, S(0)));
  const Vector6<S> b5 = setup.matrix().col(4);
  Vector6<S> tau;
  tau << S(15), S(-8), S(10), S(1), S(0.5), S(-2);
  for (const SaturationMethod m :
       {SaturationMethod::kNone, SaturationMethod::kScale, SaturationMethod::kRedistribute}) {
    const auto a = stuck.allocate(tau, m);
    const auto d = dead.allocate(tau, m);
    CHECK(a.u(4) == S(0));
    CHECK_FALSE(a.saturated);
    const Vector6<S> real_stuck = dead.force(a.u) + b5 * held;
    const Vector6<S> real_dead = dead.force(d.u) + b5 * held;
    CHECK(relMiss(real_stuck, tau) < tol<S>());
    CHECK(relMiss(a.achieved, tau) < tol<S>());  // achieved includes the stuck thrust
    CHECK(relMiss(real_dead, tau) > 0.5);
  }
  CHECK(stuck.stuckThrust()(4) == held);
  // force() of any command includes the held thrust.
  const Eigen::Matrix<S, 8, 1> zero = Eigen::Matrix<S, 8, 1>::Zero();
  CHECK(relMiss(stuck.force(zero), Vector6<S>(b5 * held)) < tol<S>());
  // Back in service, nothing is fed forward any more.
  stuck.setHealth(4, S(1));
  CHECK(stuck.stuckThrust().isZero());
  CHECK(stuck.force(zero).norm() == S(0));
  // A non-finite thrust or an index outside the thrusters changes nothing.
  Allocator<S, 8> same = setup.allocator();
  same.setStuck(4, std::numeric_limits<S>::quiet_NaN());
  same.setStuck(8, held);
  CHECK(same.health().minCoeff() == S(1));
  CHECK(same.stuckThrust().isZero());
}

TEMPLATE_TEST_CASE("Controller: a stuck thruster is sent nothing, its force is in tau_sent",
                   "[control][faults]", float, double) {
  using S = TestType;
  const auto setup = heavySetup<S>();
  ControllerParams<S> p = defaultControllerParams<S>(ControllerKind::kDlismc);
  auto c = makeThrusterIsmc(p, bluerov2HeavyWu2018<S>(), setup, false);
  const Vector6<S> eta = Vector6<S>::Zero(), nu = Vector6<S>::Zero();
  Reference<S> ref;
  ref.eta_d << S(0.5), S(0), S(0.2), S(0), S(0), S(0.1);
  c.update(S(0), eta, nu, ref);
  const S held(12);
  REQUIRE(c.setThrusterStuck(4, held));
  for (int k = 1; k < 5; ++k) {
    c.update(S(0.1) * S(k), eta, nu, ref);
    const auto& out = c.outputStatus();
    CHECK(out.u_sent(4) == S(0));
    CHECK_FALSE(out.sent[4]);
    // tau_sent is what the thrusters give: the others' commands plus the stuck 12 N.
    const auto& alloc = c.output().allocator();
    Eigen::Matrix<S, 8, 1> u = out.u_sent;
    const Vector6<S> b5 = setup.matrix().col(4);
    const Vector6<S> given = alloc.effectiveB() * u + b5 * held;
    CHECK(relMiss(out.tau_sent, given) < tol<S>());
    // The law's allocation was told too: its achieved force includes the stuck thrust.
    CHECK(c.law().speed().actuation().allocator().stuckThrust()(4) == held);
  }
}
