#pragma once
/// \file
/// A waypoint mission as a smooth reference: straight legs between given poses, each flown
/// rest to rest with an S-curve speed profile (docs/equations.md, W-1).
///
/// Leg i runs from pose p_i to p_{i+1} along eta_d = p_i + sigma(t) (p_{i+1} - p_i), with
/// the path parameter sigma going from 0 to 1. Its rate follows a trapezoid whose ramps are
/// smoothstep blends, sigma_dot = w (3u^2 - 2u^3) over the ramp time T_a = 1.5 w / a, so that
/// sigma, sigma_dot and sigma_ddot are continuous and zero at both ends of the leg:
/// eta_d, eta_d_dot and eta_d_ddot are continuous at every waypoint, and the vehicle comes to
/// rest there (a point turn, as an ROV flies a survey). The largest rate w and acceleration a
/// of sigma are the tightest of the limits divided by the leg's extent, so the linear speed
/// |d(x,y,z)/dt| never exceeds the leg's speed, the linear acceleration never exceeds
/// `acceleration`, and every Euler-angle rate and acceleration stays within
/// `angular_rate` and `angular_acceleration`. Before t = 0 and after the last leg the reference
/// holds the first / last pose.
///
/// Stateless and analytic: evaluate(t) needs no integration, any t can be asked in any order
/// (the feasibility check samples it), the cost is O(count) per call. Fixed size (capacity a
/// template parameter), no heap, no exceptions, no I/O.
#include <array>
#include <cmath>

#include "uuvtrack/core/describe.hpp"
#include "uuvtrack/core/types.hpp"
#include "uuvtrack/guidance/reference.hpp"

namespace uuvtrack {

/// Straight legs between up to Capacity poses, flown with speed and acceleration limits.
/// Angles are interpolated as given (no wrapping): write psi = 3.3 rather than -2.98 to turn
/// the short way from psi = 3.
/// Members are documented in describe() (docs/parameters.md).
template <class Scalar_, int Capacity>
struct WaypointParams {
  using Scalar = Scalar_;
  static_assert(Capacity >= 2, "a mission needs room for two poses");
  static constexpr int kCapacity = Capacity;

  std::array<Vector6<Scalar>, Capacity> poses{};
  int count = 0;  ///< the list's length: poses p_0 ... p_{count-1} are given
  std::array<Scalar, Capacity> leg_speeds{};
  int leg_speed_count = 0;  ///< the list's length: leg_speeds[0 .. leg_speed_count-1] are given
  Scalar speed = Scalar(0.5);
  Scalar acceleration = Scalar(0.05);
  Scalar angular_rate = Scalar(0.1);
  Scalar angular_acceleration = Scalar(0.02);

  template <class Self, class V>
  static void describe(Self& p, V& v) {
    using std::array;
    constexpr Scalar kPosition = Scalar(1e6), kRate = Scalar(1e2);
    v.vectorList(UUVTRACK_NVP(p, poses), p.count,
                 magnitude("m, rad", "waypoints: x y z phi theta psi each (at least 2)", kPosition)
                     .list()
                     .require());
    v.numberList(UUVTRACK_NVP(p, leg_speeds), p.leg_speed_count,
                 nonNegative("m/s", "speed of each leg (none, or one per leg; 0: `speed`)", kRate));
    v.number(UUVTRACK_NVP(p, speed), positive("m/s", "largest linear speed of a leg", kRate));
    v.number(UUVTRACK_NVP(p, acceleration),
             positive("m/s^2", "largest linear acceleration", kRate));
    v.number(UUVTRACK_NVP(p, angular_rate),
             positive("rad/s", "largest rate of each Euler angle", kRate));
    v.number(UUVTRACK_NVP(p, angular_acceleration),
             positive("rad/s^2", "largest acceleration of each Euler angle", kRate));
  }

  /// The speed leg i flies at [m/s].
  Scalar legSpeed(int i) const {
    if (i < leg_speed_count && leg_speeds[static_cast<std::size_t>(i)] > Scalar(0))
      return leg_speeds[static_cast<std::size_t>(i)];
    return speed;
  }

  /// The S-curve of one leg in the path parameter sigma in [0, 1].
  struct Leg {
    Scalar rate = Scalar(0);    ///< cruise sigma_dot w [1/s]
    Scalar ramp = Scalar(0);    ///< ramp time T_a [s]
    Scalar cruise = Scalar(0);  ///< cruise time T_c [s]
    Scalar duration() const { return Scalar(2) * ramp + cruise; }
  };

  /// The profile of leg i (from poses[i] to poses[i + 1]); a zero leg has duration 0.
  Leg leg(int i) const {
    using std::abs;
    using std::sqrt;
    const Vector6<Scalar> d =
        poses[static_cast<std::size_t>(i) + 1] - poses[static_cast<std::size_t>(i)];
    const Scalar length = d.template head<3>().norm();
    const Scalar turn = d.template tail<3>().cwiseAbs().maxCoeff();
    Scalar w = Scalar(0), a = Scalar(0);
    bool any = false;
    auto limit = [&](Scalar extent, Scalar rate_limit, Scalar accel_limit) {
      if (!(extent > Scalar(0))) return;
      const Scalar wi = rate_limit / extent, ai = accel_limit / extent;
      w = any && w < wi ? w : wi;
      a = any && a < ai ? a : ai;
      any = true;
    };
    limit(length, legSpeed(i), acceleration);
    limit(turn, angular_rate, angular_acceleration);
    Leg l;
    if (!any) return l;
    // Ramp: peak sigma_ddot = 1.5 w / T_a = a; both ramps cover w T_a of sigma.
    if (Scalar(1.5) * w * w / a >= Scalar(1)) {  // no room to cruise: the ramps meet
      l.rate = sqrt(a / Scalar(1.5));
      l.ramp = Scalar(1.5) * l.rate / a;
      return l;
    }
    l.rate = w;
    l.ramp = Scalar(1.5) * w / a;
    l.cruise = (Scalar(1) - w * l.ramp) / w;
    return l;
  }

  /// Time at which the mission reaches its last pose [s].
  Scalar duration() const {
    Scalar total = Scalar(0);
    for (int i = 0; i + 1 < count; ++i) total += leg(i).duration();
    return total;
  }

  /// eta_d, eta_d_dot, eta_d_ddot at time t [s].
  Reference<Scalar> evaluate(Scalar t) const {
    Reference<Scalar> ref;
    if (count < 1) return ref;
    ref.eta_d = poses[0];
    if (!(t > Scalar(0))) return ref;
    Scalar start = Scalar(0);
    for (int i = 0; i + 1 < count; ++i) {
      const Leg l = leg(i);
      const Scalar end = start + l.duration();
      if (t < end) {
        Scalar s = Scalar(0), s1 = Scalar(0), s2 = Scalar(0);
        profile(l, t - start, s, s1, s2);
        const Vector6<Scalar>& p0 = poses[static_cast<std::size_t>(i)];
        const Vector6<Scalar> d = poses[static_cast<std::size_t>(i) + 1] - p0;
        ref.eta_d = p0 + s * d;
        ref.eta_d_dot = s1 * d;
        ref.eta_d_ddot = s2 * d;
        return ref;
      }
      start = end;
    }
    ref.eta_d = poses[static_cast<std::size_t>(count) - 1];
    return ref;
  }

  /// sigma, sigma_dot, sigma_ddot of leg l at tau in [0, duration).
  static void profile(const Leg& l, Scalar tau, Scalar& s, Scalar& s1, Scalar& s2) {
    const Scalar total = l.duration();
    const bool decelerating = tau > l.ramp + l.cruise;
    const Scalar r = decelerating ? total - tau : tau;  // time from the nearer end
    if (r < l.ramp) {
      const Scalar u = r / l.ramp;
      s = l.rate * l.ramp * u * u * u * (Scalar(1) - Scalar(0.5) * u);
      s1 = l.rate * u * u * (Scalar(3) - Scalar(2) * u);
      s2 = Scalar(6) * l.rate / l.ramp * u * (Scalar(1) - u);
    } else {
      s = Scalar(0.5) * l.rate * l.ramp + l.rate * (r - l.ramp);
      s1 = l.rate;
      s2 = Scalar(0);
    }
    if (decelerating) {
      s = Scalar(1) - s;
      s2 = -s2;
    }
  }
};

/// Checks a mission beyond the ranges of its fields: at least two poses, not all one pose (a
/// mission that goes nowhere is a set point written by mistake), and either no leg speeds or
/// one per leg. Field names as described.
template <class Scalar, int Capacity>
inline ValidationResult validate(const WaypointParams<Scalar, Capacity>& p) {
  const ValidationResult fields = validateFields(p);
  if (!fields.ok) return fields;
  if (p.count < 2 || p.count > Capacity)
    return ValidationResult::failure("poses", "needs at least 2 poses (and at most the capacity)");
  bool moves = false;
  for (int i = 1; i < p.count; ++i)
    moves = moves || p.poses[static_cast<std::size_t>(i)] != p.poses[0];
  if (!moves)
    return ValidationResult::failure("poses", "every pose is the first: the mission goes nowhere");
  if (p.leg_speed_count != 0 && p.leg_speed_count != p.count - 1)
    return ValidationResult::failure("leg_speeds", "needs one speed per leg (count of poses - 1)");
  return ValidationResult::success();
}

}  // namespace uuvtrack
