/// \file
/// Whole-scenario benchmarks: one 100 s run of sim::runScenario (CVODE, the rows kept in
/// memory, no files written) per controller and scenario; CVODE against fixed-step RK4 at
/// the step that reaches the same accuracy; batches of independent runs on both cores.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

#include <benchmark/benchmark.h>

#include "fixtures.hpp"
#include "rk4.hpp"
#include "shared_trig_rhs.hpp"

namespace uuvtrack::bench {
namespace {

/// Requirement of the comparison: final state within this of the tight reference.
constexpr double kAccuracy = 1e-6;

/// Very tight CVODE tolerances for the reference runs.
sim::SolverOptions tightOptions(const sim::Scenario& sc) {
  sim::SolverOptions o = sc.solver;
  o.rtol = 1e-12;
  o.atol = 1e-14;
  o.max_steps = 1000000;
  return o;
}

/// One scenario's reference: the thrust EDLISMC held in every period of a closed-loop run
/// at tight tolerances, and that run's final state. Replaying the thrust isolates the
/// integrator from the controller (a trigger decision flipped by a 1e-9 difference would
/// otherwise dominate the comparison).
struct Reference12 {
  std::vector<Vector6<double>> tau;
  sim::Vec12 final_state;
  int rk4_substeps = 0;                       ///< smallest RK4 steps per period within kAccuracy
  double rk4_error = 0;                       ///< its final-state error
  double cvode_error = 0;                     ///< CVODE at the scenario's tolerances, same replay
  std::vector<std::pair<int, double>> sweep;  ///< (substeps, error) tried
};

sim::Vec12 replayCvode(const sim::Scenario& sc, const sim::SolverOptions& o,
                       const std::vector<Vector6<double>>& tau, sim::SolverStats* stats = nullptr,
                       const sim::RestartOptions& restart = sim::RestartOptions{},
                       long* reinits = nullptr) {
  sim::CvodePlant plant(sc.plant, sc.disturbance, o, sc.cos_theta_min, sc.thrust_limit);
  plant.setRestartOptions(restart);
  sim::Vec12 x;
  x << sc.eta0, sc.nu0;
  const double T = sc.control_period;
  for (std::size_t k = 0; k < tau.size(); ++k) {
    const double t0 = static_cast<double>(k) * T;
    plant.advance(t0, static_cast<double>(k + 1) * T, tau[k], x);
  }
  if (stats) *stats = plant.stats();
  if (reinits) *reinits = plant.reinits();
  return x;
}

sim::Vec12 replayRk4(const sim::Scenario& sc, const sim::CvodePlant& plant, int n,
                     const std::vector<Vector6<double>>& tau, Rk4Stats* stats = nullptr) {
  sim::Vec12 x;
  x << sc.eta0, sc.nu0;
  const double T = sc.control_period;
  Rk4Stats s;
  for (std::size_t k = 0; k < tau.size(); ++k) {
    const double t0 = static_cast<double>(k) * T;
    rk4Advance(plant, t0, static_cast<double>(k + 1) * T, n, tau[k], x, s);
  }
  if (stats) *stats = s;
  return x;
}

double maxAbsDiff(const sim::Vec12& a, const sim::Vec12& b) {
  return (a - b).cwiseAbs().maxCoeff();
}

/// Built once per scenario: the tight reference and the search for the RK4 step.
const Reference12& reference(const std::string& name) {
  static std::mutex mutex;
  static std::map<std::string, Reference12> cache;
  const std::lock_guard<std::mutex> lock(mutex);
  auto it = cache.find(name);
  if (it != cache.end()) return it->second;
  const sim::Scenario& sc = scenario(name);
  Reference12 r;
  sim::CvodePlant tight(sc.plant, sc.disturbance, tightOptions(sc), sc.cos_theta_min,
                        sc.thrust_limit);
  r.final_state = closedLoop(
      sc, ControllerKind::kEdlismc,
      [&](double t0, double t1, const Vector6<double>& tau, sim::Vec12& x) {
        tight.advance(t0, t1, tau, x);
      },
      &r.tau);
  r.cvode_error = maxAbsDiff(replayCvode(sc, sc.solver, r.tau), r.final_state);
  const sim::CvodePlant rhs(sc.plant, sc.disturbance, sc.solver, sc.cos_theta_min, sc.thrust_limit);
  for (int n = 1; n <= 256; n = (n < 8) ? n + 1 : n * 2) {
    const double err = maxAbsDiff(replayRk4(sc, rhs, n, r.tau), r.final_state);
    r.sweep.emplace_back(n, err);
    if (std::isfinite(err) && err < kAccuracy) {
      r.rk4_substeps = n;
      r.rk4_error = err;
      break;
    }
  }
  // Bisect between the last count that failed and the first that passed.
  if (r.rk4_substeps > 8) {
    int lo = r.rk4_substeps / 2, hi = r.rk4_substeps;
    while (hi - lo > 1) {
      const int mid = (lo + hi) / 2;
      const double err = maxAbsDiff(replayRk4(sc, rhs, mid, r.tau), r.final_state);
      r.sweep.emplace_back(mid, err);
      if (std::isfinite(err) && err < kAccuracy) {
        hi = mid;
        r.rk4_error = err;
      } else {
        lo = mid;
      }
    }
    r.rk4_substeps = hi;
  }
  std::fprintf(stderr,
               "# %s: CVODE (rtol %g, atol %g) replay error %.3g; RK4 sweep (steps/period: error):",
               name.c_str(), sc.solver.rtol, sc.solver.atol, r.cvode_error);
  for (const auto& [n, e] : r.sweep) std::fprintf(stderr, " %d: %.3g", n, e);
  std::fprintf(stderr, "\n");
  return cache.emplace(name, std::move(r)).first->second;
}

/// sim::runScenario: one 100 s closed-loop run with CVODE, as the simulator does it
/// (without writing files).
void BM_Scenario(benchmark::State& state, const char* name, ControllerKind kind) {
  const sim::Scenario& sc = scenario(name);
  sim::RunResult run;
  const AllocationProbe probe;
  for (auto _ : state) {
    run = sim::runScenario(sc, kind);
    benchmark::DoNotOptimize(run.final_state.data());
  }
  probe.report(state, "allocs_per_run");
  if (!run.ok) state.SkipWithError(run.failure_message.c_str());
  state.counters["cvode_steps"] = static_cast<double>(run.solver.steps);
  state.counters["rhs_evals"] = static_cast<double>(run.solver.rhs_evals);
  state.counters["samples"] = static_cast<double>(run.rows.size());
  // Samples at which no channel transmitted: the held thrust did not change there.
  double idle = 0;
  for (const sim::SampleRow& r : run.rows)
    idle += std::none_of(r.triggered.begin(), r.triggered.end(), [](bool b) { return b; }) ? 1 : 0;
  state.counters["idle_samples"] = idle;
}

/// DLISMC (time-triggered: the run is not chaotic) at the tight tolerances of tightOptions,
/// the reference of BM_DlismcSolver, built once per scenario.
const sim::RunResult& dlismcReference(const std::string& name) {
  static std::mutex mutex;
  static std::map<std::string, sim::RunResult> cache;
  const std::lock_guard<std::mutex> lock(mutex);
  auto it = cache.find(name);
  if (it != cache.end()) return it->second;
  sim::Scenario sc = scenario(name);
  sc.solver = tightOptions(sc);
  return cache.emplace(name, sim::runScenario(sc, ControllerKind::kDlismc)).first->second;
}

/// One 100 s DLISMC run with the scenario file's integrator (fast = false: CVODE Adams
/// rtol 1e-8) or the Monte-Carlo default (fast = true: sim::fastSolverOptions, ERK). The
/// counters give the largest position / angle error at any sample against dlismcReference.
void BM_DlismcSolver(benchmark::State& state, const char* name, bool fast) {
  sim::Scenario sc = scenario(name);
  if (fast) sc.solver = sim::fastSolverOptions(sc.solver);
  const sim::RunResult& ref = dlismcReference(name);
  sim::RunResult run;
  const AllocationProbe probe;
  for (auto _ : state) {
    run = sim::runScenario(sc, ControllerKind::kDlismc);
    benchmark::DoNotOptimize(run.final_state.data());
  }
  probe.report(state, "allocs_per_run");
  if (!run.ok || run.rows.size() != ref.rows.size()) {
    state.SkipWithError("run failed or stopped early");
    return;
  }
  double pos = 0, ang = 0;
  for (std::size_t k = 0; k < run.rows.size(); ++k) {
    const Vector6<double> d = run.rows[k].eta - ref.rows[k].eta;
    pos = std::max(pos, d.head<3>().cwiseAbs().maxCoeff());
    ang = std::max(ang, d.tail<3>().cwiseAbs().maxCoeff());
  }
  state.counters["max_err_m"] = pos;
  state.counters["max_err_rad"] = ang;
  state.counters["steps"] = static_cast<double>(run.solver.steps);
  state.counters["rhs_evals"] = static_cast<double>(run.solver.rhs_evals);
}

/// The EDLISMC thrust of the reference replayed through CVODE at the scenario's tolerances.
void BM_ReplayCvode(benchmark::State& state, const char* name) {
  const sim::Scenario& sc = scenario(name);
  const Reference12& ref = reference(name);
  sim::SolverStats stats;
  sim::Vec12 x;
  for (auto _ : state) {
    x = replayCvode(sc, sc.solver, ref.tau, &stats);
    benchmark::DoNotOptimize(x.data());
  }
  state.counters["steps"] = static_cast<double>(stats.steps);
  state.counters["rhs_evals"] = static_cast<double>(stats.rhs_evals);
  state.counters["error"] = maxAbsDiff(x, ref.final_state);
}

/// The same replay through RK4 at the coarsest step within kAccuracy of the reference.
void BM_ReplayRk4(benchmark::State& state, const char* name) {
  const sim::Scenario& sc = scenario(name);
  const Reference12& ref = reference(name);
  if (ref.rk4_substeps == 0) {
    state.SkipWithError("no RK4 step up to T/256 reaches the accuracy");
    return;
  }
  const sim::CvodePlant rhs(sc.plant, sc.disturbance, sc.solver, sc.cos_theta_min, sc.thrust_limit);
  Rk4Stats stats;
  sim::Vec12 x;
  for (auto _ : state) {
    x = replayRk4(sc, rhs, ref.rk4_substeps, ref.tau, &stats);
    benchmark::DoNotOptimize(x.data());
  }
  state.counters["steps"] = static_cast<double>(stats.steps);
  state.counters["rhs_evals"] = static_cast<double>(stats.rhs_evals);
  state.counters["h_ms"] = 1e3 * sc.control_period / ref.rk4_substeps;
  state.counters["error"] = maxAbsDiff(x, ref.final_state);
}

/// The whole closed loop (controller + RK4 at that step), nothing logged: what a 100 s
/// scenario costs with a fixed-step plant.
void BM_ClosedLoopRk4(benchmark::State& state, const char* name, ControllerKind kind) {
  const sim::Scenario& sc = scenario(name);
  const Reference12& ref = reference(name);
  if (ref.rk4_substeps == 0) {
    state.SkipWithError("no RK4 step up to T/256 reaches the accuracy");
    return;
  }
  const sim::CvodePlant rhs(sc.plant, sc.disturbance, sc.solver, sc.cos_theta_min, sc.thrust_limit);
  Rk4Stats stats;
  const AllocationProbe probe;
  for (auto _ : state) {
    stats = Rk4Stats{};
    const sim::Vec12 x =
        closedLoop(sc, kind, [&](double t0, double t1, const Vector6<double>& tau, sim::Vec12& xs) {
          rk4Advance(rhs, t0, t1, ref.rk4_substeps, tau, xs, stats);
        });
    benchmark::DoNotOptimize(x.data());
  }
  probe.report(state, "allocs_per_run");
  state.counters["rhs_evals"] = static_cast<double>(stats.rhs_evals);
}

/// The same closed loop with the shared-trigonometry right-hand side (the proposed fix).
void BM_ClosedLoopRk4Shared(benchmark::State& state, const char* name, ControllerKind kind) {
  const sim::Scenario& sc = scenario(name);
  const Reference12& ref = reference(name);
  if (ref.rk4_substeps == 0) {
    state.SkipWithError("no RK4 step up to T/256 reaches the accuracy");
    return;
  }
  const int n = ref.rk4_substeps;
  const double h = sc.control_period / n;
  const double tmax = sc.thrust_limit;
  SharedTrigRhs f(sc, n);
  long rhs_evals = 0;
  const AllocationProbe probe;
  for (auto _ : state) {
    rhs_evals = 0;
    const sim::Vec12 x =
        closedLoop(sc, kind, [&](double t0, double, const Vector6<double>& tau, sim::Vec12& xs) {
          rk4AdvanceShared(f, t0, n, h, tau.cwiseMax(-tmax).cwiseMin(tmax), xs, rhs_evals);
        });
    benchmark::DoNotOptimize(x.data());
  }
  probe.report(state, "allocs_per_run");
  state.counters["rhs_evals"] = static_cast<double>(rhs_evals);
  // Accuracy of this right-hand side on the reference replay (must match BM_ReplayRk4).
  sim::Vec12 x;
  x << sc.eta0, sc.nu0;
  long dummy = 0;
  for (std::size_t k = 0; k < ref.tau.size(); ++k)
    rk4AdvanceShared(f, static_cast<double>(k) * sc.control_period, n, h, ref.tau[k], x, dummy);
  state.counters["replay_error"] = maxAbsDiff(x, ref.final_state);
}

/// CVODE replays at other settings: steps, RHS evaluations and final-state error against
/// the tight reference (the scenario's default is Adams, rtol 1e-8, atol 1e-9).
void BM_ReplayCvodeOptions(benchmark::State& state, const char* name, sim::SolverMethod method,
                           double rtol, double atol) {
  const sim::Scenario& sc = scenario(name);
  const Reference12& ref = reference(name);
  sim::SolverOptions o = sc.solver;
  o.method = method;
  o.rtol = rtol;
  o.atol = atol;
  sim::SolverStats stats;
  sim::Vec12 x;
  for (auto _ : state) {
    x = replayCvode(sc, o, ref.tau, &stats);
    benchmark::DoNotOptimize(x.data());
  }
  state.counters["steps"] = static_cast<double>(stats.steps);
  state.counters["rhs_evals"] = static_cast<double>(stats.rhs_evals + stats.rhs_evals_jac);
  state.counters["error"] = maxAbsDiff(x, ref.final_state);
}

/// The default replay with one restart setting changed: what each of the CVODE fixes of
/// src/plant/plant.cpp (no re-init when nothing changed, the previous first step reused, a
/// lower maximum order) does to steps, RHS evaluations, time and error.
void BM_ReplayCvodeRestart(benchmark::State& state, const char* name, bool skip, bool reuse,
                           int max_order) {
  const sim::Scenario& sc = scenario(name);
  const Reference12& ref = reference(name);
  sim::RestartOptions r;
  r.skip_unchanged = skip;
  r.reuse_init_step = reuse;
  r.max_order = max_order;
  sim::SolverStats stats;
  long reinits = 0;
  sim::Vec12 x;
  for (auto _ : state) {
    x = replayCvode(sc, sc.solver, ref.tau, &stats, r, &reinits);
    benchmark::DoNotOptimize(x.data());
  }
  state.counters["steps"] = static_cast<double>(stats.steps);
  state.counters["rhs_evals"] = static_cast<double>(stats.rhs_evals);
  state.counters["reinits"] = static_cast<double>(reinits);
  state.counters["error"] = maxAbsDiff(x, ref.final_state);
}

/// Independent runs, one per thread: items_per_second is runs per second over all threads.
void BM_BatchCvode(benchmark::State& state) {
  const sim::Scenario& sc = scenario("scenario1");
  for (auto _ : state) {
    const sim::RunResult run = sim::runScenario(sc, ControllerKind::kEdlismc);
    benchmark::DoNotOptimize(run.final_state.data());
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_BatchRk4(benchmark::State& state) {
  const sim::Scenario& sc = scenario("scenario1");
  const int n = reference("scenario1").rk4_substeps;
  const sim::CvodePlant rhs(sc.plant, sc.disturbance, sc.solver, sc.cos_theta_min, sc.thrust_limit);
  for (auto _ : state) {
    Rk4Stats stats;
    const sim::Vec12 x =
        closedLoop(sc, ControllerKind::kEdlismc,
                   [&](double t0, double t1, const Vector6<double>& tau, sim::Vec12& xs) {
                     rk4Advance(rhs, t0, t1, std::max(n, 1), tau, xs, stats);
                   });
    benchmark::DoNotOptimize(x.data());
  }
  state.SetItemsProcessed(state.iterations());
}

// ------------------------------------------------------------------ registration
// Every benchmark of a grid is registered in a loop, its name built from its parameters
// (`uuvtrack_bench --benchmark_list_tests` lists them).

constexpr const char* kScenarios[] = {"scenario1", "scenario2"};

/// "1e-6" for 1e-6 (printf's "%g" writes "1e-06").
std::string tolName(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  std::string s = buf;
  const std::size_t e = s.find("e-0");
  if (e != std::string::npos) s.erase(e + 2, 1);
  return s;
}

/// CVODE settings compared by BM_ReplayCvodeOptions (the scenario's default: Adams 1e-8/1e-9).
struct CvodeSetting {
  sim::SolverMethod method;
  double rtol, atol;
};
constexpr CvodeSetting kCvodeSettings[] = {{sim::SolverMethod::kAdams, 1e-6, 1e-7},
                                           {sim::SolverMethod::kAdams, 1e-7, 1e-8},
                                           {sim::SolverMethod::kBdf, 1e-8, 1e-9},
                                           {sim::SolverMethod::kBdf, 1e-6, 1e-7}};

/// Restart settings compared by BM_ReplayCvodeRestart (max_order 0 = CVODE's 12).
struct RestartSetting {
  bool skip_unchanged, reuse_init_step;
  int max_order;
};
constexpr RestartSetting kRestartSettings[] = {
    {false, false, 0}, {true, false, 0}, {false, true, 0}, {true, true, 0}, {true, true, 3},
    {true, true, 4},   {true, true, 5},  {true, true, 6},  {true, true, 8}};

std::string restartName(const RestartSetting& r) {
  std::string n = r.skip_unchanged && r.reuse_init_step ? "skip_reuse"
                  : r.skip_unchanged                    ? "skip_unchanged"
                  : r.reuse_init_step                   ? "reuse_init_step"
                                                        : "reinit_every_sample";
  if (r.max_order > 0) n += "_maxord" + std::to_string(r.max_order);
  return n;
}

template <class F>
void add(const std::string& name, F&& fn) {
  benchmark::RegisterBenchmark(name.c_str(), std::forward<F>(fn))->Unit(benchmark::kMillisecond);
}

const bool kRegistered = [] {
  for (const std::string sc : kScenarios)
    for (const ControllerKind k : sim::kAllControllers)
      add("BM_Scenario/" + sc + "_" + controllerKindName(k),
          [sc, k](benchmark::State& st) { BM_Scenario(st, sc.c_str(), k); });
  for (const std::string sc : kScenarios)
    for (const bool fast : {false, true})
      add("BM_DlismcSolver/" + sc + (fast ? "_erk_fast" : "_cvode_scenario"),
          [sc, fast](benchmark::State& st) { BM_DlismcSolver(st, sc.c_str(), fast); });
  for (const std::string sc : kScenarios) {
    add("BM_ReplayCvode/" + sc, [sc](benchmark::State& st) { BM_ReplayCvode(st, sc.c_str()); });
    add("BM_ReplayRk4/" + sc, [sc](benchmark::State& st) { BM_ReplayRk4(st, sc.c_str()); });
  }
  for (const std::string sc : kScenarios)
    for (const ControllerKind k : sim::kAllControllers)
      add("BM_ClosedLoopRk4/" + sc + "_" + controllerKindName(k),
          [sc, k](benchmark::State& st) { BM_ClosedLoopRk4(st, sc.c_str(), k); });
  // The shared-trigonometry right-hand side with the two sliding-mode controllers.
  for (const std::string sc : kScenarios)
    for (const ControllerKind k : {ControllerKind::kEdlismc, ControllerKind::kDlismc})
      add("BM_ClosedLoopRk4Shared/" + sc + "_" + controllerKindName(k),
          [sc, k](benchmark::State& st) { BM_ClosedLoopRk4Shared(st, sc.c_str(), k); });
  for (const CvodeSetting& c : kCvodeSettings)
    add(std::string("BM_ReplayCvodeOptions/scenario1_") +
            (c.method == sim::SolverMethod::kBdf ? "bdf" : "adams") + "_rtol" + tolName(c.rtol) +
            "_atol" + tolName(c.atol),
        [c](benchmark::State& st) {
          BM_ReplayCvodeOptions(st, "scenario1", c.method, c.rtol, c.atol);
        });
  for (const RestartSetting& r : kRestartSettings)
    add("BM_ReplayCvodeRestart/scenario1_" + restartName(r), [r](benchmark::State& st) {
      BM_ReplayCvodeRestart(st, "scenario1", r.skip_unchanged, r.reuse_init_step, r.max_order);
    });
  return true;
}();

BENCHMARK(BM_BatchCvode)->Threads(1)->Threads(2)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BatchRk4)->Threads(1)->Threads(2)->UseRealTime()->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace uuvtrack::bench
