// The CVODE plant against closed-form solutions of single channels of eq. (5)-(6).
#include <catch2/catch.hpp>

#include <cmath>

#include "plant/plant.hpp"
#include "uuvtrack/kinematics/euler_zyx.hpp"

using namespace uuvtrack;
using namespace uuvtrack::sim;

namespace {

/// The paper's thrust limit, Sec. 5.1 [N, N m].
constexpr double kThrustLimit = 200;

SolverOptions tightOptions(SolverMethod method) {
  SolverOptions o;
  o.method = method;
  o.rtol = 1e-10;
  o.atol = 1e-12;
  return o;
}

}  // namespace

TEST_CASE("plant: heave with a held thrust follows the Riccati solution", "[sim][plant]") {
  // Heave alone (phi = theta = 0, only w != 0) decouples in eq. (6):
  //   m0 w_dot = F - dt1 w^2 - dt2 w  (w >= 0),  z_dot = w.
  // With the roots w1 > 0 > w2 of dt1 w^2 + dt2 w - F:
  //   (w - w1) / (w - w2) = (w0 - w1) / (w0 - w2) exp(-(dt1/m0)(w1 - w2) t).
  const SolverMethod method = GENERATE(SolverMethod::kAdams, SolverMethod::kBdf);
  VehicleParams<double> v;
  const double F = 150, a = v.dt1, b = v.dt2, m = v.m0;
  const double w1 = (-b + std::sqrt(b * b + 4 * a * F)) / (2 * a);
  const double w2 = (-b - std::sqrt(b * b + 4 * a * F)) / (2 * a);
  CvodePlant plant(v, Disturbance{}, tightOptions(method), 1e-3, kThrustLimit);
  Vec12 x = Vec12::Zero();
  Vec6 tau = Vec6::Zero();
  tau(2) = F;
  double z = 0;  // analytic z by quadrature of w (Simpson, fine grid)
  for (int k = 0; k < 30; ++k) {
    const AdvanceResult r = plant.advance(0.1 * k, 0.1 * (k + 1), tau, x);
    REQUIRE(r.ok);
  }
  auto wExact = [&](double t) {
    const double c = (0 - w1) / (0 - w2) * std::exp(-(a / m) * (w1 - w2) * t);
    return (w1 - c * w2) / (1 - c);
  };
  const int n = 3000;
  for (int i = 0; i < n; ++i) {
    const double t0 = 3.0 * i / n, t1 = 3.0 * (i + 1) / n;
    z += (t1 - t0) / 6 * (wExact(t0) + 4 * wExact(0.5 * (t0 + t1)) + wExact(t1));
  }
  CHECK(x(8) == Approx(wExact(3.0)).epsilon(1e-8));
  CHECK(x(2) == Approx(z).epsilon(1e-8));
  for (int i : {0, 1, 3, 4, 5, 6, 7, 9, 10, 11}) CHECK(std::abs(x(i)) < 1e-12);
  CHECK(plant.stats().steps > 30);
  CHECK(plant.stats().rhs_evals >= plant.stats().steps);
}

TEST_CASE("plant: the disturbance is evaluated continuously inside a period", "[sim][plant]") {
  // Linear heave (dt1 = 0): m0 w_dot = -dt2 w + A sin(omega t), closed form below. With
  // omega = 3 rad/s a disturbance held over each 0.1 s period would be off by ~10 %.
  VehicleParams<double> v;
  v.dt1 = 0;
  Disturbance d;
  const double A = 100, om = 3;
  d.amplitude(2) = A;
  d.omega(2) = om;
  CvodePlant plant(v, d, tightOptions(SolverMethod::kAdams), 1e-3, kThrustLimit);
  Vec12 x = Vec12::Zero();
  for (int k = 0; k < 50; ++k) REQUIRE(plant.advance(0.1 * k, 0.1 * (k + 1), Vec6::Zero(), x).ok);
  const double kk = v.dt2 / v.m0, t = 5.0;
  auto wp = [&](double s) {
    return A / v.m0 * (kk * std::sin(om * s) - om * std::cos(om * s)) / (kk * kk + om * om);
  };
  const double w = wp(t) - wp(0) * std::exp(-kk * t);
  CHECK(x(8) == Approx(w).epsilon(1e-7));
}

TEST_CASE("plant: the thrust is clipped to the actuator limit", "[sim][plant]") {
  VehicleParams<double> v;
  SolverOptions o = tightOptions(SolverMethod::kAdams);
  CvodePlant p1(v, Disturbance{}, o, 1e-3, kThrustLimit),
      p2(v, Disturbance{}, o, 1e-3, kThrustLimit);
  Vec12 x1 = Vec12::Zero(), x2 = Vec12::Zero();
  Vec6 big = Vec6::Constant(900), lim = Vec6::Constant(kThrustLimit);
  REQUIRE(p1.advance(0, 0.1, big, x1).ok);
  REQUIRE(p2.advance(0, 0.1, lim, x2).ok);
  CHECK((x1 - x2).norm() < 1e-14);
  CHECK(x1(6) > 0.01);
}

TEST_CASE("plant: the right-hand side is etaDot and Model::accelerations", "[sim][plant]") {
  VehicleParams<double> v;
  Disturbance d;
  d.amplitude << 10, 9, 3, 4, 2, 6;
  d.omega << 0.6, 0.5, 0.4, 0.45, 0.3, 0.1;
  CvodePlant plant(v, d, SolverOptions{}, 1e-3, kThrustLimit);
  Vec12 x;
  x << 1, 2, 3, 0.2, -0.3, 1.1, 0.5, -0.2, 0.1, 0.05, -0.04, 0.3;
  Vec6 tau;
  tau << 50, -20, 10, 3, -4, 5;
  const Vec12 xd = plant.derivative(2.5, x, tau);
  Vec6 eta_dot;
  etaDot<double>(x.head<6>(), x.tail<6>(), eta_dot);
  const Model<double> model(v);
  const Vec6 nu_dot = model.accelerations(x.head<6>(), x.tail<6>(), tau, d.evaluate(2.5));
  CHECK((xd.head<6>() - eta_dot).norm() < 1e-14);
  CHECK((xd.tail<6>() - nu_dot).norm() < 1e-12);
}

TEST_CASE("plant: numerical failure is reported with the time and the CVODE flag", "[sim][plant]") {
  SECTION("attitude at the gimbal-lock guard") {
    CvodePlant plant(VehicleParams<double>{}, Disturbance{}, SolverOptions{}, 1e-3, kThrustLimit);
    Vec12 x = Vec12::Zero();
    x(4) = 1.5707963 - 1e-4;  // |cos theta| = 1e-4 < 1e-3
    const AdvanceResult r = plant.advance(3.0, 3.1, Vec6::Zero(), x);
    CHECK_FALSE(r.ok);
    CHECK(r.flag < 0);
    CHECK_THAT(r.message, Catch::Matchers::Contains("gimbal-lock") &&
                              Catch::Matchers::Contains("t = 3.0") &&
                              Catch::Matchers::Contains("RHSFUNC"));
  }
  SECTION("too much work") {
    SolverOptions o;
    o.max_steps = 2;
    CvodePlant plant(VehicleParams<double>{}, Disturbance{}, o, 1e-3, kThrustLimit);
    Vec12 x = Vec12::Zero();
    const AdvanceResult r = plant.advance(0, 0.1, Vec6::Constant(200), x);
    CHECK_FALSE(r.ok);
    CHECK_THAT(r.message, Catch::Matchers::Contains("CV_TOO_MUCH_WORK"));
  }
}
