#include "run/run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <utility>

#include "plant/erk_plant.hpp"
#include "run/navigation.hpp"
#include "run/sensors.hpp"
#include "run/sim_controller.hpp"
#include "uuvtrack/core/math.hpp"
#include "uuvtrack/kinematics/euler_zyx.hpp"

namespace uuvtrack::sim {

namespace {

/// Accumulates one 3-axis error figure.
class ErrorAccumulator {
 public:
  void add(double t, const Vector3<double>& e, double final_start) {
    sum_sq_ += e.squaredNorm();
    ++n_;
    if (t >= final_start) final_max_ = std::max(final_max_, e.cwiseAbs().maxCoeff());
  }
  ErrorStats figure() const {
    return ErrorStats{n_ ? std::sqrt(sum_sq_ / static_cast<double>(n_)) : 0.0, final_max_};
  }

 private:
  double sum_sq_ = 0;
  long n_ = 0;
  double final_max_ = 0;
};

void failRun(RunResult& res, double t, const std::string& msg) {
  res.ok = false;
  res.failure_time = t;
  res.failure_message = msg;
}

}  // namespace

PerErrorFigure<bool> claimsMet(const PerErrorFigure<ErrorStats>& errors, const Claims& claims) {
  PerErrorFigure<bool> met;
  for (const ErrorFigure f : kAllErrorFigures) met[f] = errors[f].final_max <= claims[f];
  return met;
}

bool withinClaims(const PerErrorFigure<ErrorStats>& errors, const Claims& claims) {
  const PerErrorFigure<bool> met = claimsMet(errors, claims);
  return std::all_of(met.values.begin(), met.values.end(), [](bool b) { return b; });
}

namespace {

using ThrusterVec = Eigen::Matrix<double, kSimMaxThrusters, 1>;

/// The plant's thrusters: each thruster's controller turns the held thrust command into
/// its ESC command through the inverse of its nominal thrust curve (ThrusterModel::command
/// on `nominal`, the controllers' view), the ESC gives the steady thrust of that command on
/// the plant's own curve (`plant`: dead band, curve, limits; a Monte-Carlo run scales its
/// thrusts), reached through the plant thruster's first-order spin-up (exact over the
/// period: one PlantRhs::addTransient term per thruster with a lag). Absent thrusters
/// (index >= count) give nothing.
/// A fault (fail()) changes one thruster from then on: dead gives 0 at once, stuck holds the
/// thrust it gives at that moment, fraction gives that share of its steady thrust (through
/// its lag).
class PlantThrusters {
 public:
  PlantThrusters(const SimThrusterSetup& nominal, const SimThrusterSetup& plant)
      : B_(plant.matrix()), count_(plant.count) {
    for (int i = 0; i < count_; ++i) {
      esc_[static_cast<std::size_t>(i)] = nominal[i].model;
      models_[static_cast<std::size_t>(i)] = plant[i].model;
    }
    thrust_.setZero();
    gain_.setOnes();
  }
  /// Thruster i (0-based) fails now; returns the thrust it holds when stuck [N].
  double fail(int i, FaultKind kind, double fraction) {
    const auto c = static_cast<std::size_t>(i);
    switch (kind) {
      case FaultKind::kDead:
        gain_(i) = 0;
        thrust_(i) = 0;
        break;
      case FaultKind::kStuck:
        stuck_[c] = true;
        break;
      case FaultKind::kFraction:
        gain_(i) = fraction;
        break;
    }
    return thrust_(i);
  }
  /// Holds u for [t0, t0 + T]: returns the steady force B ss and sets the plant's transient.
  template <class Plant>
  Vec6 hold(const ThrusterVec& u, double T, Plant& plant) {
    ThrusterVec ss = ThrusterVec::Zero();
    for (int i = 0; i < count_; ++i) {
      const auto c = static_cast<std::size_t>(i);
      if (stuck_[c]) {
        ss(i) = thrust_(i);
        continue;
      }
      const ThrusterModel<double, kSimMaxCurvePoints> esc(esc_[c]), m(models_[c]);
      ss(i) = gain_(i) * m.steadyThrust(esc.command(u(i)));
      const double tc = m.params().time_constant;
      if (tc > 0) {
        const double gap = thrust_(i) - ss(i);
        if (gap != 0.0) plant.addTransient(B_.col(i) * gap, tc);
        thrust_(i) = ss(i) + gap * std::exp(-T / tc);
      } else {
        thrust_(i) = ss(i);
      }
    }
    return B_ * ss;
  }
  /// The thrusts at the start of the next period [N].
  const ThrusterVec& thrust() const { return thrust_; }
  /// Thruster i's ESC clips the held command u [N]: beyond the thrust its nominal curve and
  /// limits give that way (relative 1e-6), so the plant gives less than asked.
  bool clips(int i, double u) const {
    const SimThrusterModel& m = esc_[static_cast<std::size_t>(i)];
    const double forward =
        std::min(m.forward_limit, m.curve[static_cast<std::size_t>(m.points - 1)].thrust);
    const double reverse = std::min(m.reverse_limit, -m.curve[0].thrust);
    return u > forward * (1 + 1e-6) || -u > reverse * (1 + 1e-6);
  }

 private:
  Eigen::Matrix<double, 6, kSimMaxThrusters> B_;
  int count_;
  std::array<SimThrusterModel, kSimMaxThrusters> esc_{};     // nominal: command from thrust
  std::array<SimThrusterModel, kSimMaxThrusters> models_{};  // the plant's: thrust of command
  ThrusterVec thrust_;
  ThrusterVec gain_;  ///< share of its steady thrust each thruster gives (faults)
  std::array<bool, kSimMaxThrusters> stuck_{};
};

/// Applies the scenario's faults at the first control sample at or after their `from`: to
/// the plant's thrusters, and to the controller when it is told.
void applyFaults(const Scenario& sc, double t, double T, PlantThrusters& thrusters,
                 SimController& ctrl, RunResult& res) {
  for (int k = 0; k < sc.fault_count; ++k) {
    const ThrusterFault& f = sc.faults[static_cast<std::size_t>(k)];
    AppliedFault& a = res.faults[static_cast<std::size_t>(k)];
    if (a.applied >= 0 || t < f.from - 1e-9 * T) continue;
    const int i = static_cast<int>(f.thruster) - 1;
    a.applied = t;
    a.stuck_thrust = thrusters.fail(i, f.kind, f.fraction);
    if (!f.told) continue;
    // A stuck thruster is reported with the thrust it holds (as its ESC's telemetry would):
    // the controller feeds its force forward (Allocator::setStuck).
    a.full_rank = f.kind == FaultKind::kStuck ? ctrl.setThrusterStuck(i, a.stuck_thrust)
                                              : ctrl.setThrusterHealth(i, f.health());
    if (!a.full_rank)
      res.warnings.push_back(
          "thruster " + std::to_string(f.thruster) + " failed (" +
          kFaultKindNames[static_cast<std::size_t>(f.kind)].name + ") at t = " + std::to_string(t) +
          " s: the thrusters that remain cannot produce every actuated DoF; the allocation "
          "produces what they can");
  }
}

/// The closed loop with either plant (CvodePlant or ErkPlant).
template <class Plant>
RunResult runWith(const Scenario& sc, ControllerKind kind, const RunOptions& options) {
  RunResult res;
  res.scenario = sc.name;
  res.controller = controllerKindName(kind);
  res.has_thrusters = sc.has_thrusters;
  res.thruster_count = sc.has_thrusters ? sc.thrusters.count : 0;
  if (options.keep_rows) res.rows.reserve(static_cast<std::size_t>(sc.samples));

  const std::unique_ptr<SimController> ctrl_ptr = makeController(sc, kind);
  SimController& ctrl = *ctrl_ptr;
  // With thrusters the plant's limits are the thrusters' own.
  const double plant_limit =
      sc.has_thrusters ? std::numeric_limits<double>::infinity() : sc.thrust_limit;
  Plant plant(plantVehicle(sc), sc.disturbance, sc.solver, sc.cos_theta_min, plant_limit);
  PlantThrusters thrusters(sc.thrusters, sc.plantThrusters());
  const CurrentField current(sc.current, sc.control_period, sc.duration);
  plant.setCurrent(&current);
  res.has_current = current.active();
  std::array<int, kSimMaxThrusters> thruster_saturated{};
  for (int k = 0; k < sc.fault_count; ++k) {
    const ThrusterFault& f = sc.faults[static_cast<std::size_t>(k)];
    AppliedFault a;
    a.thruster = static_cast<int>(f.thruster);
    a.kind = f.kind;
    a.fraction = f.kind == FaultKind::kFraction ? f.fraction : 0.0;
    a.from = f.from;
    a.told = f.told;
    res.faults.push_back(a);
  }

  Vec12 x;
  x << sc.eta0, sc.nu0;
  const double T = sc.control_period;
  const double final_start = sc.duration - kFinalWindow - 1e-9 * sc.duration;
  PerErrorFigure<ErrorAccumulator> acc;
  std::array<double, 6> last_event{};
  std::array<double, 6> interval_sum{};
  std::array<int, 6> intervals{};
  std::array<int, 6> saturated{};
  for (IntervalFigure& f : res.trigger_interval) f = IntervalFigure{};

  const auto wall0 = std::chrono::steady_clock::now();
  res.final_time = 0;
  for (int k = 0; k < sc.samples; ++k) {
    const double t = k * T;
    const Vec6 eta = x.head<6>();
    const Vec6 nu = x.tail<6>();
    const Reference<double> ref = sc.trajectory.evaluate(t);
    if (sc.fault_count > 0) applyFaults(sc, t, T, thrusters, ctrl, res);
    for (const AppliedFault& a : res.faults)
      if (a.applied >= 0 && a.told && a.kind != FaultKind::kFraction) ++res.out_of_service_slots;
    Vec6 eta_m = eta, nu_m = nu;
    if (options.measure) options.measure(t, eta_m, nu_m);
    const Vec6 tau = ctrl.update(t, eta_m, nu_m, ref);
    if (options.sent) options.sent(tau);
    const ControllerStatus<double>& st = ctrl.status();
    const SimThrusterStatus* ts = ctrl.thrusters();
    // Saturation where it happens: the law's clip at tau_max per DoF (a passive DoF never
    // counts), the allocation's limits or the ESC's clip per thruster; not on a rejected sample.
    std::array<bool, 6> clipped = ctrl.lawClipped();
    for (std::size_t c = 0; c < 6; ++c)
      clipped[c] =
          clipped[c] && !st.input_rejected && (!ts || sc.thrusters.actuated[static_cast<int>(c)]);
    // With thrusters a DoF counts as triggered when its sent force changed (ThrusterOutput).
    const std::array<bool, 6>& dof_triggered = st.triggered;

    SampleRow row;
    row.t = t;
    row.eta = eta;
    row.eta_d = ref.eta_d;
    row.nu = nu;
    row.nu_d = st.nu_d;
    row.tau_computed = st.tau_computed;
    row.tau_sent = tau;
    row.s_location = st.s_location;
    row.s_speed = st.s_speed;
    row.triggered = dof_triggered;
    row.saturated = clipped;
    if (res.has_current) {
      Vector3<double> unused;
      current.velocity(t, row.current, unused);
    }
    if (ts) {
      for (int i = 0; i < res.thruster_count; ++i) {
        const auto c = static_cast<std::size_t>(i);
        row.u_sent[c] = ts->u_sent(i);
        row.thrust[c] = thrusters.thrust()(i);
        row.thruster_sent[c] = ts->sent[c];
        if (ts->sent[c]) ++res.thruster_commands[c];
        if (!st.input_rejected && (ts->saturated[c] || thrusters.clips(i, ts->u_sent(i))))
          ++thruster_saturated[c];
      }
    }
    // Errors: pose error with wrapped angles; velocity error against J^-1 eta_d_dot.
    const Vec6 e = poseError(eta, ref.eta_d);
    const Vec6 e_nu = nu - Jinv(eta) * ref.eta_d_dot;
    row.e_nu = e_nu;
    if (options.keep_rows) res.rows.push_back(row);
    ++res.samples;
    const double abs_cos = std::abs(std::cos(eta(4)));
    res.min_abs_cos_theta = std::min(res.min_abs_cos_theta, abs_cos);
    if (abs_cos < kCosThetaWarning && res.theta_warning_time < 0) {
      res.theta_warning_time = t;
      res.warnings.push_back(
          "attitude near the Euler-angle singularity: theta = " + std::to_string(eta(4)) +
          " rad is within 10 deg of +-90 deg (|cos theta| = " + std::to_string(abs_cos) +
          ") at t = " + std::to_string(t) + " s");
    }

    acc[ErrorFigure::kPosition].add(t, e.head<3>(), final_start);
    acc[ErrorFigure::kAngle].add(t, e.tail<3>(), final_start);
    acc[ErrorFigure::kLinearVelocity].add(t, e_nu.head<3>(), final_start);
    acc[ErrorFigure::kAngularVelocity].add(t, e_nu.tail<3>(), final_start);
    for (int i = 0; i < 6; ++i) {
      const std::size_t c = static_cast<std::size_t>(i);
      if (clipped[c]) ++saturated[c];
      if (!dof_triggered[c]) continue;
      if (res.triggers[c] > 0) {
        const double dt = t - last_event[c];
        IntervalFigure& f = res.trigger_interval[c];
        f.min = intervals[c] ? std::min(f.min, dt) : dt;
        f.max = std::max(f.max, dt);
        interval_sum[c] += dt;
        ++intervals[c];
      }
      last_event[c] = t;
      ++res.triggers[c];
    }

    if (st.input_rejected && res.first_rejected_time < 0) {
      // The controller holds its last valid command; the run goes on (the plant state is
      // still finite, or the plant stops the run below).
      res.first_rejected_time = t;
      res.warnings.push_back("non-finite measurement at t = " + std::to_string(t) +
                             " s: the controller rejected it and held its last valid command");
    }
    if (st.attitude == AttitudeStatus::kNearGimbalLock) {
      failRun(res, t,
              "attitude reached the controller's gimbal-lock guard at t = " + std::to_string(t) +
                  " s (theta = " + std::to_string(eta(4)) + " rad)");
      break;
    }
    const Vec6 force = ts ? thrusters.hold(ts->u_sent, T, plant) : tau;
    const AdvanceResult adv = plant.advance(t, (k + 1) * T, force, x);
    if (!adv.ok) {
      failRun(res, t,
              adv.message + " while integrating [" + std::to_string(t) + ", " +
                  std::to_string((k + 1) * T) + "] s");
      break;
    }
    res.final_time = (k + 1) * T;
  }
  res.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();

  res.final_state = x;
  res.solver = plant.stats();
  res.rejected_samples = ctrl.status().rejected_samples;
  for (const ErrorFigure f : kAllErrorFigures) res.errors[f] = acc[f].figure();
  const double n = static_cast<double>(std::max<std::size_t>(res.samples, 1));
  for (std::size_t c = 0; c < 6; ++c) {
    res.saturated_fraction[c] = saturated[c] / n;
    if (intervals[c] > 0) res.trigger_interval[c].mean = interval_sum[c] / intervals[c];
  }
  for (std::size_t c = 0; c < kSimMaxThrusters; ++c)
    res.thruster_saturated_fraction[c] = thruster_saturated[c] / n;
  return res;
}

}  // namespace

RunResult runScenario(const Scenario& sc, ControllerKind kind, const RunOptions& options) {
  if (!options.measure && sc.has_estimator) {
    // The scenario's `estimator:` (src/run/navigation.hpp), which takes its `sensors:` too.
    const std::unique_ptr<NavigationChain> nav = NavigationChain::fromScenario(sc);
    RunOptions with_nav = options;
    with_nav.measure = [&nav](double t, Vec6& eta, Vec6& nu) { nav->measure(t, eta, nu); };
    with_nav.sent = [&nav](const Vec6& tau) { nav->sent(tau); };
    RunResult res = runScenario(sc, kind, with_nav);
    for (std::string& w : nav->warnings()) res.warnings.push_back(std::move(w));
    return res;
  }
  if (!options.measure && sc.sensors.active()) {
    // The scenario's `sensors:` (src/run/sensors.hpp); a hook given by the caller replaces them.
    SensorModel sensors = SensorModel::fromSeed(sc.sensors);
    RunOptions with_sensors = options;
    with_sensors.measure = [&sensors](double, Vec6& eta, Vec6& nu) { sensors.apply(eta, nu); };
    return runScenario(sc, kind, with_sensors);
  }
  if (sc.solver.method == SolverMethod::kErk) return runWith<ErkPlant>(sc, kind, options);
  return runWith<CvodePlant>(sc, kind, options);
}

}  // namespace uuvtrack::sim
