// The waypoint reference (include/uuvtrack/guidance/waypoints.hpp): continuous eta_d,
// eta_d_dot and eta_d_ddot at every waypoint, derivatives that match finite differences,
// the speed and acceleration limits kept, and the scenario reader's `waypoints` type.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "config/scenario.hpp"
#include "uuvtrack/guidance/trajectory.hpp"
#include "uuvtrack/guidance/waypoints.hpp"

using namespace uuvtrack;

namespace {

template <class S>
using Mission = WaypointParams<S, 8>;

/// A mission with a long leg (cruise), a short one (no room to cruise), a point turn, a
/// leg that moves and turns at once, and a leg with its own speed.
template <class S>
Mission<S> testMission() {
  Mission<S> m;
  const S pi = S(3.14159265358979);
  m.count = 6;
  m.poses[0] << S(0), S(0), S(2), S(0), S(0), S(0);
  m.poses[1] << S(12), S(0), S(2), S(0), S(0), S(0);           // long leg
  m.poses[2] << S(12.5), S(0.2), S(2), S(0), S(0), S(0);       // short leg
  m.poses[3] << S(12.5), S(0.2), S(2), S(0), S(0), pi / S(2);  // point turn
  m.poses[4] << S(12.5), S(6), S(3), S(0.1), S(-0.1), pi;      // move and turn
  m.poses[5] << S(4), S(6), S(3), S(0), S(0), pi;              // own speed
  m.leg_speed_count = 5;
  m.leg_speeds[4] = S(0.3);
  m.speed = S(0.8);
  m.acceleration = S(0.1);
  m.angular_rate = S(0.25);
  m.angular_acceleration = S(0.05);
  return m;
}

/// Tolerances per scalar: float keeps about 7 digits of t (~100 s) and of eta_d.
template <class S>
struct Tol;
template <>
struct Tol<float> {
  static constexpr double kJump = 2e-4, kFd = 2e-2, kLimit = 1e-5;
};
template <>
struct Tol<double> {
  static constexpr double kJump = 1e-8, kFd = 1e-5, kLimit = 1e-12;
};

}  // namespace

TEMPLATE_TEST_CASE("waypoints: eta_d, eta_d_dot, eta_d_ddot continuous at every waypoint",
                   "[guidance][waypoints]", float, double) {
  using S = TestType;
  const Mission<S> m = testMission<S>();
  REQUIRE(validate(m).ok);
  S start = S(0);
  for (int i = 0; i + 1 < m.count; ++i) {
    const auto leg = m.leg(i);
    REQUIRE(leg.duration() > S(0));
    const S end = start + leg.duration();
    // One-sided limits at the waypoint `end`: just before and just after.
    const S h = std::is_same<S, float>::value ? S(1e-3) : S(1e-7);
    const Reference<S> before = m.evaluate(end - h), after = m.evaluate(end + h);
    INFO("waypoint " << i + 1 << " at t = " << end);
    CHECK((before.eta_d - m.poses[static_cast<std::size_t>(i + 1)]).cwiseAbs().maxCoeff() <=
          S(Tol<S>::kJump + 1e-3 * double(h)));
    CHECK((after.eta_d - before.eta_d).cwiseAbs().maxCoeff() <= S(Tol<S>::kJump));
    CHECK((after.eta_d_dot - before.eta_d_dot).cwiseAbs().maxCoeff() <= S(Tol<S>::kJump));
    // eta_d_ddot is continuous (jerk bounded): a jump of at most jerk * 2h.
    CHECK((after.eta_d_ddot - before.eta_d_ddot).cwiseAbs().maxCoeff() <= S(1e-3));
    // At rest at the waypoint: velocity and acceleration zero there.
    const Reference<S> at = m.evaluate(end);
    CHECK(at.eta_d_dot.cwiseAbs().maxCoeff() <= S(Tol<S>::kJump));
    CHECK(at.eta_d_ddot.cwiseAbs().maxCoeff() <= S(1e-3));
    start = end;
  }
  // Before the start and after the end the reference holds the first / last pose.
  CHECK((m.evaluate(S(-1)).eta_d - m.poses[0]).cwiseAbs().maxCoeff() == S(0));
  const Reference<S> last = m.evaluate(m.duration() + S(5));
  CHECK((last.eta_d - m.poses[5]).cwiseAbs().maxCoeff() == S(0));
  CHECK(last.eta_d_dot.cwiseAbs().maxCoeff() == S(0));
}

TEMPLATE_TEST_CASE("waypoints: derivatives match central differences inside the legs",
                   "[guidance][waypoints]", float, double) {
  using S = TestType;
  const Mission<S> m = testMission<S>();
  const S total = m.duration();
  const S h = std::is_same<S, float>::value ? S(1e-2) : S(1e-5);
  for (int k = 1; k < 400; ++k) {
    const S t = total * S(k) / S(400);
    const Reference<S> r = m.evaluate(t), rp = m.evaluate(t + h), rm = m.evaluate(t - h);
    const Vector6<S> d1 = (rp.eta_d - rm.eta_d) / (S(2) * h);
    const Vector6<S> d2 = (rp.eta_d_dot - rm.eta_d_dot) / (S(2) * h);
    INFO("t = " << t);
    CHECK((d1 - r.eta_d_dot).cwiseAbs().maxCoeff() <= S(Tol<S>::kFd));
    // The acceleration has kinks (the jerk jumps at ramp ends): allow h * jerk there.
    CHECK((d2 - r.eta_d_ddot).cwiseAbs().maxCoeff() <= S(Tol<S>::kFd + 0.05 * double(h)));
  }
}

TEMPLATE_TEST_CASE("waypoints: speed and acceleration limits are kept and reached",
                   "[guidance][waypoints]", float, double) {
  using S = TestType;
  const Mission<S> m = testMission<S>();
  const S total = m.duration();
  double max_speed = 0, max_acc = 0, max_rate = 0, max_ang_acc = 0, leg4_speed = 0;
  const double leg4_start = double(total - m.leg(4).duration());
  for (int k = 0; k <= 20000; ++k) {
    const S t = total * S(k) / S(20000);
    const Reference<S> r = m.evaluate(t);
    const double v = double(r.eta_d_dot.template head<3>().norm());
    max_speed = std::max(max_speed, v);
    max_acc = std::max(max_acc, double(r.eta_d_ddot.template head<3>().norm()));
    max_rate = std::max(max_rate, double(r.eta_d_dot.template tail<3>().cwiseAbs().maxCoeff()));
    max_ang_acc =
        std::max(max_ang_acc, double(r.eta_d_ddot.template tail<3>().cwiseAbs().maxCoeff()));
    if (double(t) > leg4_start) leg4_speed = std::max(leg4_speed, v);
  }
  const double tol = Tol<S>::kLimit;
  CHECK(max_speed <= 0.8 * (1 + tol));
  CHECK(max_acc <= 0.1 * (1 + tol));
  CHECK(max_rate <= 0.25 * (1 + tol));
  CHECK(max_ang_acc <= 0.05 * (1 + tol));
  // The limits are the active ones, not merely respected: the long leg cruises at 0.8 m/s,
  // the leg with its own speed at 0.3 m/s, and the peak accelerations are reached.
  CHECK(max_speed == Approx(0.8).epsilon(1e-4));
  CHECK(leg4_speed == Approx(0.3).epsilon(1e-4));
  CHECK(max_acc == Approx(0.1).epsilon(1e-3));
  CHECK(max_ang_acc == Approx(0.05).epsilon(1e-3));
}

TEST_CASE("waypoints: leg timing by hand", "[guidance][waypoints]") {
  // A 12 m leg at 0.8 m/s, 0.1 m/s^2: ramps of T_a = 1.5 v / a = 12 s covering v T_a / 2 =
  // 4.8 m each, a cruise of (12 - 9.6) / 0.8 = 3 s: 27 s in all.
  Mission<double> m = testMission<double>();
  CHECK(m.leg(0).ramp == Approx(12.0).epsilon(1e-12));
  CHECK(m.leg(0).cruise == Approx(3.0).epsilon(1e-12));
  CHECK(m.evaluate(12.0).eta_d(0) == Approx(4.8).epsilon(1e-12));
  CHECK(m.evaluate(13.5).eta_d(0) == Approx(6.0).epsilon(1e-12));  // half way, by symmetry
  // The short leg (0.539 m): no cruise, peak rate sqrt(a / (1.5 L)) in sigma.
  const double length = std::sqrt(0.5 * 0.5 + 0.2 * 0.2);
  CHECK(m.leg(1).cruise == 0.0);
  CHECK(m.leg(1).rate * length == Approx(std::sqrt(0.1 * length / 1.5)).epsilon(1e-12));
  // The point turn of pi/2 at 0.25 rad/s, 0.05 rad/s^2: T_a = 7.5 s, cruise
  // (pi/2 - 1.875) / 0.25 < 0: no cruise, peak rate sqrt(0.05 pi/2 / 1.5) rad/s.
  const double turn = 3.14159265358979 / 2;
  CHECK(m.leg(2).cruise == 0.0);
  CHECK(m.leg(2).rate * turn == Approx(std::sqrt(0.05 * turn / 1.5)).epsilon(1e-12));
}

TEST_CASE("waypoints: validate() needs two poses and one speed per leg", "[guidance][waypoints]") {
  Mission<double> m = testMission<double>();
  REQUIRE(validate(m).ok);
  Mission<double> one = m;
  one.count = 1;
  one.leg_speed_count = 0;
  CHECK_FALSE(validate(one).ok);
  CHECK(std::string(validate(one).field) == "poses");
  Mission<double> speeds = m;
  speeds.leg_speed_count = 3;
  CHECK(std::string(validate(speeds).field) == "leg_speeds");
  Mission<double> nan = m;
  nan.poses[2](1) = std::nan("");
  CHECK(std::string(validate(nan).field) == "poses");
  CHECK(validate(nan).index == 2);
  Mission<double> fast = m;
  fast.speed = 0;
  CHECK(std::string(validate(fast).field) == "speed");
  // The pitch guard of the trajectory applies to every pose.
  Trajectory<double> tr;
  tr.type = TrajectoryType::kWaypoints;
  tr.waypoints.count = 2;
  tr.waypoints.poses[1] << 1, 0, 0, 0, 1.5707, 0;
  CHECK(std::string(validate(tr).field) == "poses");
  CHECK(validate(tr).index == 1);
}

TEST_CASE("waypoints: the scenario reader, dump and cast", "[sim][waypoints]") {
  const std::string text =
      "name: wp\n"
      "duration: 10\n"
      "trajectory:\n"
      "  type: waypoints\n"
      "  poses:\n"
      "    - [0, 0, 1, 0, 0, 0]\n"
      "    - [3, 0, 1, 0, 0, pi/2]\n"
      "    - [3, 4, 1, 0, 0, pi/2]\n"
      "  leg_speeds: [0.2, 0]\n"
      "  acceleration: 0.2\n";
  const sim::Scenario sc = sim::parseScenario(text, "wp.yaml");
  const auto& w = sc.trajectory.waypoints;
  REQUIRE(sc.trajectory.type == TrajectoryType::kWaypoints);
  REQUIRE(w.count == 3);
  CHECK(w.poses[1](5) == Approx(3.14159265358979 / 2));
  CHECK(w.leg_speed_count == 2);
  CHECK(w.legSpeed(0) == 0.2);
  CHECK(w.legSpeed(1) == 0.5);  // 0: the default speed
  CHECK(w.acceleration == 0.2);
  // The dump reads back to the same mission.
  const sim::Scenario back = sim::parseScenario(sim::dumpScenario(sc), "dump.yaml");
  REQUIRE(back.trajectory.waypoints.count == 3);
  for (int i = 0; i < 3; ++i)
    CHECK(back.trajectory.waypoints.poses[static_cast<std::size_t>(i)] ==
          w.poses[static_cast<std::size_t>(i)]);
  CHECK(back.trajectory.waypoints.leg_speeds[0] == 0.2);
  // castParams carries the list and its count.
  const Trajectory<float> f = castParams<Trajectory, float>(sc.trajectory);
  CHECK(f.waypoints.count == 3);
  CHECK(double(f.waypoints.poses[2](1)) == 4.0);
  CHECK(double(f.evaluate(5.0f).eta_d(0)) ==
        Approx(sc.trajectory.evaluate(5.0).eta_d(0)).epsilon(1e-5));

  // Bad lists name their element.
  auto message = [](const std::string& yaml) {
    try {
      sim::parseScenario(yaml, "bad.yaml");
    } catch (const sim::ScenarioError& e) {
      return std::string(e.what());
    }
    return std::string("(accepted)");
  };
  const std::string head = "name: wp\ntrajectory:\n  type: waypoints\n  poses:\n";
  CHECK(message(head + "    - [0, 0, 1, 0, 0, 0]\n    - [1, 2, 3]\n") ==
        "bad.yaml:6: key 'trajectory.poses[1]': expected a list of 6 numbers");
  CHECK(message(head + "    - [0, 0, 1, 0, 0, 0]\n    - [1, 0, 1, 0, 0, .nan]\n") ==
        "bad.yaml:6: key 'trajectory.poses[1][5]': must be finite, got '.nan'");
  CHECK(message(head + "    - [0, 0, 1, 0, 0, 0]\n") ==
        "bad.yaml:4: key 'trajectory.poses': needs at least 2 poses (and at most the capacity)");
  std::string many = head;
  for (int i = 0; i < 33; ++i) many += "    - [" + std::to_string(i) + ", 0, 0, 0, 0, 0]\n";
  CHECK(message(many) == "bad.yaml:4: key 'trajectory.poses': at most 32 entries, got 33");
}
