#pragma once
/// \file
/// validate(ControllerParams): one check of every controller parameter, no exceptions.
#include "uuvtrack/control/controller_params.hpp"
#include "uuvtrack/core/validation.hpp"
#include "uuvtrack/dynamics/vehicle_params.hpp"

namespace uuvtrack {

namespace detail {

inline bool sameName(const char* a, const char* b) {
  if (a == nullptr || b == nullptr) return false;
  while (*a != '\0' && *a == *b) {
    ++a;
    ++b;
  }
  return *a == *b;
}

/// Dotted path "model.<field>" of a field name reported by validate(VehicleParams).
inline const char* modelFieldPath(const char* name) {
  static const char* const kPairs[][2] = {
      {"m0", "model.m0"},
      {"zG", "model.zG"},
      {"g", "model.g"},
      {"Ixx", "model.Ixx"},
      {"Iyy", "model.Iyy"},
      {"Izz", "model.Izz"},
      {"Ip", "model.Ip"},
      {"Iq", "model.Iq"},
      {"Ir", "model.Ir"},
      {"KQ", "model.KQ"},
      {"KT", "model.KT"},
      {"dt1", "model.dt1"},
      {"dt2", "model.dt2"},
      {"d1", "model.d1"},
      {"d2", "model.d2"},
      {"tau_max", "model.tau_max"},
      {"coriolis_factor", "model.coriolis_factor"},
  };
  for (const auto& pair : kPairs)
    if (sameName(pair[0], name)) return pair[1];
  return "model";
}

enum class Bound : unsigned char { kPositive, kNonNegative, kUnitInterval /* [0, 1) */ };

template <class Scalar>
inline ValidationResult checkVector(const Vector6<Scalar>& v, const char* field, Bound bound) {
  for (int i = 0; i < 6; ++i) {
    const Scalar x = v(i);
    if (!isFiniteScalar(x)) return ValidationResult::failure(field, "must be finite", i);
    switch (bound) {
      case Bound::kPositive:
        if (!(x > Scalar(0))) return ValidationResult::failure(field, "must be > 0", i);
        break;
      case Bound::kNonNegative:
        if (x < Scalar(0)) return ValidationResult::failure(field, "must be >= 0", i);
        break;
      case Bound::kUnitInterval:
        if (x < Scalar(0) || !(x < Scalar(1)))
          return ValidationResult::failure(field, "must be in [0, 1)", i);
        break;
    }
  }
  return ValidationResult::success();
}

}  // namespace detail

/// Checks every field of a ControllerParams (all sections, whatever the kind, so that the
/// kind can be switched later). Field names are dotted paths ("ismc.speed.eps"), index the
/// channel for per-channel vectors (-1 otherwise). Rules: period, tau_max > 0;
/// cos_theta_min in (0, 1); alpha1 > 0, alpha2 >= 0, eps >= 0 in both ISMC loops;
/// trigger sigma in [0, 1), xi >= 0, min_interval >= 0; PID and DLPID gains >= 0; every
/// value finite; enums in range; the model as validate(VehicleParams) ("model.m0", ...).
template <class Scalar>
inline ValidationResult validate(const ControllerParams<Scalar>& p) {
  using detail::Bound;
  using detail::checkVector;
  if (static_cast<unsigned>(p.kind) > 3u)
    return ValidationResult::failure("kind", "unknown controller kind");
  if (!isFiniteScalar(p.period) || !(p.period > Scalar(0)))
    return ValidationResult::failure("period", "must be finite and > 0");
  if (!isFiniteScalar(p.tau_max) || !(p.tau_max > Scalar(0)))
    return ValidationResult::failure("tau_max", "must be finite and > 0");
  if (!isFiniteScalar(p.cos_theta_min) || !(p.cos_theta_min > Scalar(0)) ||
      !(p.cos_theta_min < Scalar(1)))
    return ValidationResult::failure("cos_theta_min", "must be in (0, 1)");

  const struct {
    const Vector6<Scalar>* v;
    const char* name;
    Bound bound;
  } vectors[] = {
      {&p.ismc.location.alpha1, "ismc.location.alpha1", Bound::kPositive},
      {&p.ismc.location.alpha2, "ismc.location.alpha2", Bound::kNonNegative},
      {&p.ismc.location.eps, "ismc.location.eps", Bound::kNonNegative},
      {&p.ismc.speed.alpha1, "ismc.speed.alpha1", Bound::kPositive},
      {&p.ismc.speed.alpha2, "ismc.speed.alpha2", Bound::kNonNegative},
      {&p.ismc.speed.eps, "ismc.speed.eps", Bound::kNonNegative},
      {&p.trigger.sigma, "trigger.sigma", Bound::kUnitInterval},
      {&p.trigger.xi, "trigger.xi", Bound::kNonNegative},
      {&p.pid.kp, "pid.kp", Bound::kNonNegative},
      {&p.pid.ki, "pid.ki", Bound::kNonNegative},
      {&p.pid.kd, "pid.kd", Bound::kNonNegative},
      {&p.dlpid.kp_location, "dlpid.kp_location", Bound::kNonNegative},
      {&p.dlpid.ki_location, "dlpid.ki_location", Bound::kNonNegative},
      {&p.dlpid.kp_speed, "dlpid.kp_speed", Bound::kNonNegative},
      {&p.dlpid.ki_speed, "dlpid.ki_speed", Bound::kNonNegative},
  };
  for (const auto& entry : vectors) {
    const ValidationResult r = checkVector(*entry.v, entry.name, entry.bound);
    if (!r.ok) return r;
  }
  if (!isFiniteScalar(p.trigger.min_interval) || p.trigger.min_interval < Scalar(0))
    return ValidationResult::failure("trigger.min_interval", "must be finite and >= 0");
  if (static_cast<unsigned>(p.ismc.nu_d_dot) > 1u)
    return ValidationResult::failure("ismc.nu_d_dot", "unknown option");
  if (static_cast<unsigned>(p.ismc.coupling) > 1u)
    return ValidationResult::failure("ismc.coupling", "unknown option");
  if (static_cast<unsigned>(p.ismc.anti_windup) > 1u)
    return ValidationResult::failure("ismc.anti_windup", "unknown option");

  ValidationResult model = validate(p.model);
  if (!model.ok) {
    model.field = detail::modelFieldPath(model.field);
    return model;
  }
  return ValidationResult::success();
}

}  // namespace uuvtrack
