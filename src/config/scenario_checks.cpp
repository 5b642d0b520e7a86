// The scenario reader's checks across fields: the name, the duration against the control
// period, trigger keys, faults, the estimator, a passive DoF against the reference, the
// sensors against the run; and the range messages every number check gives.
#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <string>

#include "config/scenario.hpp"
#include "config/scenario_checks.hpp"
#include "config/scenario_yaml.hpp"

namespace uuvtrack::sim {

using scenario_read::fmt;

static std::string rangeText(const NumberSpec<double>& s) {
  return std::string(s.lo_open ? "(" : "[") + fmt(s.lo) + ", " + fmt(s.hi) +
         (s.hi_open ? ")" : "]");
}

std::string rangeMessage(const NumberSpec<double>& s, NumberSpec<double>::Fault fault) {
  using Fault = NumberSpec<double>::Fault;
  if (fault == Fault::kNotFinite) return "must be finite";
  if (s.interval()) return "must be in " + rangeText(s);
  if (s.symmetric()) return "out of range: |value| must be <= " + fmt(s.hi);
  if (fault == Fault::kBelow)
    return std::string(s.lo_open ? "must be > " : "must be >= ") + fmt(s.lo);
  return s.hi_open ? "must be < " + fmt(s.hi) : "out of range: must be <= " + fmt(s.hi);
}

std::string sensorsAgainstRun(const SensorParams& s, long samples, std::string& field) {
  // Sample k shows the state of sample k - delay (sample 0's before that) and a lost sample
  // the last one that arrived; sample 0 always arrives (src/run/sensors.cpp). So only the
  // samples k = delay + 1 .. samples - 1 can show a state after t = 0.
  const long fresh = samples - 1 - s.delay;
  if (s.delay > 0 && fresh <= 0) {
    field = "sensors.delay";
    return "a delay of " + std::to_string(s.delay) + " samples leaves no sample of the run (" +
           std::to_string(samples) +
           " samples) with a state after t = 0: the controller would only see the initial state";
  }
  if (s.dropout > 0 && fresh > 0) {
    const double expected = (1 - s.dropout) * static_cast<double>(fresh);
    const double need = std::min(kMinDeliveredSamples, 0.5 * static_cast<double>(fresh));
    if (expected < need) {
      field = "sensors.dropout";
      return "a dropout of " + fmt(s.dropout) + " delivers an expected " + fmt(expected) +
             " of the " + std::to_string(fresh) + " samples after the first" +
             (s.delay > 0 ? " and the delay of " + std::to_string(s.delay) : std::string()) +
             " (run of " + std::to_string(samples) + " samples), fewer than " + fmt(need) +
             (need < kMinDeliveredSamples
                  ? " (half of them: the run is too short for kMinDeliveredSamples = " +
                        fmt(kMinDeliveredSamples) + ")"
                  : std::string(" (kMinDeliveredSamples)")) +
             ": the controller would see little but the initial state";
    }
  }
  return {};
}

namespace scenario_read {

namespace {

// Ranges of every parameter are in its description (describe()); this one is the reader's.
constexpr double kMaxNameLength = 200;  // characters of `name`

}  // namespace

/// Checks across fields, each reported at the line that set the field.
void checkScenario(const Reader& r, const Scenario& sc, const FieldMap& fields) {
  auto where = [&](const std::string& field, int index = -1) {
    const Loc* l = fields.find(field, index);
    return l ? *l : Loc{1, field, {}};
  };
  auto failAt = [&](const std::string& field, const std::string& msg, int index = -1) {
    const Loc l = where(field, index);
    r.fail(l.line, l.key, msg);
  };
  if (static_cast<double>(sc.name.size()) > kMaxNameLength)
    failAt("name", "longer than " + fmt(kMaxNameLength) + " characters");
  auto nameChar = [](char c, bool first) {
    return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' ||
           (!first && (c == '.' || c == '-'));
  };
  bool good_name = !sc.name.empty();
  for (std::size_t k = 0; k < sc.name.size(); ++k)
    good_name = good_name && nameChar(sc.name[k], k == 0);
  if (!good_name)
    failAt("name",
           "must be a folder name: letters, digits, '_', '-', '.', not starting with '.' or '-'");
  const double n = std::round(sc.duration / sc.control_period);
  if (std::abs(n * sc.control_period - sc.duration) > 1e-9 * std::max(1.0, sc.duration) || n < 1)
    failAt("duration", "must be a whole number of control periods (duration / control_period = " +
                           std::to_string(sc.duration / sc.control_period) + ")");
  if (n > 1e7) failAt("duration", "more than 1e7 control periods");
  if (!(std::abs(std::cos(sc.eta0(kTheta))) > sc.cos_theta_min))
    failAt("initial_state.eta", "theta is at the gimbal-lock guard");
}

/// On a thruster vehicle the gate's thresholds are set in one place: `thrusters.sigma/xi`
/// for the per-thruster gate, `controllers.edlismc.trigger.sigma/xi` for the per-DoF one.
/// A threshold set where the chosen mode does not read it is an error, not a silent no-op.
void checkTriggerKeys(const Scenario& sc, const FieldMap& fields) {
  const bool per_thruster = sc.thrusters.trigger == ThrusterTrigger::kPerThruster;
  const std::string unused = per_thruster ? "controllers.edlismc.trigger." : "thrusters.setup.";
  for (const char* key : {"sigma", "xi"})
    if (const Loc* l = fields.find(unused + key, -1))
      Reader(l->file).fail(
          l->line, l->key,
          per_thruster ? "not used with thrusters.trigger: per_thruster (the per-thruster gate "
                         "takes thrusters.sigma and thrusters.xi)"
                       : "not used with thrusters.trigger: per_dof (the per-DoF gate takes "
                         "controllers.edlismc.trigger.sigma and xi)");
}

/// `faults:` only with thrusters; each names a thruster of the list, at most one fault per
/// thruster, within the run; `fraction` given exactly with kind fraction.
void checkFaults(const Reader& r, const Scenario& sc, const FieldMap& fields) {
  if (sc.fault_count == 0) return;
  auto failAt = [&](const std::string& key, const std::string& msg) {
    const Loc* l = fields.find(key, -1);
    const Loc at = l ? *l : Loc{1, key, {}};
    Reader(at.file.empty() ? r.file() : at.file).fail(at.line, at.key, msg);
  };
  if (!sc.has_thrusters)
    failAt("faults",
           "faults need thrusters (a `thrusters:` section or a vehicle file with one, "
           "vehicle_model general)");
  for (int i = 0; i < sc.fault_count; ++i) {
    const ThrusterFault& f = sc.faults[static_cast<std::size_t>(i)];
    const std::string item = "faults[" + std::to_string(i) + "].";
    if (f.thruster > sc.thrusters.count)
      failAt(item + "thruster", "the vehicle has " + std::to_string(sc.thrusters.count) +
                                    " thrusters (thrusters.count): 1 to " +
                                    std::to_string(sc.thrusters.count));
    for (int k = 0; k < i; ++k)
      if (sc.faults[static_cast<std::size_t>(k)].thruster == f.thruster)
        failAt(item + "thruster", "thruster " + std::to_string(f.thruster) +
                                      " already has a fault (faults[" + std::to_string(k) +
                                      "]): one fault per thruster");
    if (f.from >= sc.duration)
      failAt(item + "from", "at or after the end of the run (duration " + fmt(sc.duration) +
                                " s): the fault would do nothing");
    const bool has_fraction = fields.find(item + "fraction", -1) != nullptr;
    if (f.kind == FaultKind::kFraction && !has_fraction)
      failAt(item + "kind", "kind fraction needs `fraction` (the share of the thrust given)");
    if (f.kind != FaultKind::kFraction && has_fraction)
      failAt(item + "fraction", "used only with kind: fraction");
  }
}

/// `estimator:`: every key has an effect in the configuration in force. The tuning only with
/// kind kalman; a group's sigma only when it is fitted (rate > 0); kind none needs every
/// group (the controller has nothing else to use); no group faster than the control loop;
/// the sensor noise is the groups' (sensors.noise_* would be a second figure).
void checkEstimator(const Reader& r, Scenario& sc, const FieldMap& fields) {
  if (!sc.has_estimator) return;
  auto failAt = [&](const std::string& key, const std::string& msg) {
    const Loc* l = fields.find(key, -1);
    const Loc at = l ? *l : Loc{1, key, {}};
    Reader(at.file.empty() ? r.file() : at.file).fail(at.line, at.key, msg);
  };
  const EstimatorSection& e = sc.estimator;
  const bool kalman = e.kind == EstimatorKind::kKalman;
  if (!kalman)
    for (const char* key : {"accel_sigma", "initial_sigma_eta", "initial_sigma_nu"})
      if (fields.find(std::string("estimator.") + key, -1))
        failAt(std::string("estimator.") + key,
               "not used with estimator.kind: none (the controller is given the raw "
               "measurements; kind: kalman runs the filter this tunes)");
  for (const char* key : {"noise_eta", "noise_nu"})
    if (fields.find(std::string("sensors.") + key, -1))
      failAt(std::string("sensors.") + key,
             "not used with an `estimator:` section: the noise of each measurement is its "
             "group's estimator.<group>.sigma");
  static constexpr const char* kGroup[kNavSensorCount] = {"position", "depth", "attitude",
                                                          "velocity", "angular_rate"};
  const double control_rate = 1.0 / sc.control_period;
  for (const NavSensor g : kAllNavSensors) {
    const std::string base = std::string("estimator.") + kGroup[static_cast<int>(g)] + ".";
    const double rate = e.filter.rate(g);
    if (rate <= 0) {
      for (const char* key : {"sigma", "sigma_yaw"})
        if (fields.find(base + key, -1))
          failAt(base + key, "not used: " + base + "rate is 0 (the vehicle has no such sensor)");
      if (!kalman)
        failAt(fields.find(base + "rate", -1) ? base + "rate" : "estimator",
               base +
                   "rate is 0, and kind none gives the controller the raw measurements: every "
                   "group needs a rate > 0 (or use kind: kalman, which estimates the rest)");
      continue;
    }
    if (rate > control_rate * (1 + 1e-9))
      failAt(fields.find(base + "rate", -1) ? base + "rate" : "estimator",
             "faster than the control loop (1 / control_period = " + fmt(control_rate) +
                 " Hz): a measurement is used at most once per control sample");
    const double every = std::round(control_rate / rate);
    if (std::abs(every * rate - control_rate) > 1e-9 * control_rate)
      sc.warnings.push_back(base + "rate: " + fmt(rate) + " Hz arrives every " + fmt(every) +
                            " control samples, " + fmt(control_rate / every) + " Hz");
  }
  if (const ValidationResult v = validate(e.filter); !v.ok)
    failValidation(r, v, fields, "estimator.", Loc{1, "estimator", {}});
}

/// A passive DoF (thrusters.actuated false) is left to the vehicle, so the reference may not
/// ask it to move: its eta_d must stay where it starts, and for roll and pitch at 0 (the
/// attitude the righting moment holds). Checked on the control grid (at most 100,000 points
/// spread over the run), to 1e-9 m or rad.
void checkPassiveReference(const Reader& r, const Scenario& sc, const Loc& trajectory) {
  constexpr double kTol = 1e-9;
  static constexpr const char* kDof[6] = {"x", "y", "z", "phi", "theta", "psi"};
  const Vec6 start = sc.trajectory.evaluate(0.0).eta_d;
  const int points = std::min(sc.samples, 100000);
  for (int j = 0; j < 6; ++j) {
    if (sc.thrusters.actuated[j]) continue;
    const bool attitude = j == 3 || j == 4;
    for (int k = 0; k <= points; ++k) {
      const double t = sc.duration * k / points;
      const Reference<double> ref = sc.trajectory.evaluate(t);
      const double target = attitude ? 0.0 : start(j);
      if (std::abs(ref.eta_d(j) - target) > kTol || std::abs(ref.eta_d_dot(j)) > kTol)
        Reader(trajectory.file.empty() ? r.file() : trajectory.file)
            .fail(trajectory.line, trajectory.key,
                  std::string("asks the passive DoF ") + kDof[j] + " to " +
                      (attitude ? "leave 0" : "move") + " (at t = " + fmt(t) +
                      " s; thrusters.actuated." + kDof[j] +
                      " is false: the vehicle's restoring forces hold it, no thruster does)");
    }
  }
}

}  // namespace scenario_read

}  // namespace uuvtrack::sim
