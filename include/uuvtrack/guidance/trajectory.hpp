#pragma once
/// \file
/// Analytic reference trajectories: eta_d(t) with its first and second time derivatives.
///
/// Each trajectory is a plain parameter aggregate with `evaluate(t) -> Reference`; the
/// tagged `Trajectory` holds one of them (no heap, no virtual) so a scenario can choose the
/// type at run time. Units: [m] and [rad] for eta_d, [s] for t. NED frame, z down.
#include <cmath>

#include "uuvtrack/core/describe.hpp"
#include "uuvtrack/core/types.hpp"
#include "uuvtrack/guidance/reference.hpp"
#include "uuvtrack/guidance/waypoints.hpp"

namespace uuvtrack {

/// Sanity ranges of the trajectory parameters: positions [m], angles [rad], rates [m/s,
/// rad/s] (they bound a file's numbers; gimbal lock is checked by validate(Trajectory)).
template <class Scalar>
struct TrajectoryRange {
  static constexpr Scalar kPosition = Scalar(1e6);
  static constexpr Scalar kAngle = Scalar(1e3);
  static constexpr Scalar kRate = Scalar(1e2);
};

/// A constant pose: eta_d = pose, eta_d_dot = eta_d_ddot = 0.
/// Members are documented in describe() (docs/parameters.md).
template <class Scalar_>
struct SetpointParams {
  using Scalar = Scalar_;
  Vector6<Scalar> pose = Vector6<Scalar>::Zero();

  template <class Self, class V>
  static void describe(Self& p, V& v) {
    v.vector(UUVTRACK_NVP(p, pose),
             magnitude("m, rad", "eta_d: x y z phi theta psi", TrajectoryRange<Scalar>::kPosition)
                 .list()
                 .require());
  }

  Reference<Scalar> evaluate(Scalar /*t*/) const {
    Reference<Scalar> ref;
    ref.eta_d = pose;
    return ref;
  }
};

/// Every component of eta moving at a constant rate: eta_d = start + rate t.
/// (A straight path at constant speed with constant attitude when the angle rates are 0.)
/// Members are documented in describe() (docs/parameters.md).
template <class Scalar_>
struct StraightLineParams {
  using Scalar = Scalar_;
  Vector6<Scalar> start = Vector6<Scalar>::Zero();
  Vector6<Scalar> rate = Vector6<Scalar>::Zero();

  template <class Self, class V>
  static void describe(Self& p, V& v) {
    using R = TrajectoryRange<Scalar>;
    v.vector(UUVTRACK_NVP(p, start),
             magnitude("m, rad", "eta_d(0)", R::kPosition).list().require());
    v.vector(UUVTRACK_NVP(p, rate),
             magnitude("m/s, rad/s", "eta_d_dot (constant)", R::kRate).list().require());
  }

  Reference<Scalar> evaluate(Scalar t) const {
    Reference<Scalar> ref;
    ref.eta_d = start + rate * t;
    ref.eta_d_dot = rate;
    return ref;
  }
};

/// Helix around a vertical axis, scenario 1 of Sec. 5.2.1 of Ju et al. 2025:
///   x_d = x_c + R sin(omega t + phase),  y_d = y_c + R cos(omega t + phase),
///   z_d = z0 + climb_rate t,  phi_d = phi,  theta_d = theta,  psi_d = psi0 + psi_rate t.
/// Paper values: R = 10 m, omega = 0.025 pi rad/s, z0 = 1 m, climb_rate = 0.25 m/s,
/// theta = atan(1/pi), psi_rate = 0.025 pi rad/s (the printed signs; the path-consistent
/// attitude is theta = -atan(1/pi), psi_rate = -0.025 pi, docs/simulator.md).
/// Members are documented in describe() (docs/parameters.md).
template <class Scalar_>
struct HelixParams {
  using Scalar = Scalar_;
  Scalar radius = Scalar(10);
  Scalar omega = Scalar(0.07853981633974483);
  Scalar phase = Scalar(0);
  Scalar x_c = Scalar(0);
  Scalar y_c = Scalar(0);
  Scalar z0 = Scalar(1);
  Scalar climb_rate = Scalar(0.25);
  Scalar phi = Scalar(0);
  Scalar theta = Scalar(0.30816907111598496);
  Scalar psi0 = Scalar(0);
  Scalar psi_rate = Scalar(0.07853981633974483);

  template <class Self, class V>
  static void describe(Self& p, V& v) {
    using R = TrajectoryRange<Scalar>;
    v.number(UUVTRACK_NVP(p, radius), nonNegative("m", "helix radius R, Sec. 5.2.1", R::kPosition));
    v.number(UUVTRACK_NVP(p, omega), magnitude("rad/s", "angular rate around the axis", R::kRate));
    v.number(UUVTRACK_NVP(p, phase), magnitude("rad", "phase at t = 0", R::kAngle));
    v.number(UUVTRACK_NVP(p, x_c), magnitude("m", "axis position north", R::kPosition));
    v.number(UUVTRACK_NVP(p, y_c), magnitude("m", "axis position east", R::kPosition));
    v.number(UUVTRACK_NVP(p, z0), magnitude("m", "depth at t = 0", R::kPosition));
    v.number(UUVTRACK_NVP(p, climb_rate), magnitude("m/s", "dz_d/dt (positive: deeper)", R::kRate));
    v.number(UUVTRACK_NVP(p, phi), magnitude("rad", "constant roll", R::kAngle));
    v.number(UUVTRACK_NVP(p, theta), magnitude("rad", "constant pitch", R::kAngle));
    v.number(UUVTRACK_NVP(p, psi0), magnitude("rad", "heading at t = 0", R::kAngle));
    v.number(UUVTRACK_NVP(p, psi_rate), magnitude("rad/s", "heading rate", R::kRate));
  }

  Reference<Scalar> evaluate(Scalar t) const {
    using std::cos;
    using std::sin;
    const Scalar a = omega * t + phase;
    const Scalar s = sin(a), c = cos(a);
    Reference<Scalar> ref;
    ref.eta_d << x_c + radius * s, y_c + radius * c, z0 + climb_rate * t, phi, theta,
        psi0 + psi_rate * t;
    ref.eta_d_dot << radius * omega * c, -radius * omega * s, climb_rate, Scalar(0), Scalar(0),
        psi_rate;
    const Scalar w2 = omega * omega;
    ref.eta_d_ddot << -radius * w2 * s, -radius * w2 * c, Scalar(0), Scalar(0), Scalar(0),
        Scalar(0);
    return ref;
  }
};

/// How the planar sine chooses its heading.
enum class SineHeading : unsigned char {
  /// psi_d = psi_amplitude cos(omega t): scenario 2 as printed (psi_amplitude = 1 rad).
  kCosine = 0,
  /// psi_d = atan(A omega cos(omega t) / speed): the path tangent (variant "S2t").
  kTangent = 1,
};
inline constexpr EnumTable<SineHeading, 2> kSineHeadingNames = {{
    {SineHeading::kCosine, "cosine", paramDoc("psi_d = psi_amplitude cos(omega t), as printed")},
    {SineHeading::kTangent, "tangent", paramDoc("psi_d along the path tangent")},
}};

/// Planar sine in the horizontal plane, scenario 2 of Sec. 5.2.2 of Ju et al. 2025:
///   x_d = x0 + speed t,  y_d = y0 + A sin(omega t),  z_d = z0,  phi_d = theta_d = 0,
///   psi_d per SineHeading.
/// Paper values: speed = 0.25 m/s, A = 10 m, omega = 0.025 pi rad/s, z0 = 0, psi_d = cos(omega t).
/// Members are documented in describe() (docs/parameters.md).
template <class Scalar_>
struct PlanarSineParams {
  using Scalar = Scalar_;
  Scalar speed = Scalar(0.25);
  Scalar amplitude = Scalar(10);
  Scalar omega = Scalar(0.07853981633974483);
  Scalar x0 = Scalar(0);
  Scalar y0 = Scalar(0);
  Scalar z0 = Scalar(0);
  SineHeading heading = SineHeading::kCosine;
  Scalar psi_amplitude = Scalar(1);

  template <class Self, class V>
  static void describe(Self& p, V& v) {
    using R = TrajectoryRange<Scalar>;
    v.number(UUVTRACK_NVP(p, speed), magnitude("m/s", "along-x speed (> 0 for tangent)", R::kRate));
    v.number(UUVTRACK_NVP(p, amplitude), magnitude("m", "A, Sec. 5.2.2", R::kPosition));
    v.number(UUVTRACK_NVP(p, omega), magnitude("rad/s", "angular frequency", R::kRate));
    v.number(UUVTRACK_NVP(p, x0), magnitude("m", "x at t = 0", R::kPosition));
    v.number(UUVTRACK_NVP(p, y0), magnitude("m", "y offset", R::kPosition));
    v.number(UUVTRACK_NVP(p, z0), magnitude("m", "depth", R::kPosition));
    v.choice(UUVTRACK_NVP(p, heading), kSineHeadingNames, "how psi_d is chosen");
    v.number(UUVTRACK_NVP(p, psi_amplitude),
             magnitude("rad", "heading amplitude (cosine only)", R::kAngle));
  }

  Reference<Scalar> evaluate(Scalar t) const {
    using std::atan;
    using std::cos;
    using std::sin;
    const Scalar a = omega * t;
    const Scalar s = sin(a), c = cos(a);
    const Scalar w2 = omega * omega;
    Reference<Scalar> ref;
    ref.eta_d << x0 + speed * t, y0 + amplitude * s, z0, Scalar(0), Scalar(0), Scalar(0);
    ref.eta_d_dot << speed, amplitude * omega * c, Scalar(0), Scalar(0), Scalar(0), Scalar(0);
    ref.eta_d_ddot << Scalar(0), -amplitude * w2 * s, Scalar(0), Scalar(0), Scalar(0), Scalar(0);
    if (heading == SineHeading::kCosine) {
      ref.eta_d(5) = psi_amplitude * c;
      ref.eta_d_dot(5) = -psi_amplitude * omega * s;
      ref.eta_d_ddot(5) = -psi_amplitude * w2 * c;
    } else {
      // psi = atan(g), g = k cos(a), k = A omega / speed: the slope dy/dx of the path.
      const Scalar k = amplitude * omega / speed;
      const Scalar g = k * c;
      const Scalar g1 = -k * omega * s;  // dg/dt
      const Scalar g2 = -k * w2 * c;     // d2g/dt2
      const Scalar q = Scalar(1) / (Scalar(1) + g * g);
      ref.eta_d(5) = atan(g);
      ref.eta_d_dot(5) = g1 * q;
      ref.eta_d_ddot(5) = g2 * q - Scalar(2) * g * g1 * g1 * q * q;
    }
    return ref;
  }
};

/// The trajectory types a scenario can choose.
enum class TrajectoryType : unsigned char {
  kSetpoint = 0,
  kStraightLine = 1,
  kHelix = 2,
  kPlanarSine = 3,
  kWaypoints = 4,
};
inline constexpr EnumTable<TrajectoryType, 5> kTrajectoryTypeNames = {{
    {TrajectoryType::kSetpoint, "setpoint", paramDoc("a constant pose")},
    {TrajectoryType::kStraightLine, "line", paramDoc("eta_d = start + rate t")},
    {TrajectoryType::kHelix, "helix", paramDoc("helix around a vertical axis (paper scenario 1)")},
    {TrajectoryType::kPlanarSine, "planar_sine", paramDoc("planar sine (paper scenario 2)")},
    {TrajectoryType::kWaypoints, "waypoints",
     paramDoc("straight legs between poses, S-curve speed profile (waypoints.hpp)")},
}};

/// Waypoints a scenario's `waypoints` trajectory can hold.
inline constexpr int kTrajectoryWaypoints = 32;

/// One trajectory chosen at run time: `type` selects which member is used.
template <class Scalar_>
struct Trajectory {
  using Scalar = Scalar_;
  TrajectoryType type = TrajectoryType::kSetpoint;
  SetpointParams<Scalar> setpoint;
  StraightLineParams<Scalar> line;
  HelixParams<Scalar> helix;
  PlanarSineParams<Scalar> sine;
  WaypointParams<Scalar, kTrajectoryWaypoints> waypoints;

  /// eta_d, eta_d_dot, eta_d_ddot at time t [s].
  Reference<Scalar> evaluate(Scalar t) const {
    switch (type) {
      case TrajectoryType::kStraightLine:
        return line.evaluate(t);
      case TrajectoryType::kHelix:
        return helix.evaluate(t);
      case TrajectoryType::kPlanarSine:
        return sine.evaluate(t);
      case TrajectoryType::kWaypoints:
        return waypoints.evaluate(t);
      case TrajectoryType::kSetpoint:
        break;
    }
    return setpoint.evaluate(t);
  }

  /// `type`, then the members of the chosen type only.
  template <class Self, class V>
  static void describe(Self& p, V& v) {
    v.choice(UUVTRACK_NVP(p, type), kTrajectoryTypeNames, "the trajectory type");
    switch (p.type) {
      case TrajectoryType::kSetpoint:
        return describeParams(p.setpoint, v);
      case TrajectoryType::kStraightLine:
        return describeParams(p.line, v);
      case TrajectoryType::kHelix:
        return describeParams(p.helix, v);
      case TrajectoryType::kPlanarSine:
        return describeParams(p.sine, v);
      case TrajectoryType::kWaypoints:
        return describeParams(p.waypoints, v);
    }
  }
};

template <class From, class To>
inline void copyTags(const Trajectory<From>& src, Trajectory<To>& dst) {
  dst.type = src.type;
}

/// Checks a trajectory: its fields (describe()), a pitch away from gimbal lock
/// (|cos theta| > 0.05 for the pose, the line's start and the helix), and speed > 0 for the
/// tangent heading; for waypoints validate(WaypointParams) and the pitch of every pose.
/// Field names as described ("pose", "theta", "speed", "poses").
template <class Scalar>
inline ValidationResult validate(const Trajectory<Scalar>& tr) {
  using std::abs;
  using std::cos;
  const ValidationResult fields = validateFields(tr);
  if (!fields.ok) return fields;
  const Scalar kMinCos = Scalar(0.05);
  const char* gimbal = "|cos(theta)| must be > 0.05 (gimbal lock at +-90 deg)";
  switch (tr.type) {
    case TrajectoryType::kSetpoint:
      if (!(abs(cos(tr.setpoint.pose(kTheta))) > kMinCos))
        return ValidationResult::failure("pose", gimbal, kTheta);
      break;
    case TrajectoryType::kStraightLine:
      if (!(abs(cos(tr.line.start(kTheta))) > kMinCos))
        return ValidationResult::failure("start", gimbal, kTheta);
      break;
    case TrajectoryType::kHelix:
      if (!(abs(cos(tr.helix.theta)) > kMinCos)) return ValidationResult::failure("theta", gimbal);
      break;
    case TrajectoryType::kPlanarSine:
      if (tr.sine.heading == SineHeading::kTangent && !(tr.sine.speed > Scalar(0)))
        return ValidationResult::failure("speed", "must be > 0 for heading: tangent");
      break;
    case TrajectoryType::kWaypoints:
      if (const ValidationResult w = validate(tr.waypoints); !w.ok) return w;
      for (int i = 0; i < tr.waypoints.count; ++i)
        if (!(abs(cos(tr.waypoints.poses[static_cast<std::size_t>(i)](kTheta))) > kMinCos))
          return ValidationResult::failure("poses", gimbal, i);
      break;
  }
  return ValidationResult::success();
}

}  // namespace uuvtrack
