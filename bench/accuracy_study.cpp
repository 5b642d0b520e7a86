/// \file
/// Accuracy study of the plant integrators (docs/performance.md, "Accuracy study"): DLISMC
/// (time-triggered, so a run is not chaotic) over each paper scenario, the largest error of
/// position, angle and velocity at every sample against a CVODE Adams run at rtol 1e-12,
/// atol 1e-14, and the CPU time of the run (this thread's CPU clock: the machine is shared,
/// wall time counts other processes too; best of --repeat runs), for every integrator, table
/// and tolerance tried. Writes CSV to stdout:
///   accuracy_study SCENARIO_DIR [--repeat N] > bench/accuracy_study.csv
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>
#include <utility>
#include <vector>

#include "config/scenario.hpp"
#include "output/run_files.hpp"
#include "run/run.hpp"
#include "run/sim_controller.hpp"

using namespace uuvtrack;
using namespace uuvtrack::sim;

namespace {

struct Errors {
  double position = 0, angle = 0, linear = 0, angular = 0;
};

double threadCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

Errors compare(const RunResult& a, const RunResult& ref) {
  Errors e;
  const std::size_t n = std::min(a.rows.size(), ref.rows.size());
  for (std::size_t k = 0; k < n; ++k) {
    const SampleRow &r = a.rows[k], &q = ref.rows[k];
    e.position = std::max(e.position, (r.eta - q.eta).head<3>().cwiseAbs().maxCoeff());
    e.angle = std::max(e.angle, (r.eta - q.eta).tail<3>().cwiseAbs().maxCoeff());
    e.linear = std::max(e.linear, (r.nu - q.nu).head<3>().cwiseAbs().maxCoeff());
    e.angular = std::max(e.angular, (r.nu - q.nu).tail<3>().cwiseAbs().maxCoeff());
  }
  if (!a.ok || a.rows.size() != ref.rows.size()) e.position = e.angle = 1e300;
  return e;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: accuracy_study SCENARIO_DIR [--repeat N]\n");
    return 2;
  }
  const std::string dir = argv[1];
  int repeat = 5;
  if (argc >= 4 && std::string(argv[2]) == "--repeat") repeat = std::max(1, std::atoi(argv[3]));
  std::vector<SolverOptions> settings;
  for (double rtol : {1e-6, 1e-7, 1e-8, 1e-9, 1e-10}) {
    SolverOptions o;
    o.method = SolverMethod::kAdams;
    o.rtol = rtol;
    o.atol = rtol / 10;
    settings.push_back(o);
  }
  for (const auto& t : kErkTableNames)
    for (double rtol : {1e-5, 3e-6, 1e-6, 1e-7, 1e-8, 1e-9}) {
      if (rtol == 3e-6 && t.value != ErkTable::kCashKarp645) continue;
      SolverOptions o;
      o.method = SolverMethod::kErk;
      o.table = t.value;
      o.rtol = rtol;
      o.atol = rtol / 10;
      settings.push_back(o);
    }
  // Cash-Karp between rtol 1e-5 and 1e-6, and with a tighter atol (the choice of the default).
  for (const auto& [rtol, atol] : {std::pair{5e-6, 5e-7}, std::pair{5e-6, 1e-7},
                                   std::pair{1e-5, 1e-7}, std::pair{3e-6, 1e-7}}) {
    SolverOptions o;
    o.method = SolverMethod::kErk;
    o.table = ErkTable::kCashKarp645;
    o.rtol = rtol;
    o.atol = atol;
    settings.push_back(o);
  }
  const char* only = std::getenv("ACCURACY_ONLY_TABLE");  // e.g. ARKODE_CASH_KARP_6_4_5
  if (only)
    settings.erase(std::remove_if(settings.begin(), settings.end(),
                                  [&](const SolverOptions& o) {
                                    return o.method == SolverMethod::kErk &&
                                           std::string(erkTableName(o.table)) != only;
                                  }),
                   settings.end());
  std::printf(
      "scenario,method,table,rtol,atol,steps,rhs_evals,cpu_ms,err_position_m,err_angle_rad,"
      "err_linear_mps,err_angular_radps\n");
  for (const char* name : {"scenario1", "scenario2"}) {
    Scenario sc = loadScenario(dir + "/" + name + ".yaml");
    Scenario tight = sc;
    tight.solver.method = SolverMethod::kAdams;
    tight.solver.rtol = 1e-12;
    tight.solver.atol = 1e-14;
    tight.solver.max_steps = 1000000;
    const RunResult ref = runScenario(tight, ControllerKind::kDlismc);
    for (const SolverOptions& o : settings) {
      sc.solver = o;
      double cpu = 1e300;
      RunResult run;
      for (int r = 0; r < repeat; ++r) {
        const double c0 = threadCpuSeconds();
        run = runScenario(sc, ControllerKind::kDlismc);
        cpu = std::min(cpu, threadCpuSeconds() - c0);
      }
      const Errors e = compare(run, ref);
      std::printf("%s,%s,%s,%g,%g,%ld,%ld,%.4f,%.3g,%.3g,%.3g,%.3g\n", name,
                  solverMethodName(o.method),
                  o.method == SolverMethod::kErk ? erkTableName(o.table) : "", o.rtol, o.atol,
                  run.solver.steps, run.solver.rhs_evals, 1e3 * cpu, e.position, e.angle, e.linear,
                  e.angular);
      std::fflush(stdout);
    }
  }
  return 0;
}
