#pragma once
/// \file
/// Parameters of the navigation filter (estimation/navigation_filter.hpp): the sensor suite
/// it is fed by, one group per kind of measurement, and its tuning (process noise, initial
/// covariance). docs/equations.md, N-1 to N-5, gives the filter; docs/simulator.md,
/// "Estimator", the scenario section built on these parameters.
#include <array>

#include "uuvtrack/core/describe.hpp"
#include "uuvtrack/core/types.hpp"
#include "uuvtrack/core/validation.hpp"

namespace uuvtrack {

/// The measurement groups of a navigation suite. Each group measures fixed components of
/// the state x = [eta; nu]: position x, y (eta 0-1, e.g. an acoustic positioning system),
/// depth z (eta 2, a pressure sensor), attitude phi, theta, psi (eta 3-5, an AHRS), body
/// velocity u, v, w (nu 0-2, a DVL) and angular rate p, q, r (nu 3-5, a gyro).
enum class NavSensor : unsigned char { kPosition, kDepth, kAttitude, kVelocity, kAngularRate };
inline constexpr int kNavSensorCount = 5;
inline constexpr std::array<NavSensor, kNavSensorCount> kAllNavSensors = {
    NavSensor::kPosition, NavSensor::kDepth, NavSensor::kAttitude, NavSensor::kVelocity,
    NavSensor::kAngularRate};

/// Which state components [eta; nu] (0..11) a group measures: `first` and `count`.
struct NavSensorSpan {
  int first;
  int count;
};
constexpr NavSensorSpan navSensorSpan(NavSensor g) {
  switch (g) {
    case NavSensor::kPosition:
      return {0, 2};
    case NavSensor::kDepth:
      return {2, 1};
    case NavSensor::kAttitude:
      return {3, 3};
    case NavSensor::kVelocity:
      return {6, 3};
    case NavSensor::kAngularRate:
      return {9, 3};
  }
  return {0, 0};
}

/// The unit of a group's measurement.
constexpr const char* navSensorUnit(NavSensor g) {
  switch (g) {
    case NavSensor::kPosition:
    case NavSensor::kDepth:
      return "m";
    case NavSensor::kAttitude:
      return "rad";
    case NavSensor::kVelocity:
      return "m/s";
    case NavSensor::kAngularRate:
      return "rad/s";
  }
  return "-";
}

/// One measurement group: how often it delivers and how noisy each value is. The filter
/// reads `sigma` (and `sigma_yaw`): its measurement noise R = sigma^2 per component; `rate`
/// says when a measurement arrives (a simulator draws them at that rate, firmware calls the
/// update when one came in). rate 0: the vehicle has no such sensor.
/// Members are documented in describe() (docs/parameters.md).
template <class Scalar_, NavSensor kGroup>
struct NavSensorParams {
  using Scalar = Scalar_;
  static constexpr NavSensor kSensor = kGroup;
  Scalar rate = Scalar(0);
  Scalar sigma = Scalar(1);
  Scalar sigma_yaw = Scalar(1);

  /// Whether the vehicle has this sensor.
  bool fitted() const { return rate > Scalar(0); }
  /// The standard deviation of state component `i` of the group's span.
  Scalar sigmaOf(int i) const {
    return (kGroup == NavSensor::kAttitude && i == 5) ? sigma_yaw : sigma;
  }

  template <class Self, class V>
  static void describe(Self& s, V& v) {
    v.number(UUVTRACK_NVP(s, rate),
             nonNegative("Hz", "measurements per second (0: no such sensor)", Scalar(1e4)));
    if (s.rate > Scalar(0) || kVisitsOptional<V>) {
      v.number(UUVTRACK_NVP(s, sigma),
               positive(navSensorUnit(kGroup),
                        kGroup == NavSensor::kAttitude
                            ? "standard deviation of roll and pitch (noise and filter R)"
                            : "standard deviation of each component (noise and filter R)",
                        Scalar(1e3)));
      if (kGroup == NavSensor::kAttitude)
        v.number(
            UUVTRACK_NVP(s, sigma_yaw),
            positive("rad",
                     "standard deviation of heading psi (noise and filter R), usually above roll "
                     "and pitch, which gravity observes",
                     Scalar(1e3)));
    }
  }
};

/// Parameters of NavigationFilter: the suite (one NavSensorParams per group) and the
/// tuning. The defaults are a generic suite (no position sensor, centimetre-level depth,
/// sub-degree attitude, cm/s velocity, mrad/s rate at the control rate of 10 Hz) and a
/// process noise for a small ROV; presets/bluerov2_nav.hpp is a suite with sourced figures.
/// Members are documented in describe() (docs/parameters.md).
template <class Scalar_>
struct NavigationFilterParams {
  using Scalar = Scalar_;
  NavSensorParams<Scalar, NavSensor::kPosition> position{Scalar(0), Scalar(0.5), Scalar(1)};
  NavSensorParams<Scalar, NavSensor::kDepth> depth{Scalar(10), Scalar(0.01), Scalar(1)};
  NavSensorParams<Scalar, NavSensor::kAttitude> attitude{Scalar(10), Scalar(0.01), Scalar(0.02)};
  NavSensorParams<Scalar, NavSensor::kVelocity> velocity{Scalar(5), Scalar(0.01), Scalar(1)};
  NavSensorParams<Scalar, NavSensor::kAngularRate> angular_rate{Scalar(10), Scalar(0.002),
                                                                Scalar(1)};
  Vector6<Scalar> accel_sigma = vec6<Scalar>(0.3, 2.0);
  Vector6<Scalar> disturbance_sigma = vec6<Scalar>(1.0, 0.3);
  Vector6<Scalar> initial_sigma_disturbance = vec6<Scalar>(5.0, 1.0);
  Vector6<Scalar> initial_sigma_eta = vec6<Scalar>(0.5, 0.1);
  Vector6<Scalar> initial_sigma_nu = vec6<Scalar>(0.2, 0.2);

  /// The standard deviation of state component i (0..11) of group g.
  Scalar sigma(NavSensor g, int i) const {
    switch (g) {
      case NavSensor::kPosition:
        return position.sigmaOf(i);
      case NavSensor::kDepth:
        return depth.sigmaOf(i);
      case NavSensor::kAttitude:
        return attitude.sigmaOf(i);
      case NavSensor::kVelocity:
        return velocity.sigmaOf(i);
      case NavSensor::kAngularRate:
        return angular_rate.sigmaOf(i);
    }
    return Scalar(1);
  }
  /// The rate of group g [Hz].
  Scalar rate(NavSensor g) const {
    switch (g) {
      case NavSensor::kPosition:
        return position.rate;
      case NavSensor::kDepth:
        return depth.rate;
      case NavSensor::kAttitude:
        return attitude.rate;
      case NavSensor::kVelocity:
        return velocity.rate;
      case NavSensor::kAngularRate:
        return angular_rate.rate;
    }
    return Scalar(0);
  }

  /// The sensor groups: what the vehicle measures, how often and how well.
  template <class Self, class V>
  static void describeSensors(Self& p, V& v) {
    v.section(UUVTRACK_NVP(p, position), "horizontal position x, y in NED (acoustic positioning)");
    v.section(UUVTRACK_NVP(p, depth), "depth z (pressure sensor)");
    v.section(UUVTRACK_NVP(p, attitude), "roll, pitch, heading (AHRS)");
    v.section(UUVTRACK_NVP(p, velocity), "body velocity u, v, w (DVL)");
    v.section(UUVTRACK_NVP(p, angular_rate), "body angular rate p, q, r (gyro)");
  }
  /// The filter's own tuning.
  template <class Self, class V>
  static void describeTuning(Self& p, V& v) {
    v.vector(UUVTRACK_NVP(p, accel_sigma),
             positive("m/s^2, rad/s^2",
                      "std of the accelerations the model does not know (disturbances, model "
                      "error): process noise Q, N-3",
                      Scalar(1e3)));
    v.vector(UUVTRACK_NVP(p, disturbance_sigma),
             positive("N/sqrt(s), N m/sqrt(s)",
                      "random walk of the disturbance estimate b: how fast it may change, N-3",
                      Scalar(1e4)));
    v.vector(UUVTRACK_NVP(p, initial_sigma_disturbance),
             positive("N, N m", "std of the initial disturbance estimate b(0) = 0", Scalar(1e6)));
    v.vector(UUVTRACK_NVP(p, initial_sigma_eta),
             positive("m, rad", "std of the initial estimate of eta, P(0)", Scalar(1e3)));
    v.vector(UUVTRACK_NVP(p, initial_sigma_nu),
             positive("m/s, rad/s", "std of the initial estimate of nu, P(0)", Scalar(1e2)));
  }
  template <class Self, class V>
  static void describe(Self& p, V& v) {
    describeSensors(p, v);
    describeTuning(p, v);
  }
};

/// Checks every field against its range (validateFields).
template <class Scalar>
inline ValidationResult validate(const NavigationFilterParams<Scalar>& p) {
  return validateFields(p);
}

}  // namespace uuvtrack
