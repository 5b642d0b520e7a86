// The plant's restart policy (RestartOptions): CVODE continues without a re-init only when
// nothing is discontinuous at the sample, and gives the same trajectory as re-initialising.
#include <catch2/catch.hpp>

#include <cmath>

#include "plant/plant.hpp"

using namespace uuvtrack;
using namespace uuvtrack::sim;

namespace {

/// The paper's thrust limit, Sec. 5.1 [N, N m].
constexpr double kThrustLimit = 200;

Disturbance paperDisturbance() {
  Disturbance d;
  d.amplitude << 10, 9, 3, 4, 2, 6;
  d.omega << 0.6, 0.5, 0.4, 0.45, 0.3, 0.1;
  return d;
}

Vec12 startState() {
  Vec12 x = Vec12::Zero();
  x.head<6>() << 1, 2, 3, 0.1, -0.05, 0.3;
  x.tail<6>() << 0.3, -0.1, 0.05, 0.02, -0.01, 0.04;
  return x;
}

Vector6<double> thrust(int k) {
  // Piecewise constant with holds: changes at every third sample only.
  Vector6<double> tau;
  const double a = static_cast<double>(k / 3);
  tau << 50 + 10 * std::sin(a), -20, 15 * std::cos(a), 3, -2 + std::sin(a), 1;
  return tau;
}

}  // namespace

TEST_CASE("plant: a held thrust continues without re-init and matches re-initialising",
          "[sim][plant]") {
  const VehicleParams<double> v;
  SolverOptions o;  // the default tolerances of the scenario files
  CvodePlant cont(v, paperDisturbance(), o, 1e-3, kThrustLimit);
  CvodePlant reinit(v, paperDisturbance(), o, 1e-3, kThrustLimit);
  RestartOptions always;
  always.skip_unchanged = false;
  always.reuse_init_step = false;
  reinit.setRestartOptions(always);
  Vec12 xa = startState(), xb = startState();
  for (int k = 0; k < 60; ++k) {
    REQUIRE(cont.advance(0.1 * k, 0.1 * (k + 1), thrust(k), xa).ok);
    REQUIRE(reinit.advance(0.1 * k, 0.1 * (k + 1), thrust(k), xb).ok);
  }
  // 60 samples, thrust changes at 20 of them (k = 0, 3, 6, ...): 40 continuations.
  CHECK(cont.continuations() == 40);
  CHECK(cont.reinits() == 20);
  CHECK(reinit.reinits() == 60);
  CHECK(reinit.continuations() == 0);
  CHECK((xa - xb).cwiseAbs().maxCoeff() < 1e-6);
}

TEST_CASE("plant: a state changed by the caller forces a re-init", "[sim][plant]") {
  const VehicleParams<double> v;
  SolverOptions o;
  CvodePlant plant(v, paperDisturbance(), o, 1e-3, kThrustLimit);
  Vec12 x = startState();
  const Vector6<double> tau = thrust(0);
  REQUIRE(plant.advance(0.0, 0.1, tau, x).ok);
  x(0) += 0.5;  // the caller moves the vehicle: the held-thrust shortcut must not apply
  Vec12 from_changed = x;
  REQUIRE(plant.advance(0.1, 0.2, tau, x).ok);
  CHECK(plant.reinits() == 2);
  CHECK(plant.continuations() == 0);
  // Same as a fresh plant started from the changed state.
  CvodePlant fresh(v, paperDisturbance(), o, 1e-3, kThrustLimit);
  REQUIRE(fresh.advance(0.1, 0.2, tau, from_changed).ok);
  CHECK((x - from_changed).cwiseAbs().maxCoeff() < 1e-9);
}

TEST_CASE("plant: a gap in time forces a re-init", "[sim][plant]") {
  const VehicleParams<double> v;
  SolverOptions o;
  CvodePlant plant(v, paperDisturbance(), o, 1e-3, kThrustLimit);
  Vec12 x = startState();
  const Vector6<double> tau = thrust(0);
  REQUIRE(plant.advance(0.0, 0.1, tau, x).ok);
  REQUIRE(plant.advance(0.1, 0.2, tau, x).ok);
  CHECK(plant.continuations() == 1);
  REQUIRE(plant.advance(0.5, 0.6, tau, x).ok);  // not where the previous call ended
  CHECK(plant.reinits() == 2);
  CHECK(plant.continuations() == 1);
}
