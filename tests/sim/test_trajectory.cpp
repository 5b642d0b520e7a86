// Analytic derivatives of every trajectory type against central finite differences.
#include <catch2/catch.hpp>

#include <vector>

#include "uuvtrack/guidance/trajectory.hpp"

using namespace uuvtrack;

namespace {

template <class Scalar>
std::vector<Trajectory<Scalar>> allTrajectories() {
  std::vector<Trajectory<Scalar>> v;
  Trajectory<Scalar> t;
  t.type = TrajectoryType::kSetpoint;
  t.setpoint.pose << Scalar(5), Scalar(-3), Scalar(4), Scalar(0.1), Scalar(-0.2), Scalar(0.7);
  v.push_back(t);
  t.type = TrajectoryType::kStraightLine;
  t.line.start << Scalar(1), Scalar(2), Scalar(3), Scalar(0), Scalar(0.1), Scalar(-0.4);
  t.line.rate << Scalar(0.5), Scalar(-0.2), Scalar(0.1), Scalar(0), Scalar(0.01), Scalar(0.05);
  v.push_back(t);
  t.type = TrajectoryType::kHelix;  // paper scenario 1 (defaults)
  v.push_back(t);
  t.helix.phase = Scalar(0.3);  // and a shifted, path-consistent one
  t.helix.theta = Scalar(-0.30816907);
  t.helix.psi_rate = Scalar(-0.0785398);
  v.push_back(t);
  t.type = TrajectoryType::kPlanarSine;  // paper scenario 2 (defaults)
  v.push_back(t);
  t.sine.heading = SineHeading::kTangent;
  v.push_back(t);
  return v;
}

}  // namespace

TEMPLATE_TEST_CASE("trajectory derivatives match central differences of eta_d", "[sim][trajectory]",
                   float, double) {
  // Finite differences are taken in double of the double trajectory: step h = 1e-3 s for the
  // first derivative (error ~h^2/6 |eta'''| < 1e-7), 1e-2 s for the second
  // (error ~h^2/12 |eta''''| + 4 eps |eta| / h^2 < 1e-8). Tolerances: 1e-6 (double) and
  // 2e-4 (float, whose own rounding of omega t at t = 100 s is about 1e-5 rad).
  const double tol = std::is_same<TestType, float>::value ? 2e-4 : 1e-6;
  const auto trajs_d = allTrajectories<double>();
  const auto trajs_s = allTrajectories<TestType>();
  REQUIRE(trajs_d.size() == trajs_s.size());
  for (std::size_t n = 0; n < trajs_d.size(); ++n) {
    const Trajectory<double>& td = trajs_d[n];
    const Trajectory<TestType>& ts = trajs_s[n];
    for (double t : {0.0, 3.7, 20.0, 41.3, 77.7, 99.9}) {
      const double h1 = 1e-3, h2 = 1e-2;
      const Vector6<double> fd1 =
          (td.evaluate(t + h1).eta_d - td.evaluate(t - h1).eta_d) / (2 * h1);
      const Vector6<double> fd2 =
          (td.evaluate(t + h2).eta_d - 2 * td.evaluate(t).eta_d + td.evaluate(t - h2).eta_d) /
          (h2 * h2);
      const Reference<TestType> r = ts.evaluate(static_cast<TestType>(t));
      for (int i = 0; i < 6; ++i) {
        INFO("trajectory " << n << " t = " << t << " component " << i);
        CHECK(static_cast<double>(r.eta_d_dot(i)) == Approx(fd1(i)).margin(tol));
        CHECK(static_cast<double>(r.eta_d_ddot(i)) == Approx(fd2(i)).margin(tol));
        CHECK(static_cast<double>(r.eta_d(i)) ==
              Approx(td.evaluate(t).eta_d(i))
                  .margin(std::is_same<TestType, float>::value ? 1e-4 : 1e-12));
      }
    }
  }
}

TEST_CASE("paper trajectories have the printed values", "[sim][trajectory]") {
  const double w = 0.025 * 3.14159265358979323846;
  Trajectory<double> s1;
  s1.type = TrajectoryType::kHelix;
  const Reference<double> r1 = s1.evaluate(30.0);
  CHECK(r1.eta_d(0) == Approx(10 * std::sin(w * 30)));
  CHECK(r1.eta_d(1) == Approx(10 * std::cos(w * 30)));
  CHECK(r1.eta_d(2) == Approx(1 + 0.25 * 30));
  CHECK(r1.eta_d(3) == 0.0);
  CHECK(r1.eta_d(4) == Approx(std::atan(1 / 3.14159265358979323846)));
  CHECK(r1.eta_d(5) == Approx(w * 30));
  Trajectory<double> s2;
  s2.type = TrajectoryType::kPlanarSine;
  const Reference<double> r2 = s2.evaluate(30.0);
  CHECK(r2.eta_d(0) == Approx(0.25 * 30));
  CHECK(r2.eta_d(1) == Approx(10 * std::sin(w * 30)));
  CHECK(r2.eta_d(2) == 0.0);
  CHECK(r2.eta_d(5) == Approx(std::cos(w * 30)));
  s2.sine.heading = SineHeading::kTangent;  // heading = direction of the path velocity
  const Reference<double> r2t = s2.evaluate(30.0);
  CHECK(r2t.eta_d(5) == Approx(std::atan2(r2t.eta_d_dot(1), r2t.eta_d_dot(0))));
}
