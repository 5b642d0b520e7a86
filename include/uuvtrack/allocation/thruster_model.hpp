#pragma once
/// \file
/// A thruster for the plant: command -> steady thrust through a dead band and a thrust curve
/// (a fixed-size table, piecewise linear), clamped to forward and reverse limits, reached
/// through a first-order spin-up lag with time constant T:
///     thrust_ss(c) = clamp(curve(c') if |c - c_0| > dead band else 0, -reverse, forward)
///     T d(thrust)/dt = thrust_ss(c) - thrust
/// with c' = c, or c' = 2 c_0 - c for a reversed propeller (the curve mirrored about the
/// neutral command: the same ESC command pushes the other way, as a thruster wired or
/// propped in reverse does). The command is whatever the table is in (e.g. ESC pulse width
/// in us, or a normalised [-1, 1]); the table's commands strictly increase, its thrusts do
/// not fall. Fixed size (at most K points, a template parameter; `points` of them used), no
/// heap.
#include <array>
#include <cmath>

#include "uuvtrack/allocation/thruster_config.hpp"
#include "uuvtrack/core/describe.hpp"
#include "uuvtrack/core/validation.hpp"

namespace uuvtrack {

/// One point of a thrust curve.
/// Members are documented in describe() (docs/parameters.md).
template <class Scalar_>
struct ThrustCurvePoint {
  using Scalar = Scalar_;
  Scalar command = Scalar(0);
  Scalar thrust = Scalar(0);

  template <class Self, class V>
  static void describe(Self& p, V& v) {
    v.number(UUVTRACK_NVP(p, command),
             magnitude("-", "command, in the table's units", Scalar(1e6)));
    v.number(UUVTRACK_NVP(p, thrust), magnitude("N", "steady thrust at that command", Scalar(1e7)));
  }
};

/// Parameters of one thruster with a thrust curve of at most K points.
/// Members are documented in describe() (docs/parameters.md).
template <class Scalar_, int K_>
struct ThrusterModelParams {
  using Scalar = Scalar_;
  static constexpr int K = K_;
  static_assert(K >= 2 && K <= 16, "a thrust curve has 2 to 16 points");
  std::array<ThrustCurvePoint<Scalar>, K> curve{};
  int points = K;  ///< the curve's length: curve[0 .. points-1] are in use
  bool reversed = false;
  Scalar neutral = Scalar(0);
  Scalar dead_band = Scalar(0);
  Scalar forward_limit = Scalar(0);
  Scalar reverse_limit = Scalar(0);
  Scalar time_constant = Scalar(0);

  template <class Self, class V>
  static void describe(Self& p, V& v) {
    const Scalar kForce(1e7);
    v.sectionList(UUVTRACK_NVP(p, curve), p.points,
                  "thrust curve: at least two {command, thrust} points, commands strictly rising");
    v.flag(UUVTRACK_NVP(p, reversed),
           "the propeller pushes the other way: the curve mirrored about neutral");
    v.number(UUVTRACK_NVP(p, neutral),
             magnitude("-", "command of zero thrust c_0 (e.g. 1500 us)", Scalar(1e6)));
    v.number(
        UUVTRACK_NVP(p, dead_band),
        nonNegative("-", "half width of the zero-thrust band around neutral c_0", Scalar(1e6)));
    v.number(UUVTRACK_NVP(p, forward_limit), positive("N", "largest forward thrust", kForce));
    v.number(UUVTRACK_NVP(p, reverse_limit),
             positive("N", "largest reverse thrust (magnitude)", kForce));
    v.number(UUVTRACK_NVP(p, time_constant),
             nonNegative("s", "first-order spin-up time constant (0: none)", Scalar(1e3)));
  }
};

/// Every number in range, and the curve physical: at least two points, commands strictly
/// increasing and thrusts not falling ("curve[i].command" / "curve[i].thrust"), the zero-
/// thrust band around neutral inside the curve ("dead_band"), and each limit no larger than
/// the thrust the curve can give that way (a larger one is never reached: the allocation
/// would count on thrust the thruster does not have).
template <class Scalar, int K>
inline ValidationResult validate(const ThrusterModelParams<Scalar, K>& p) {
  const ValidationResult fields = validateFields(p);
  if (!fields.ok) return fields;
  if (p.points < 2) return ValidationResult::failure("curve", "at least two points");
  const auto& q = p.curve;
  auto at = [](int i, const char* field, const char* message) {
    ValidationResult r = ValidationResult::failure(field, message);
    detail::FieldPath path;
    path.push("curve", i);
    path.write(field, r.field);
    return r;
  };
  for (int i = 1; i < p.points; ++i) {
    const auto k = static_cast<std::size_t>(i);
    if (!(q[k].command > q[k - 1].command)) return at(i, "command", "curve commands must increase");
    if (q[k].thrust < q[k - 1].thrust)
      return at(i, "thrust", "thrust must not fall as the command rises");
  }
  const auto last = static_cast<std::size_t>(p.points - 1);
  if (!(p.neutral - p.dead_band > q[0].command && p.neutral + p.dead_band < q[last].command))
    return ValidationResult::failure("dead_band",
                                     "neutral +- dead_band must lie inside the curve's commands");
  if (p.forward_limit > q[last].thrust)
    return ValidationResult::failure(
        "forward_limit", "above the largest thrust of the curve (it would never be reached)");
  if (p.reverse_limit > -q[0].thrust)
    return ValidationResult::failure(
        "reverse_limit", "above the largest reverse thrust of the curve (never reached)");
  return ValidationResult::success();
}

/// Thruster with state `thrust()`. step() integrates the lag exactly over dt for a command
/// held constant; derivative() is the right-hand side for a plant's own integrator.
template <class Scalar_, int K_>
class ThrusterModel {
 public:
  using Scalar = Scalar_;
  using Params = ThrusterModelParams<Scalar, K_>;
  static constexpr int K = K_;

  explicit ThrusterModel(const Params& p, Scalar initial_thrust = Scalar(0))
      : p_(p), thrust_(initial_thrust) {}

  const Params& params() const { return p_; }
  Scalar thrust() const { return thrust_; }
  void reset(Scalar thrust) { thrust_ = thrust; }

  /// The table, piecewise linear, held constant beyond its ends (as tabulated: a reversed
  /// propeller's mirror is applied by command() and steadyThrust()).
  Scalar curve(Scalar c) const {
    const auto& q = p_.curve;
    const std::size_t kLast = static_cast<std::size_t>(p_.points) - 1;
    if (c <= q[0].command) return q[0].thrust;
    if (c >= q[kLast].command) return q[kLast].thrust;
    std::size_t i = 0;
    while (i + 1 < kLast && c > q[i + 1].command) ++i;
    const auto& a = q[i];
    const auto& b = q[i + 1];
    const Scalar t = (c - a.command) / (b.command - a.command);
    return a.thrust + t * (b.thrust - a.thrust);
  }

  /// The command whose steady thrust is `thrust` (the inverse of the curve on its rising
  /// segments, mirrored for a reversed propeller): what a thruster controller sends for a
  /// thrust setpoint. 0 gives neutral; a thrust beyond the table gives the end command.
  /// The flat segments (the zero-thrust band) are skipped, so the inverse is unique.
  Scalar command(Scalar thrust) const {
    const Scalar c = tableCommand(thrust);
    return p_.reversed ? Scalar(2) * p_.neutral - c : c;
  }

  /// Steady thrust of command c: dead band, curve (mirrored when reversed), limits.
  Scalar steadyThrust(Scalar c) const {
    using std::abs;
    if (abs(c - p_.neutral) <= p_.dead_band) return Scalar(0);
    Scalar f = curve(p_.reversed ? Scalar(2) * p_.neutral - c : c);
    if (f > p_.forward_limit) f = p_.forward_limit;
    if (f < -p_.reverse_limit) f = -p_.reverse_limit;
    return f;
  }

  /// d(thrust)/dt for command c (thrust jumps when the time constant is 0: use step()).
  Scalar derivative(Scalar c) const {
    if (!(p_.time_constant > Scalar(0))) return Scalar(0);
    return (steadyThrust(c) - thrust_) / p_.time_constant;
  }

  /// Holds c for dt and returns the new thrust: thrust += (1 - exp(-dt / T)) (ss - thrust).
  Scalar step(Scalar c, Scalar dt) {
    using std::exp;
    const Scalar ss = steadyThrust(c);
    if (!(p_.time_constant > Scalar(0))) {
      thrust_ = ss;
    } else {
      thrust_ += (Scalar(1) - exp(-dt / p_.time_constant)) * (ss - thrust_);
    }
    return thrust_;
  }

 private:
  /// The inverse of the table as tabulated.
  Scalar tableCommand(Scalar thrust) const {
    const auto& q = p_.curve;
    const std::size_t last = static_cast<std::size_t>(p_.points) - 1;
    if (thrust == Scalar(0)) return p_.neutral;
    if (thrust <= q[0].thrust) return q[0].command;
    if (thrust >= q[last].thrust) return q[last].command;
    for (std::size_t i = 0; i < last; ++i) {
      const auto& a = q[i];
      const auto& b = q[i + 1];
      if (b.thrust > a.thrust && thrust >= a.thrust && thrust <= b.thrust)
        return a.command + (thrust - a.thrust) / (b.thrust - a.thrust) * (b.command - a.command);
    }
    return p_.neutral;  // not reached for a rising table
  }

  Params p_;
  Scalar thrust_;
};

}  // namespace uuvtrack
