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
#include "config/scenario.hpp"
#include "output/run_files.hpp"
#include "run/run.hpp"
#include "run/sim_controller.hpp"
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
