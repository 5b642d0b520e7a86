#include "simulation.hpp"

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <limits>
#include <memory>
#include <stdexcept>
#include <system_error>

#include <unistd.h>

#include "erk_plant.hpp"
#include "sensors.hpp"
#include "kind_controller.hpp"
#include "uuvtrack/control/thruster_controller.hpp"
#include "uuvtrack/core/math.hpp"
#include "uuvtrack/kinematics/euler_zyx.hpp"

namespace uuvtrack::sim {

namespace fs = std::filesystem;

namespace {

const char* const kEta[6] = {"x[m]", "y[m]", "z[m]", "phi[rad]", "theta[rad]", "psi[rad]"};
const char* const kEtaD[6] = {"x_d[m]",     "y_d[m]",       "z_d[m]",
                              "phi_d[rad]", "theta_d[rad]", "psi_d[rad]"};
const char* const kNu[6] = {"u[m/s]", "v[m/s]", "w[m/s]", "p[rad/s]", "q[rad/s]", "r[rad/s]"};
const char* const kNuD[6] = {"u_d[m/s]",   "v_d[m/s]",   "w_d[m/s]",
                             "p_d[rad/s]", "q_d[rad/s]", "r_d[rad/s]"};
const char* const kTau[6] = {"tau_u[N]",  "tau_v[N]",  "tau_w[N]",
                             "tau_p[Nm]", "tau_q[Nm]", "tau_r[Nm]"};
const char* const kSent[6] = {"sent_u[N]",  "sent_v[N]",  "sent_w[N]",
                              "sent_p[Nm]", "sent_q[Nm]", "sent_r[Nm]"};
const char* const kTrig[6] = {"trig_u", "trig_v", "trig_w", "trig_p", "trig_q", "trig_r"};
const char* const kSLoc[6] = {"S_x", "S_y", "S_z", "S_phi", "S_theta", "S_psi"};
const char* const kSSpd[6] = {"S_u", "S_v", "S_w", "S_p", "S_q", "S_r"};
const char* const kENu[6] = {"e_u[m/s]",   "e_v[m/s]",   "e_w[m/s]",
                             "e_p[rad/s]", "e_q[rad/s]", "e_r[rad/s]"};
const char* const kChannel[6] = {"u", "v", "w", "p", "q", "r"};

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

/// True when `pid` is a live process (or one this process may not signal).
bool processAlive(long pid) {
  if (pid <= 0) return false;
  if (::kill(static_cast<pid_t>(pid), 0) == 0) return true;
  return errno == EPERM;
}

/// "123" -> 123; -1 unless `s` is 1 to 9 decimal digits.
long parsePid(const std::string& s) {
  if (s.empty() || s.size() > 9) return -1;
  for (const char c : s)
    if (c < '0' || c > '9') return -1;
  return std::stol(s);
}

/// For ".<base>.<tag>.<pid>" (tag "tmp" or "old"): base, tag and pid. False for other names.
bool parseRunTemporary(const std::string& name, std::string& base, std::string& tag, long& pid) {
  const std::size_t dot = name.rfind('.');
  if (name.empty() || name[0] != '.' || dot == std::string::npos) return false;
  pid = parsePid(name.substr(dot + 1));
  if (pid < 0) return false;
  const std::string head = name.substr(0, dot);  // ".<base>.<tag>"
  for (const char* t : {"tmp", "old"}) {
    const std::string suffix = std::string(".") + t;
    if (head.size() > suffix.size() + 1 &&
        head.compare(head.size() - suffix.size(), suffix.size(), suffix) == 0) {
      base = head.substr(1, head.size() - suffix.size() - 1);
      tag = t;
      return true;
    }
  }
  return false;
}

/// What a killed writeRunAtomically leaves in `parent` (= out_root/<scenario>):
/// .<controller>.tmp.<pid> (removed) and .<controller>.old.<pid> (the older result, put back
/// when <controller> is missing, else removed), for every <pid> that is not a live process.
/// Temporaries of live processes (this one included: other threads) are left alone.
/// Never throws: a leftover that cannot be removed stays.
void removeStaleRunTemporaries(const fs::path& parent) {
  std::error_code ec;
  std::vector<fs::path> found;
  for (fs::directory_iterator it(parent, ec), end; !ec && it != end; it.increment(ec))
    found.push_back(it->path());
  for (const fs::path& p : found) {
    std::string base, tag;
    long pid = -1;
    if (!parseRunTemporary(p.filename().string(), base, tag, pid) || processAlive(pid)) continue;
    if (tag == "old" && !fs::exists(parent / base, ec)) {
      fs::rename(p, parent / base, ec);
      if (!ec) continue;
    }
    fs::remove_all(p, ec);
  }
}

/// What a killed writeFileAtomically leaves next to `path`: .<file>.tmp.<pid>.<n> of dead
/// processes. Never throws.
void removeStaleFileTemporaries(const fs::path& dir, const std::string& file) {
  const std::string prefix = "." + file + ".tmp.";
  std::error_code ec;
  std::vector<fs::path> stale;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.compare(0, prefix.size(), prefix) != 0) continue;
    const std::string rest = name.substr(prefix.size());  // "<pid>.<n>"
    const std::size_t dot = rest.find('.');
    if (dot == std::string::npos || parsePid(rest.substr(dot + 1)) < 0) continue;
    const long pid = parsePid(rest.substr(0, dot));
    if (pid >= 0 && !processAlive(pid)) stale.push_back(it->path());
  }
  for (const fs::path& p : stale) fs::remove(p, ec);
}

void failRun(RunResult& res, double t, const std::string& msg) {
  res.ok = false;
  res.failure_time = t;
  res.failure_message = msg;
}

}  // namespace

bool withinClaims(const PerErrorFigure<ErrorStats>& errors, const Claims& claims) {
  for (const ErrorFigure f : kAllErrorFigures)
    if (!(errors[f].final_max <= claims[f])) return false;
  return true;
}

namespace {

using ThrusterVec = Eigen::Matrix<double, kSimThrusters, 1>;

/// The paper's model: the kind chosen at run time, KindController<double>.
class PaperModelController final : public SimController {
 public:
  explicit PaperModelController(const ControllerParams<double>& p) : c_(p) {}
  const Vec6& update(double t, const Vec6& eta, const Vec6& nu,
                     const Reference<double>& ref) override {
    return c_.update(t, eta, nu, ref);
  }
  const ControllerStatus<double>& status() const override { return c_.status(); }

 private:
  KindController<double> c_;
};

/// The general model, six force channels: the ISMC kinds with GeneralModel in the speed
/// loop behind the six-channel output (as on the paper's model); PID and DLPID need no
/// model (KindController).
class GeneralModelController final : public SimController {
 public:
  using Law = DualLoopIsmc<double, GeneralModel<double>>;
  GeneralModelController(const ControllerParams<double>& p, const GeneralVehicleParams<double>& m)
      : ismc_(isIsmc(p.kind)),
        law_(p, {}, p.kind == ControllerKind::kEdlismc, GeneralModel<double>(m),
             ClipActuation<double>(p.tau_max)),
        other_(p) {}
  const Vec6& update(double t, const Vec6& eta, const Vec6& nu,
                     const Reference<double>& ref) override {
    return ismc_ ? law_.update(t, eta, nu, ref) : other_.update(t, eta, nu, ref);
  }
  const ControllerStatus<double>& status() const override {
    return ismc_ ? law_.status() : other_.status();
  }

 private:
  static bool isIsmc(ControllerKind kind) {
    return kind == ControllerKind::kEdlismc || kind == ControllerKind::kDlismc;
  }
  bool ismc_;
  Controller<Law, ForceOutput<double>> law_;
  KindController<double> other_;
};

/// The general model with thrusters: the kind's law in front of the thrusters.
template <class Law>
class ThrusterVehicleController final : public SimController {
 public:
  template <class... LawArgs>
  ThrusterVehicleController(const ControllerParams<double>& p, const SimThrusterSetup& setup,
                            const LawArgs&... law_args)
      : c_(p, setup, p.kind == ControllerKind::kEdlismc, law_args...) {}
  const Vec6& update(double t, const Vec6& eta, const Vec6& nu,
                     const Reference<double>& ref) override {
    c_.update(t, eta, nu, ref);
    return c_.outputStatus().tau_sent;
  }
  const ControllerStatus<double>& status() const override { return c_.status(); }
  const SimThrusterStatus* thrusters() const override { return &c_.outputStatus(); }

 private:
  ThrusterController<Law, kSimThrusters, kSimCurvePoints> c_;
};

}  // namespace

std::unique_ptr<SimController> makeController(const Scenario& sc, ControllerKind kind) {
  const ControllerParams<double>& p = sc.controller(kind);
  if (sc.vehicle_model == VehicleModelKind::kPaper)
    return std::make_unique<PaperModelController>(p);
  if (!sc.has_thrusters)
    return std::make_unique<GeneralModelController>(p, sc.general_controller_model);
  switch (kind) {
    case ControllerKind::kPid:
      return std::make_unique<ThrusterVehicleController<Pid<double>>>(p, sc.thrusters);
    case ControllerKind::kDlpid:
      return std::make_unique<ThrusterVehicleController<DualLoopPid<double>>>(p, sc.thrusters);
    case ControllerKind::kEdlismc:
    case ControllerKind::kDlismc:
      break;
  }
  using Law = ThrusterIsmc<double, kSimThrusters>;
  return std::make_unique<ThrusterVehicleController<Law>>(
      p, sc.thrusters, GeneralModel<double>(sc.general_controller_model),
      AllocatedActuation<double, kSimThrusters>(sc.thrusters.allocator(), p.tau_max,
                                                sc.thrusters.allocation));
}

namespace {

/// The plant's thrusters: each thruster's controller turns the held thrust command into
/// its ESC command through the inverse of the thrust curve (ThrusterModel::command), the
/// ESC gives the steady thrust of that command (dead band, curve, limits), reached through
/// the first-order spin-up (exact over the period: PlantRhs::setTransient).
class PlantThrusters {
 public:
  explicit PlantThrusters(const SimThrusterSetup& setup)
      : B_(setup.geometry.matrix()), model_(setup.thruster) {
    thrust_.setZero();
  }
  /// Holds u for [t0, t0 + T]: returns the steady force B ss and sets the plant's transient.
  template <class Plant>
  Vec6 hold(const ThrusterVec& u, double T, Plant& plant) {
    ThrusterVec ss;
    for (int i = 0; i < kSimThrusters; ++i) ss(i) = model_.steadyThrust(model_.command(u(i)));
    const double tc = model_.params().time_constant;
    if (tc > 0) {
      if (!(thrust_ - ss).isZero(0.0)) plant.setTransient(B_ * (thrust_ - ss), tc);
      thrust_ = ss + (thrust_ - ss) * std::exp(-T / tc);
    } else {
      thrust_ = ss;
    }
    return B_ * ss;
  }
  /// The thrusts at the start of the next period [N].
  const ThrusterVec& thrust() const { return thrust_; }

 private:
  Eigen::Matrix<double, 6, kSimThrusters> B_;
  ThrusterModel<double, kSimCurvePoints> model_;
  ThrusterVec thrust_;
};

/// The closed loop with either plant (CvodePlant or ErkPlant).
template <class Plant>
RunResult runWith(const Scenario& sc, ControllerKind kind, const RunOptions& options) {
  RunResult res;
  res.scenario = sc.name;
  res.controller = controllerKindName(kind);
  res.has_thrusters = sc.has_thrusters;
  if (options.keep_rows) res.rows.reserve(static_cast<std::size_t>(sc.samples));

  const std::unique_ptr<SimController> ctrl_ptr = makeController(sc, kind);
  SimController& ctrl = *ctrl_ptr;
  // With thrusters the plant's limits are the thrusters' own.
  const double plant_limit =
      sc.has_thrusters ? std::numeric_limits<double>::infinity() : sc.thrust_limit;
  Plant plant(plantVehicle(sc), sc.disturbance, sc.solver, sc.cos_theta_min, plant_limit);
  PlantThrusters thrusters(sc.thrusters);
  const CurrentField current(sc.current, sc.control_period, sc.duration);
  plant.setCurrent(&current);
  res.has_current = current.active();
  std::array<int, kSimThrusters> thruster_saturated{};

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
    Vec6 eta_m = eta, nu_m = nu;
    if (options.measure) options.measure(t, eta_m, nu_m);
    const Vec6 tau = ctrl.update(t, eta_m, nu_m, ref);
    const ControllerStatus<double>& st = ctrl.status();
    const SimThrusterStatus* ts = ctrl.thrusters();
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
    row.saturated = st.saturated;
    if (res.has_current) {
      Vector3<double> unused;
      current.velocity(t, row.current, unused);
    }
    if (ts) {
      for (int i = 0; i < kSimThrusters; ++i) {
        const auto c = static_cast<std::size_t>(i);
        row.u_sent[c] = ts->u_sent(i);
        row.thrust[c] = thrusters.thrust()(i);
        row.thruster_sent[c] = ts->sent[c];
        if (ts->sent[c]) ++res.thruster_commands[c];
        if (ts->saturated[c] && !st.input_rejected) ++thruster_saturated[c];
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
      if (st.saturated[c]) ++saturated[c];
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
  for (std::size_t c = 0; c < kSimThrusters; ++c)
    res.thruster_saturated_fraction[c] = thruster_saturated[c] / n;
  return res;
}

}  // namespace

RunResult runScenario(const Scenario& sc, ControllerKind kind, const RunOptions& options) {
  if (!options.measure && sc.sensors.active()) {
    // The scenario's `sensors:` (src/sensors.hpp); a hook given by the caller replaces them.
    SensorModel sensors = SensorModel::fromSeed(sc.sensors);
    RunOptions with_sensors = options;
    with_sensors.measure = [&sensors](double, Vec6& eta, Vec6& nu) { sensors.apply(eta, nu); };
    return runScenario(sc, kind, with_sensors);
  }
  if (sc.solver.method == SolverMethod::kErk) return runWith<ErkPlant>(sc, kind, options);
  return runWith<CvodePlant>(sc, kind, options);
}

nlohmann::ordered_json summaryJson(const Scenario& sc, const RunResult& run) {
  using nlohmann::ordered_json;
  ordered_json j;
  j["scenario"] = sc.name;
  j["controller"] = run.controller;
  j["status"] = run.ok ? "ok" : "failed";
  if (!run.ok) j["failure"] = {{"time_s", run.failure_time}, {"message", run.failure_message}};
  j["duration_s"] = sc.duration;
  j["control_period_s"] = sc.control_period;
  j["samples"] = run.samples;
  ordered_json trig, intervals, sat;
  for (std::size_t c = 0; c < 6; ++c) {
    trig[kChannel[c]] = run.triggers[c];
    const IntervalFigure& f = run.trigger_interval[c];
    intervals[kChannel[c]] = {{"min", f.min}, {"max", f.max}, {"mean", f.mean}};
    sat[kChannel[c]] = run.saturated_fraction[c];
  }
  j["triggers"] = trig;
  j["trigger_interval_s"] = intervals;
  ordered_json errors;
  for (const ErrorFigure f : kAllErrorFigures)
    errors[errorFigureName(f).key] = {{"rms", run.errors[f].rms},
                                      {"final_max", run.errors[f].final_max}};
  j["errors"] = errors;
  j["final_window_s"] = kFinalWindow;
  j["saturated_fraction"] = sat;
  j["vehicle_model"] = sc.vehicle_model == VehicleModelKind::kPaper ? "paper" : "general";
  if (run.has_current)
    j["current"] = {{"type", findEnum(kCurrentKindNames, sc.current.type)->name},
                    {"speed_mps", sc.current.speed},
                    {"direction_rad", sc.current.direction},
                    {"vertical_mps", sc.current.vertical}};
  if (run.has_thrusters) {
    ordered_json th;
    th["count"] = kSimThrusters;
    th["trigger"] = findEnum(kThrusterTriggerNames, sc.thrusters.trigger)->name;
    th["allocation"] = findEnum(kSaturationMethodNames, sc.thrusters.allocation)->name;
    th["triggers"] = run.thruster_commands;
    long total = 0;
    for (int c : run.thruster_commands) total += c;
    th["command_fraction"] =
        static_cast<double>(total) /
        (kSimThrusters * std::max<double>(1.0, static_cast<double>(run.samples)));
    th["saturated_fraction"] = run.thruster_saturated_fraction;
    j["thrusters"] = th;
  }
  j["solver"] = {
      {"steps", run.solver.steps},
      {"rhs_evals", run.solver.rhs_evals},
      {"wall_s", run.wall_s},
      {"integrator", sc.solver.method == SolverMethod::kErk ? "ARKODE ERKStep" : "CVODE"},
      {"method", solverMethodName(sc.solver.method)},
      {"table", sc.solver.method == SolverMethod::kErk ? ordered_json(erkTableName(sc.solver.table))
                                                       : ordered_json()},
      {"rtol", sc.solver.rtol},
      {"atol", sc.solver.atol},
      {"error_test_fails", run.solver.error_test_fails},
      {"nonlinear_iters", run.solver.nonlinear_iters},
      {"nonlinear_conv_fails", run.solver.nonlinear_conv_fails},
      {"linear_setups", run.solver.linear_setups},
      {"jac_evals", run.solver.jac_evals},
      {"rhs_evals_jac", run.solver.rhs_evals_jac}};
  std::vector<double> eta(run.final_state.data(), run.final_state.data() + 6);
  std::vector<double> nu(run.final_state.data() + 6, run.final_state.data() + 12);
  j["final_state"] = {{"t_s", run.final_time}, {"eta", eta}, {"nu", nu}};
  j["controller_rejected_samples"] = run.rejected_samples;
  j["first_rejected_time_s"] =
      run.first_rejected_time < 0 ? ordered_json() : ordered_json(run.first_rejected_time);
  j["attitude"] = {
      {"min_abs_cos_theta", run.min_abs_cos_theta},
      {"near_singularity", run.theta_warning_time >= 0},
      {"first_near_singularity_time_s",
       run.theta_warning_time < 0 ? ordered_json() : ordered_json(run.theta_warning_time)}};
  j["warnings"] = run.warnings;
  j["scenario_file"] = sc.file;
  if (sc.has_claims) {  // the scenario's `claims:` block, so reports need no copy of it
    ordered_json claims;
    for (const ErrorFigure f : kAllErrorFigures) claims[errorFigureName(f).key] = sc.claims[f];
    j["claims"] = claims;
  }
  return j;
}

std::string csvHeader(bool thrusters, bool current) {
  std::string h = "t[s]";
  for (const char* const* names : {kEta, kEtaD, kNu, kNuD, kTau, kSent, kTrig, kSLoc, kSSpd, kENu})
    for (int i = 0; i < 6; ++i) h += std::string(",") + names[i];
  if (thrusters) {
    for (const char* name : {"u", "thrust"})
      for (int i = 1; i <= kSimThrusters; ++i)
        h += "," + std::string(name) + std::to_string(i) + "[N]";
    for (int i = 1; i <= kSimThrusters; ++i) h += ",trig_t" + std::to_string(i);
  }
  if (current) h += ",current_n[m/s],current_e[m/s],current_d[m/s]";
  return h;
}

void writeRunFiles(const Scenario& sc, const RunResult& run, const fs::path& dir) {
  fs::create_directories(dir);
  {
    std::ofstream csv(dir / "timeseries.csv");
    if (!csv) throw std::runtime_error("cannot write " + (dir / "timeseries.csv").string());
    csv << csvHeader(run.has_thrusters, run.has_current) << '\n';
    char buf[32];
    auto put = [&](double v) {
      std::snprintf(buf, sizeof buf, ",%.10g", v);
      csv << buf;
    };
    for (const SampleRow& r : run.rows) {
      std::snprintf(buf, sizeof buf, "%.10g", r.t);
      csv << buf;
      for (const Vec6* v : {&r.eta, &r.eta_d, &r.nu, &r.nu_d, &r.tau_computed, &r.tau_sent})
        for (int i = 0; i < 6; ++i) put((*v)(i));
      for (bool b : r.triggered) csv << (b ? ",1" : ",0");
      for (const Vec6* v : {&r.s_location, &r.s_speed, &r.e_nu})
        for (int i = 0; i < 6; ++i) put((*v)(i));
      if (run.has_thrusters) {
        for (double u : r.u_sent) put(u);
        for (double f : r.thrust) put(f);
        for (bool b : r.thruster_sent) csv << (b ? ",1" : ",0");
      }
      if (run.has_current)
        for (int i = 0; i < 3; ++i) put(r.current(i));
      csv << '\n';
    }
    if (!csv) throw std::runtime_error("error writing " + (dir / "timeseries.csv").string());
  }
  std::ofstream js(dir / "summary.json");
  if (!js) throw std::runtime_error("cannot write " + (dir / "summary.json").string());
  // replace: a scenario path that is not UTF-8 must not make the writer throw.
  js << summaryJson(sc, run).dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace)
     << '\n';
  if (!js) throw std::runtime_error("error writing " + (dir / "summary.json").string());
}

void writeFileAtomically(const fs::path& path, const std::string& content) {
  static std::atomic<unsigned> counter{0};
  const fs::path dir = path.has_parent_path() ? path.parent_path() : fs::path(".");
  const fs::path tmp = dir / ("." + path.filename().string() + ".tmp." +
                              std::to_string(::getpid()) + "." + std::to_string(counter++));
  removeStaleFileTemporaries(dir, path.filename().string());
  try {
    {
      std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
      if (!out) throw std::runtime_error("cannot write " + tmp.string());
      out << content;
      out.flush();
      if (!out) throw std::runtime_error("error writing " + tmp.string());
    }
    fs::rename(tmp, path);
  } catch (...) {
    std::error_code ec;
    fs::remove(tmp, ec);
    throw;
  }
}

fs::path writeRunAtomically(const Scenario& sc, const RunResult& run, const fs::path& out_root,
                            const BeforeCommitHook& before_commit) {
  const fs::path parent = out_root / sc.name;
  fs::path final_dir = parent / run.controller;  // not const: returned by move
  const std::string tag = std::to_string(::getpid());
  const fs::path tmp = parent / ("." + run.controller + ".tmp." + tag);
  const fs::path old = parent / ("." + run.controller + ".old." + tag);
  fs::create_directories(parent);
  removeStaleRunTemporaries(parent);
  fs::remove_all(tmp);
  try {
    writeRunFiles(sc, run, tmp);
    if (before_commit) before_commit(tmp);
    if (fs::exists(final_dir)) fs::rename(final_dir, old);
    fs::rename(tmp, final_dir);
    fs::remove_all(old);
  } catch (...) {
    std::error_code ec;
    fs::remove_all(tmp, ec);
    if (!fs::exists(final_dir, ec) && fs::exists(old, ec))
      fs::rename(old, final_dir, ec);  // put it back
    throw;
  }
  return final_dir;
}

}  // namespace uuvtrack::sim
