// Closed loop: both paper scenarios with all four controllers, the paper's claims, the
// logged trigger flags, and convergence of the plant integration.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "output/run_files.hpp"
#include "run/run.hpp"
#include "run/sim_controller.hpp"
#include "uuvtrack/control/controller.hpp"

using namespace uuvtrack;
using namespace uuvtrack::sim;
namespace fs = std::filesystem;

namespace {

const std::string kDir = std::string(UUVTRACK_SOURCE_DIR) + "/scenarios/";

/// Upper bounds on final_max (largest single-axis error over the last 20 s) and on the
/// EDLISMC trigger ratio (all six channels, against 6 x 1000 time-triggered updates).
struct Thresholds {
  const char* scenario;
  Claims final_max;  ///< position [m], angle [rad], linear [m/s], angular velocity [rad/s]
  double trigger_ratio;
};

// THE PAPER'S CLAIMS (Sec. 5.2.1-5.2.2): the `claims:` block of each scenario file (one
// place, also used by uuvsim montecarlo). The trigger target is the repository's promise for
// EDLISMC on the paper scenarios, docs/equations.md C-8: at most 20 % of the time-triggered
// updates (the paper's own EDLISMC sends 39.8 % in scenario 1, Table 3).
constexpr double kTriggerTarget = 0.20;

Thresholds paperClaims(const char* scenario) {
  const Scenario sc = loadScenario(kDir + scenario + ".yaml");
  REQUIRE(sc.has_claims);
  return Thresholds{scenario, sc.claims, kTriggerTarget};
}

const RunResult& cachedRun(const std::string& scenario, ControllerKind kind) {
  static std::map<std::pair<std::string, int>, RunResult> cache;
  const auto key = std::make_pair(scenario, static_cast<int>(kind));
  auto it = cache.find(key);
  if (it == cache.end())
    it = cache.emplace(key, runScenario(loadScenario(kDir + scenario + ".yaml"), kind)).first;
  return it->second;
}

double triggerRatio(const RunResult& r) {
  int total = 0;
  for (int n : r.triggers) total += n;
  return total / (6.0 * static_cast<double>(r.rows.size()));
}

void checkAgainst(const RunResult& r, const Thresholds& t) {
  CHECK(r.ok);
  for (const ErrorFigure f : kAllErrorFigures) {
    INFO(r.scenario << " " << r.controller << ": final_max " << errorFigureName(f).key << " "
                    << r.errors[f].final_max << ", bound " << t.final_max[f]);
    CHECK(r.errors[f].final_max <= t.final_max[f]);
  }
  CHECK(withinClaims(r.errors, t.final_max));
  INFO(r.scenario << " " << r.controller << ": trigger ratio " << triggerRatio(r));
  CHECK(triggerRatio(r) <= t.trigger_ratio);
}

std::vector<std::vector<std::string>> readCsv(const fs::path& file,
                                              std::vector<std::string>& header) {
  std::ifstream in(file);
  std::string line;
  std::vector<std::vector<std::string>> rows;
  auto split = [](const std::string& l) {
    std::vector<std::string> out;
    std::stringstream ss(l);
    std::string cell;
    while (std::getline(ss, cell, ',')) out.push_back(cell);
    return out;
  };
  if (std::getline(in, line)) header = split(line);
  while (std::getline(in, line)) rows.push_back(split(line));
  return rows;
}

}  // namespace

TEST_CASE("closed loop: EDLISMC meets the paper's claims", "[sim][closed_loop][paper]") {
  for (const char* s : {"scenario1", "scenario2"})
    checkAgainst(cachedRun(s, ControllerKind::kEdlismc), paperClaims(s));
}

TEST_CASE("closed loop: the baselines meet the paper's claims too (fair comparison)",
          "[sim][closed_loop][paper]") {
  // Sec. 5.2 says every method converges to these levels; the paper gives no baseline
  // gains: they come from scripts/tune_baselines.py. Every sample transmitted.
  for (const char* s : {"scenario1", "scenario2"})
    for (const ControllerKind kind :
         {ControllerKind::kDlismc, ControllerKind::kPid, ControllerKind::kDlpid}) {
      Thresholds t = paperClaims(s);
      t.trigger_ratio = 1.0;
      checkAgainst(cachedRun(s, kind), t);
    }
}

TEST_CASE("closed loop: every controller sends within the thrust limit, errors as logged",
          "[sim][closed_loop]") {
  // Both paper scenarios, every controller. The sent thrust stays within the actuators'
  // limit (Sec. 5.1: 200 N, N m): the controllers saturate what they send. The summary's
  // position figure (what the claims are checked on) is the largest single-axis error of the
  // logged rows over the final 20 s, recomputed here from eta and eta_d.
  for (const char* s : {"scenario1", "scenario2"}) {
    const Scenario sc = loadScenario(kDir + s + ".yaml");
    for (const ControllerKind k : kAllControllers) {
      const RunResult& r = cachedRun(s, k);
      INFO(s << " " << controllerKindName(k));
      REQUIRE(r.ok);
      REQUIRE(r.rows.size() == static_cast<std::size_t>(sc.samples));
      double largest_sent = 0;
      for (const SampleRow& row : r.rows)
        largest_sent = std::max(largest_sent, row.tau_sent.cwiseAbs().maxCoeff());
      INFO("largest |tau_sent| " << largest_sent << ", limit " << sc.thrust_limit);
      CHECK(largest_sent <= sc.thrust_limit * (1 + 1e-12));
      const double final_start = sc.duration - kFinalWindow - 1e-9 * sc.duration;
      double final_window = 0;
      for (const SampleRow& row : r.rows)
        if (row.t >= final_start)
          final_window =
              std::max(final_window, (row.eta - row.eta_d).head<3>().cwiseAbs().maxCoeff());
      CHECK(r.errors[ErrorFigure::kPosition].final_max == Approx(final_window).epsilon(1e-12));
      CHECK(final_window <= sc.claims[ErrorFigure::kPosition]);
    }
  }
}

TEST_CASE("closed loop: time-triggered controllers transmit every sample", "[sim][closed_loop]") {
  for (const char* s : {"scenario1", "scenario2"}) {
    for (ControllerKind k :
         {ControllerKind::kDlismc, ControllerKind::kPid, ControllerKind::kDlpid}) {
      const RunResult& r = cachedRun(s, k);
      REQUIRE(r.rows.size() == 1000u);
      for (int n : r.triggers) CHECK(n == 1000);
      for (const IntervalFigure& f : r.trigger_interval) {
        CHECK(f.min == Approx(0.1).epsilon(1e-9));
        CHECK(f.max == Approx(0.1).epsilon(1e-9));
      }
    }
    const RunResult& e = cachedRun(s, ControllerKind::kEdlismc);
    for (int n : e.triggers) {
      CHECK(n >= 1);    // the first sample always transmits
      CHECK(n < 1000);  // and the gate holds some samples
    }
  }
}

TEST_CASE("closed loop: summary trigger counts equal the flags in the CSV",
          "[sim][closed_loop][output]") {
  const fs::path root = fs::temp_directory_path() / ("uuvsim_csv_" + std::to_string(::getpid()));
  fs::remove_all(root);
  const Scenario sc = loadScenario(kDir + "scenario1.yaml");
  for (ControllerKind k : {ControllerKind::kEdlismc, ControllerKind::kPid}) {
    const RunResult& r = cachedRun("scenario1", k);
    const fs::path dir = writeRunAtomically(sc, r, root);
    CHECK(dir == root / "scenario1" / controllerKindName(k));
    std::vector<std::string> header;
    const auto rows = readCsv(dir / "timeseries.csv", header);
    REQUIRE(header.size() == 1u + 10u * 6u);
    CHECK(header.back() == "e_r[rad/s]");
    CHECK(header[0] == "t[s]");
    CHECK(header[1] == "x[m]");
    CHECK(header[7] == "x_d[m]");
    REQUIRE(rows.size() == 1000u);
    std::ifstream js(dir / "summary.json");
    const nlohmann::json j = nlohmann::json::parse(js);
    CHECK(j["status"] == "ok");
    CHECK(j["samples"] == 1000);
    const char* ch[6] = {"u", "v", "w", "p", "q", "r"};
    for (int i = 0; i < 6; ++i) {
      const std::string col = std::string("trig_") + ch[i];
      const auto pos = std::find(header.begin(), header.end(), col) - header.begin();
      REQUIRE(pos < static_cast<long>(header.size()));
      int flags = 0;
      for (const auto& row : rows) flags += row.at(static_cast<std::size_t>(pos)) == "1";
      INFO(controllerKindName(k) << " channel " << ch[i]);
      CHECK(j["triggers"][ch[i]].get<int>() == flags);
      CHECK(flags == r.triggers[static_cast<std::size_t>(i)]);
    }
    // No temporary folder is left next to the result.
    for (const auto& e : fs::directory_iterator(root / "scenario1"))
      CHECK(e.path().filename().string().rfind('.', 0) != 0);
  }
  fs::remove_all(root);
}

TEST_CASE("plant: replayed thrust converges to 100 times tighter tolerances",
          "[sim][plant][convergence]") {
  // Open loop: the sent thrust of the EDLISMC scenario-1 run replayed through the plant at
  // the scenario's tolerances and at tolerances 100 times tighter. Bound: 1e-6 on every
  // state at every sample (m, rad, m/s, rad/s) over the 100 s.
  const Scenario sc = loadScenario(kDir + "scenario1.yaml");
  const RunResult& run = cachedRun("scenario1", ControllerKind::kEdlismc);
  SolverOptions tight = sc.solver;
  tight.rtol /= 100;
  tight.atol /= 100;
  CvodePlant pa(sc.plant, sc.disturbance, sc.solver, sc.cos_theta_min, sc.thrust_limit);
  CvodePlant pb(sc.plant, sc.disturbance, tight, sc.cos_theta_min, sc.thrust_limit);
  Vec12 xa, xb;
  xa << sc.eta0, sc.nu0;
  xb = xa;
  double worst = 0;
  for (std::size_t k = 0; k < run.rows.size(); ++k) {
    const double t0 = 0.1 * static_cast<double>(k), t1 = 0.1 * static_cast<double>(k + 1);
    REQUIRE(pa.advance(t0, t1, run.rows[k].tau_sent, xa).ok);
    REQUIRE(pb.advance(t0, t1, run.rows[k].tau_sent, xb).ok);
    worst = std::max(worst, (xa - xb).cwiseAbs().maxCoeff());
  }
  INFO("largest state difference " << worst << ", steps " << pa.stats().steps << " vs "
                                   << pb.stats().steps);
  CHECK(worst < 1e-6);
  CHECK(pb.stats().steps > pa.stats().steps);
  // The replay reproduces the closed-loop run itself (same plant, same inputs).
  CHECK((xa - run.final_state).cwiseAbs().maxCoeff() < 1e-12);
}

TEST_CASE("closed loop: the default tolerances agree with 100 times tighter ones",
          "[sim][closed_loop][convergence]") {
  // Smooth closed loops: final state within 1e-5 (m, rad, m/s, rad/s) and error figures
  // within 1e-5 absolute. Sensitive closed loops are compared statistically (rms errors and
  // trigger ratio within 10 %): the event-triggered controller (a trigger decision flips
  // with a 1e-9 change of the state), and any run whose sent thrust still reaches the limit
  // in the final 20 s (a channel swinging between the limits turns a difference of the
  // integrator's size into a different switching sequence).
  for (const std::string name : {"scenario1", "scenario2"}) {
    Scenario sc = loadScenario(kDir + name + ".yaml");
    Scenario tight = sc;
    tight.solver.rtol = sc.solver.rtol / 100;
    tight.solver.atol = sc.solver.atol / 100;
    for (ControllerKind k : kAllControllers) {
      const RunResult a = runScenario(sc, k);
      const RunResult b = runScenario(tight, k);
      REQUIRE(a.ok);
      REQUIRE(b.ok);
      const double dx = (a.final_state - b.final_state).cwiseAbs().maxCoeff();
      INFO(name << " " << controllerKindName(k) << ": |final state difference| " << dx
                << ", position rms " << a.errors[ErrorFigure::kPosition].rms << " vs "
                << b.errors[ErrorFigure::kPosition].rms << ", steps " << a.solver.steps << " vs "
                << b.solver.steps);
      CHECK(b.solver.steps > a.solver.steps);
      bool at_limit_late = false;
      for (const SampleRow& row : a.rows)
        if (row.t >= sc.duration - kFinalWindow &&
            row.tau_sent.cwiseAbs().maxCoeff() >= sc.thrust_limit * (1 - 1e-12))
          at_limit_late = true;
      const bool sensitive = k == ControllerKind::kEdlismc || at_limit_late;
      INFO("sensitive " << sensitive << " (at the thrust limit in the final window "
                        << at_limit_late << ")");
      if (sensitive) {
        for (const ErrorFigure f : kAllErrorFigures)
          CHECK(a.errors[f].rms == Approx(b.errors[f].rms).epsilon(0.10));
        CHECK(triggerRatio(a) == Approx(triggerRatio(b)).epsilon(0.10));
      } else {
        CHECK(dx < 1e-5);
        for (const ErrorFigure f : kAllErrorFigures) {
          CHECK(a.errors[f].rms == Approx(b.errors[f].rms).margin(1e-5));
          CHECK(a.errors[f].final_max == Approx(b.errors[f].final_max).margin(1e-5));
        }
      }
    }
  }
}
