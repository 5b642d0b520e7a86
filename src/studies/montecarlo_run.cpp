// The run loop of a Monte-Carlo study: the checks before it starts (options against the
// scenario, memory), the worker threads over the (run, controller) tasks and the output
// document they fill.
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <map>
#include <mutex>
#include <stdexcept>
#include <string>
#include <system_error>
#include <thread>
#include <utility>
#include <vector>

#include "output/progress.hpp"
#include "run/navigation.hpp"
#include "run/run.hpp"
#include "studies/montecarlo.hpp"
#include "studies/montecarlo_detail.hpp"
#include "uuvtrack/control/controller.hpp"

namespace uuvtrack::sim {

using montecarlo_detail::kKind;
using montecarlo_detail::kVersion;
using montecarlo_detail::numberText;
using montecarlo_detail::shardText;
using nlohmann::ordered_json;

std::string montecarlo_detail::shardText(const Shard& shard) {
  return std::to_string(shard.index) + "/" + std::to_string(shard.count);
}

namespace {

/// One (run, controller) result as a record.
MonteCarloRecord makeRecord(int run, ControllerKind kind, const RunDraws& draws, const RunResult& r,
                            const Scenario& sc) {
  MonteCarloRecord rec;
  rec.run = run;
  rec.controller = controllerKindName(kind);
  rec.ok = r.ok;
  rec.success = r.ok && (!sc.has_claims || withinClaims(r.errors, sc.claims));
  rec.failure_time = r.failure_time;
  rec.failure_message = r.failure_message;
  for (const ErrorFigure f : kAllErrorFigures) {
    rec.final_max[f] = r.errors[f].final_max;
    rec.rms[f] = r.errors[f].rms;
  }
  for (int n : r.triggers) rec.triggers += n;
  rec.has_thrusters = r.has_thrusters;
  rec.thruster_command_fraction = r.thrusterCommandFraction();
  rec.rejected_samples = r.rejected_samples;
  rec.min_abs_cos_theta = r.min_abs_cos_theta;
  rec.draws = draws;
  return rec;
}

/// The least positive of a and b (0: unknown).
double leastKnown(double a, double b) {
  if (a <= 0) return b;
  if (b <= 0) return a;
  return std::min(a, b);
}

std::string bytesText(double bytes) {
  const char* units[] = {"B", "KiB", "MiB", "GiB", "TiB", "PiB"};
  int u = 0;
  while (bytes >= 1024 && u < 5) {
    bytes /= 1024;
    ++u;
  }
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.3g %s", bytes, units[u]);
  return buf;
}

/// The tasks of a shard: its run indices, each with every controller.
std::size_t taskCount(const MonteCarloConfig& c, const Shard& shard) {
  if (shard.count < 1 || shard.index < 1 || shard.index > c.runs) return 0;
  const std::size_t runs = static_cast<std::size_t>((c.runs - shard.index) / shard.count) + 1;
  return runs * c.controllers.size();
}

}  // namespace

double monteCarloMemoryEstimate(const MonteCarloConfig& c, const Shard& shard) {
  // Per record: the struct, its JSON tree in the document (about 60 nodes, their keys and
  // the allocator's overhead) and its text (1.2 KiB with dump(1)), twice: the string and
  // the journal's line. Measured: the peak RSS grows by 5 KiB per record (4000 runs x 4
  // controllers of scenario1); the estimate, about 9 KiB, keeps a margin.
  constexpr double kPerRecord = sizeof(MonteCarloRecord) + 6.0 * 1024 + 2 * 1.2 * 1024;
  return static_cast<double>(taskCount(c, shard)) * kPerRecord;
}

double availableMemory() {
  double avail = 0;
  const long pages = ::sysconf(_SC_PHYS_PAGES), page = ::sysconf(_SC_PAGE_SIZE);
  if (pages > 0 && page > 0) avail = static_cast<double>(pages) * static_cast<double>(page);
  for (int resource : {RLIMIT_AS, RLIMIT_DATA}) {
    rlimit lim{};
    if (::getrlimit(resource, &lim) == 0 && lim.rlim_cur != RLIM_INFINITY)
      avail = leastKnown(avail, static_cast<double>(lim.rlim_cur));
  }
  std::ifstream cgroup("/sys/fs/cgroup/memory.max");
  std::string text;
  if (cgroup >> text && text != "max")
    avail = leastKnown(avail, std::strtod(text.c_str(), nullptr));
  return avail;
}

void checkMonteCarloRunnable(const Scenario& base, const MonteCarloConfig& c, const Shard& shard) {
  validateMonteCarlo(base, c, shard);
  auto fail = [](const std::string& what) { throw MonteCarloConfigError("montecarlo: " + what); };
  if (base.vehicle_model != VehicleModelKind::kGeneral && c.cg_cb_offset != 0)
    fail("cg_cb_offset (--cg-cb-offset) applies to vehicle_model: general only; " + base.file +
         " is a paper vehicle (its zG is not drawn), got " + numberText(c.cg_cb_offset));
  if (base.has_thrusters && c.thrust_limit_scale != 1)
    fail(
        "thrust_limit_scale (--thrust-limit-scale) does not apply to a vehicle with "
        "thrusters (" +
        base.file + ": the thrust curves limit the force), got " +
        numberText(c.thrust_limit_scale));
  if (!base.has_thrusters) {
    const std::pair<const char*, double> thruster_options[] = {
        {"thruster_gain_spread", c.thruster_gain_spread}, {"thruster_lag_max", c.thruster_lag_max}};
    for (const auto& [name, value] : thruster_options)
      if (value != 0)
        fail(std::string(name) + " (" + monteCarloOption(name) +
             ") applies to a vehicle with a `thrusters:` section only; " + base.file +
             " has none, got " + numberText(value));
  }
  if (c.duration > 0 && base.has_sensors) {  // the scenario's sensors against the shorter run
    std::string key;
    const long samples = std::lround(c.duration / base.control_period);
    const std::string problem = sensorsAgainstRun(base.sensors, samples, key);
    if (!problem.empty())
      fail("duration (" + monteCarloOption("duration") + ") " + numberText(c.duration) +
           " s: " + key + " of " + base.file + ": " + problem);
  }
  const double need = monteCarloMemoryEstimate(c, shard), avail = availableMemory();
  if (avail > 0 && need > 0.5 * avail)
    fail("runs (--runs) " + std::to_string(c.runs) + " x " + std::to_string(c.controllers.size()) +
         " controllers in shard " + shardText(shard) + " need about " + bytesText(need) +
         " of memory for the records and the document, more than half of the " + bytesText(avail) +
         " this process may use; split the study with --shard I/N (N >= " +
         std::to_string(static_cast<long long>(std::ceil(2 * need / avail))) +
         ") and uuvsim merge");
}

ordered_json runMonteCarlo(const Scenario& base, const MonteCarloConfig& c, const Shard& shard,
                           int jobs, bool progress) {
  MonteCarloRunOptions o;
  o.jobs = jobs;
  o.progress = progress;
  return runMonteCarlo(base, c, shard, o);
}

ordered_json runMonteCarlo(const Scenario& base, const MonteCarloConfig& c, const Shard& shard,
                           const MonteCarloRunOptions& options) {
  checkMonteCarloRunnable(base, c, shard);
  if (options.jobs < 1)
    throw MonteCarloConfigError("montecarlo: jobs (--jobs) must be >= 1, got " +
                                std::to_string(options.jobs));
  struct Task {
    int run;
    std::size_t controller;  // index into c.controllers
  };
  std::vector<Task> tasks;
  tasks.reserve(taskCount(c, shard));
  for (int i = shard.index - 1; i < c.runs; i += shard.count)
    for (std::size_t k = 0; k < c.controllers.size(); ++k) tasks.push_back(Task{i, k});
  std::vector<MonteCarloRecord> records(tasks.size());
  // The records of an interrupted run: their slots filled, their tasks skipped.
  std::vector<char> have(tasks.size(), 0);
  std::map<std::pair<int, std::string>, std::size_t> slot;
  for (std::size_t t = 0; t < tasks.size(); ++t)
    slot.emplace(
        std::make_pair(tasks[t].run,
                       std::string(controllerKindName(c.controllers[tasks[t].controller]))),
        t);
  for (const MonteCarloRecord& r : options.finished) {
    const auto it = slot.find({r.run, r.controller});
    if (it == slot.end() || have[it->second])
      throw MonteCarloConfigError("montecarlo: a finished record (run " + std::to_string(r.run) +
                                  ", " + r.controller + ") is not one of this study's, or twice");
    records[it->second] = r;
    have[it->second] = 1;
  }
  std::vector<std::size_t> todo;
  for (std::size_t t = 0; t < tasks.size(); ++t)
    if (!have[t]) todo.push_back(t);
  std::atomic<std::size_t> next{0}, done{0};
  std::mutex report;
  std::exception_ptr report_failure;  // the first on_record failure: stops the study
  std::atomic<bool> stopped{false};

  auto worker = [&]() {
    for (std::size_t n = next++; n < todo.size(); n = next++) {
      const std::size_t t = todo[n];
      const Task& task = tasks[t];
      const ControllerKind kind = c.controllers[task.controller];
      const RunDraws draws = drawRun(c, task.run, base);
      RunResult r;
      try {
        const Scenario sc = perturbedScenario(base, c, draws);
        ValidationResult v = sc.vehicle_model == VehicleModelKind::kGeneral
                                 ? validate(sc.general_plant)
                                 : validate(sc.plant);
        if (v.ok && sc.plant_thrusters) v = validate(*sc.plant_thrusters);
        if (!v.ok)
          throw std::runtime_error(std::string("perturbed plant invalid: ") + std::string(v.field) +
                                   ": " + (v.message ? v.message : ""));
        SplitMix64 noise = runGenerator(c.seed, static_cast<std::uint64_t>(task.run),
                                        1 + static_cast<std::uint64_t>(kind));
        SplitMix64 losses = runGenerator(c.seed, static_cast<std::uint64_t>(task.run),
                                         5 + static_cast<std::uint64_t>(kind));
        RunOptions opt;
        opt.keep_rows = false;
        if (base.has_estimator) {
          // The study's sigmas are the groups' (the noise added and the filter's R alike).
          NavigationChain nav(sc, monteCarloEstimator(base.estimator, c.noise_eta, c.noise_nu),
                              base.sensors, noise, losses);
          opt.measure = [&nav](double time, Vec6& eta, Vec6& nu) { nav.measure(time, eta, nu); };
          opt.sent = [&nav](const Vec6& tau) { nav.sent(tau); };
          r = runScenario(sc, kind, opt);
        } else {
          SensorModel sensors(monteCarloSensors(base.sensors, c), noise, losses);
          opt.measure = [&sensors](double, Vec6& eta, Vec6& nu) { sensors.apply(eta, nu); };
          r = runScenario(sc, kind, opt);
        }
      } catch (const std::exception& e) {
        r = RunResult{};
        r.ok = false;
        r.failure_message = e.what();
      }
      records[t] = makeRecord(task.run, kind, draws, r, base);
      if (options.on_record) {
        const std::lock_guard<std::mutex> lock(report);
        try {
          if (!report_failure) options.on_record(records[t]);
        } catch (...) {
          report_failure = std::current_exception();
          next = todo.size();
          stopped = true;
        }
      }
      ++done;
    }
  };

  const auto wall0 = std::chrono::steady_clock::now();
  const int wanted =
      std::max(1, std::min({options.jobs, kMaxMonteCarloJobs,
                            static_cast<int>(std::min<std::size_t>(
                                std::max<std::size_t>(todo.size(), 1), kMaxMonteCarloJobs))}));
  std::vector<std::thread> pool;
  pool.reserve(static_cast<std::size_t>(wanted));
  // A thread the system will not start (std::system_error: EAGAIN under a process or
  // memory limit) is done without; the work queue is shared, so fewer threads do it all.
  try {
    for (int i = 0; i < wanted; ++i) {
      if (options.thread_start_limit >= 0 && i >= options.thread_start_limit)
        throw std::system_error(std::make_error_code(std::errc::resource_unavailable_try_again),
                                "thread start refused (test limit)");
      pool.emplace_back(worker);
    }
  } catch (const std::system_error& e) {
    std::fprintf(stderr, "uuvsim montecarlo: started %zu of %d threads (%s)%s\n", pool.size(),
                 wanted, e.what(), pool.empty() ? "; running on the calling thread" : "");
  }
  auto elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  };
  const int n_threads = std::max<int>(1, static_cast<int>(pool.size()));
  if (pool.empty()) {
    worker();
  } else if (options.progress) {
    ProgressReporter reporter(todo.size(), "runs", progressStyleFor(stderr, false));
    while (done.load() < todo.size() && !stopped.load()) {
      reporter.update(done.load(), elapsed());
      std::this_thread::sleep_for(std::chrono::milliseconds(250));
    }
    reporter.finish(elapsed());
  }
  for (std::thread& th : pool) th.join();
  if (report_failure) std::rethrow_exception(report_failure);

  ordered_json doc;
  doc["kind"] = kKind;
  doc["version"] = kVersion;
  doc["config"] = monteCarloConfigJson(base, c);
  std::vector<std::string> names;
  for (ControllerKind k : c.controllers) names.emplace_back(controllerKindName(k));
  doc["summary"] = summarizeMonteCarlo(c.runs, names, records);
  doc["records"] = records;
  doc["info"] = {{"shards", {shardText(shard)}},
                 {"jobs", n_threads},
                 {"wall_s", elapsed()},
                 {"records_resumed", options.finished.size()},
                 {"records_computed", todo.size()}};
  return doc;
}

}  // namespace uuvtrack::sim
