// uuvsim: runs scenario files through the uuvtrack controllers and the CVODE plant.
//   uuvsim run SCENARIO... [--controller edlismc|dlismc|pid|dlpid|all] [--out DIR]
//   uuvsim validate SCENARIO...
#include <cstdio>
#include <exception>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "scenario.hpp"
#include "simulation.hpp"
#include "uuvtrack/control/controller.hpp"

namespace {

using uuvtrack::ControllerKind;
using namespace uuvtrack::sim;

const char* const kChannels[6] = {"tau_u", "tau_v", "tau_w", "tau_p", "tau_q", "tau_r"};

/// Reads every file; prints each error. Returns false if any failed.
bool loadAll(const std::vector<std::string>& files, std::vector<Scenario>& out) {
  bool ok = true;
  for (const std::string& f : files) {
    try {
      out.push_back(loadScenario(f));
    } catch (const ScenarioError& e) {
      std::cerr << e.what() << '\n';
      ok = false;
    }
  }
  return ok;
}

void printTables(const Scenario& sc, const std::vector<RunResult>& runs) {
  std::printf("\n== %s (%s): %g s, T = %g s, %d time-triggered samples per channel\n",
              sc.name.c_str(), sc.file.c_str(), sc.duration, sc.control_period, sc.samples);
  std::printf("Triggers per channel (count, ratio to %d)\n", sc.samples);
  std::printf("%-12s", "controller");
  for (const char* c : kChannels) std::printf(" %13s", c);
  std::printf(" %13s\n", "all six");
  std::printf("%-12s", "time-trig.");
  for (int i = 0; i < 6; ++i) std::printf(" %6d %5.1f%%", sc.samples, 100.0);
  std::printf(" %6d %5.1f%%\n", 6 * sc.samples, 100.0);
  for (const RunResult& r : runs) {
    std::printf("%-12s", r.controller.c_str());
    int total = 0;
    for (int n : r.triggers) {
      std::printf(" %6d %5.1f%%", n, 100.0 * n / sc.samples);
      total += n;
    }
    std::printf(" %6d %5.1f%%\n", total, 100.0 * total / (6.0 * sc.samples));
  }
  std::printf("Errors: rms over the run / max |single axis| over the last %g s\n", kFinalWindow);
  std::printf("%-12s %19s %19s %19s %19s %8s %9s  %s\n", "controller", "position[m]", "angle[rad]",
              "lin.vel[m/s]", "ang.vel[rad/s]", "steps", "wall[ms]", "status");
  for (const RunResult& r : runs) {
    std::printf("%-12s", r.controller.c_str());
    for (const ErrorFigure* f : {&r.position, &r.angle, &r.linear_velocity, &r.angular_velocity})
      std::printf(" %9.4f /%8.4f", f->rms, f->final_max);
    std::printf(" %8ld %9.2f  %s\n", r.solver.steps, 1e3 * r.wall_s,
                r.ok ? "ok" : ("FAILED: " + r.failure_message).c_str());
  }
}

int runCommand(const std::vector<std::string>& files, const std::vector<std::string>& controllers,
               const std::string& out) {
  std::vector<ControllerKind> kinds;
  for (const std::string& c : controllers) {
    if (c == "all") {
      for (ControllerKind k : kAllControllers) kinds.push_back(k);
      continue;
    }
    ControllerKind k{};
    if (!uuvtrack::controllerKindFromName(c.c_str(), k)) {
      std::cerr << "uuvsim: unknown controller '" << c << "' (edlismc, dlismc, pid, dlpid, all)\n";
      return 2;
    }
    kinds.push_back(k);
  }
  std::vector<Scenario> scenarios;
  if (!loadAll(files, scenarios)) {
    std::cerr << "uuvsim: nothing was run (fix the scenario files above)\n";
    return 2;
  }
  for (std::size_t i = 0; i < scenarios.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (scenarios[i].name == scenarios[j].name) {
        std::cerr << scenarios[i].file << ": name '" << scenarios[i].name << "' is also used by "
                  << scenarios[j].file << " (outputs would collide)\n";
        return 2;
      }
  bool all_ok = true;
  for (const Scenario& sc : scenarios) {
    std::vector<RunResult> runs;
    for (ControllerKind k : kinds) {
      runs.push_back(runScenario(sc, k));
      const RunResult& r = runs.back();
      const auto dir = writeRunAtomically(sc, r, out);
      if (!r.ok) {
        all_ok = false;
        std::cerr << sc.file << ": " << r.controller << ": run failed at t = " << r.failure_time
                  << " s: " << r.failure_message << " (partial output in " << dir.string() << ")\n";
      }
    }
    printTables(sc, runs);
  }
  std::printf("\nOutputs in %s/<scenario>/<controller>/{timeseries.csv,summary.json}\n", out.c_str());
  return all_ok ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"uuvsim: trajectory-tracking simulations of the uuvtrack controllers "
               "(EDLISMC, DLISMC, PID, DLPID) on a CVODE-integrated 6-DoF UUV"};
  app.require_subcommand(1);

  std::vector<std::string> run_files;
  std::vector<std::string> controllers{"all"};
  std::string out = "out";
  CLI::App* run = app.add_subcommand("run", "Run scenarios, write DIR/<scenario>/<controller>/, print tables");
  run->add_option("scenarios", run_files, "Scenario YAML files")->required()->check(CLI::ExistingFile);
  run->add_option("--controller,-c", controllers, "edlismc, dlismc, pid, dlpid or all (repeatable, or comma separated)")
      ->delimiter(',')
      ->capture_default_str();
  run->add_option("--out,-o", out, "Output directory")->capture_default_str();

  std::vector<std::string> validate_files;
  CLI::App* val = app.add_subcommand("validate", "Check scenario files (exit 0 when all are valid)");
  val->add_option("scenarios", validate_files, "Scenario YAML files")->required()->check(CLI::ExistingFile);

  CLI11_PARSE(app, argc, argv);

  try {
    if (*run) return runCommand(run_files, controllers, out);
    std::vector<Scenario> scenarios;
    const bool ok = loadAll(validate_files, scenarios);
    for (const Scenario& sc : scenarios)
      std::printf("%s: ok (name '%s', %g s, T = %g s, %d samples)\n", sc.file.c_str(),
                  sc.name.c_str(), sc.duration, sc.control_period, sc.samples);
    return ok ? 0 : 2;
  } catch (const std::exception& e) {
    std::cerr << "uuvsim: " << e.what() << '\n';
    return 3;
  }
}
