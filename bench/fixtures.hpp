#pragma once
/// \file
/// Shared set-up of the benchmarks: the paper's scenarios, the measured inputs of a real
/// closed-loop run (so every controller branch is exercised as in the simulator), the
/// float copy of the double parameters, and the allocation counter as a benchmark counter.
#include <cstdint>
#include <cstdlib>
#include <map>
#include <mutex>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "alloc_counter.hpp"
#include "scenario.hpp"
#include "simulation.hpp"
#include "uuvtrack/control/controller.hpp"

namespace uuvtrack::bench {

/// The scenario folder: $UUVTRACK_BENCH_SCENARIO_DIR when set, else the source tree's.
inline std::string scenarioDir() {
  const char* env = std::getenv("UUVTRACK_BENCH_SCENARIO_DIR");
  return (env && *env) ? env : UUVTRACK_SCENARIO_DIR;
}

/// <scenarioDir()>/<name>.yaml, read once.
inline const sim::Scenario& scenario(const std::string& name) {
  static std::mutex mutex;
  const std::lock_guard<std::mutex> lock(mutex);
  static std::map<std::string, sim::Scenario> cache;
  auto it = cache.find(name);
  if (it == cache.end())
    it = cache.emplace(name, sim::loadScenario(scenarioDir() + "/" + name + ".yaml")).first;
  return it->second;
}

/// What a controller sees at one sample, in the controller's scalar.
template <class Scalar>
struct ControlInput {
  Scalar t;
  Vector6<Scalar> eta, nu;
  Reference<Scalar> ref;
};

/// The inputs the controller `kind` saw in the simulator on `scenario_name` (1000 samples).
template <class Scalar>
const std::vector<ControlInput<Scalar>>& recordedInputs(const std::string& scenario_name,
                                                        ControllerKind kind) {
  static std::map<std::pair<std::string, int>, std::vector<ControlInput<Scalar>>> cache;
  const auto key = std::make_pair(scenario_name, static_cast<int>(kind));
  auto it = cache.find(key);
  if (it != cache.end()) return it->second;
  const sim::Scenario& sc = scenario(scenario_name);
  const sim::RunResult run = sim::runScenario(sc, kind);
  std::vector<ControlInput<Scalar>> in;
  in.reserve(run.rows.size());
  for (const sim::SampleRow& r : run.rows) {
    const Reference<double> ref = sc.trajectory.evaluate(r.t);
    ControlInput<Scalar> c;
    c.t = static_cast<Scalar>(r.t);
    c.eta = r.eta.cast<Scalar>();
    c.nu = r.nu.cast<Scalar>();
    c.ref.eta_d = ref.eta_d.cast<Scalar>();
    c.ref.eta_d_dot = ref.eta_d_dot.cast<Scalar>();
    c.ref.eta_d_ddot = ref.eta_d_ddot.cast<Scalar>();
    in.push_back(c);
  }
  return cache.emplace(key, std::move(in)).first->second;
}

template <class S>
VehicleParams<S> castParams(const VehicleParams<double>& d) {
  VehicleParams<S> p;
  p.m0 = S(d.m0);
  p.zG = S(d.zG);
  p.g = S(d.g);
  p.Ixx = S(d.Ixx);
  p.Iyy = S(d.Iyy);
  p.Izz = S(d.Izz);
  p.Ip = S(d.Ip);
  p.Iq = S(d.Iq);
  p.Ir = S(d.Ir);
  p.KQ = S(d.KQ);
  p.KT = S(d.KT);
  p.dt1 = S(d.dt1);
  p.dt2 = S(d.dt2);
  p.d1 = S(d.d1);
  p.d2 = S(d.d2);
  p.tau_max = S(d.tau_max);
  p.coriolis_factor = S(d.coriolis_factor);
  p.reaction_torque = d.reaction_torque;
  p.sway_roll_coupling = d.sway_roll_coupling;
  return p;
}

template <class S>
IsmcLoopParams<S> castParams(const IsmcLoopParams<double>& d) {
  IsmcLoopParams<S> p;
  p.alpha1 = d.alpha1.cast<S>();
  p.alpha2 = d.alpha2.cast<S>();
  p.eps = d.eps.cast<S>();
  return p;
}

/// The scenario's double controller parameters in scalar S.
template <class S>
ControllerParams<S> castParams(const ControllerParams<double>& d) {
  ControllerParams<S> p;
  p.kind = d.kind;
  p.period = S(d.period);
  p.tau_max = S(d.tau_max);
  p.cos_theta_min = S(d.cos_theta_min);
  p.model = castParams<S>(d.model);
  p.ismc.location = castParams<S>(d.ismc.location);
  p.ismc.speed = castParams<S>(d.ismc.speed);
  p.ismc.compensate_reaction_torque = d.ismc.compensate_reaction_torque;
  p.ismc.nu_d_dot = d.ismc.nu_d_dot;
  p.ismc.coupling = d.ismc.coupling;
  p.ismc.anti_windup = d.ismc.anti_windup;
  p.trigger.sigma = d.trigger.sigma.cast<S>();
  p.trigger.xi = d.trigger.xi.cast<S>();
  p.trigger.min_interval = S(d.trigger.min_interval);
  p.pid.kp = d.pid.kp.cast<S>();
  p.pid.ki = d.pid.ki.cast<S>();
  p.pid.kd = d.pid.kd.cast<S>();
  p.dlpid.kp_location = d.dlpid.kp_location.cast<S>();
  p.dlpid.ki_location = d.dlpid.ki_location.cast<S>();
  p.dlpid.kp_speed = d.dlpid.kp_speed.cast<S>();
  p.dlpid.ki_speed = d.dlpid.ki_speed.cast<S>();
  return p;
}

/// Counts the allocations of the timed loop; report() sets the counter `name` to
/// allocations per iteration (per thread for threaded benchmarks).
class AllocationProbe {
 public:
  AllocationProbe() : start_(allocationCount()) {}
  void report(benchmark::State& state, const char* name = "allocs_per_iter") const {
    const double n = static_cast<double>(allocationCount() - start_);
    const double iters = static_cast<double>(state.iterations());
    state.counters[name] =
        benchmark::Counter(iters > 0 ? n / iters : 0.0, benchmark::Counter::kAvgThreads);
  }

 private:
  std::uint64_t start_;
};

}  // namespace uuvtrack::bench
