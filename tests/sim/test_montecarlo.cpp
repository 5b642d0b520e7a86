// Monte-Carlo: deterministic draws, exact merging of shards, and the summary's figures.
#include <catch2/catch.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "montecarlo.hpp"

using namespace uuvtrack;
using namespace uuvtrack::sim;
namespace fs = std::filesystem;
using Catch::Matchers::Contains;

namespace {

const std::string kScenario1 = std::string(UUVTRACK_SOURCE_DIR) + "/scenarios/scenario1.yaml";

int uuvsim(const fs::path& cwd, const std::string& args) {
  const std::string cmd =
      "cd '" + cwd.string() + "' && '" + UUVSIM_EXE + "' " + args + " > log.txt 2>&1";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

nlohmann::json load(const fs::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

/// The document without its "info" block (wall time, jobs, shard list).
nlohmann::json comparable(nlohmann::json j) {
  j.erase("info");
  return j;
}

}  // namespace

TEST_CASE("montecarlo: 1 shard and 4 merged shards give the same summary", "[sim][montecarlo]") {
  const fs::path box = fs::temp_directory_path() / ("uuvsim_mc_" + std::to_string(::getpid()));
  fs::remove_all(box);
  fs::create_directories(box);
  const std::string common = "montecarlo '" + kScenario1 + "' --runs 8 --duration 3 --seed 7 ";
  REQUIRE(uuvsim(box, common + "--jobs 2 --out full.json") == 0);
  REQUIRE(uuvsim(box, common + "--jobs 1 --out full_j1.json") == 0);
  for (int i = 1; i <= 4; ++i)
    REQUIRE(uuvsim(box, common + "--jobs 2 --shard " + std::to_string(i) + "/4 --out s" +
                            std::to_string(i) + ".json") == 0);
  REQUIRE(uuvsim(box, "merge s3.json s1.json s4.json s2.json --out merged.json") == 0);

  const nlohmann::json full = load(box / "full.json");
  const nlohmann::json merged = load(box / "merged.json");
  REQUIRE(full["records"].size() == 32u);  // 8 runs x 4 controllers
  CHECK(full["summary"]["complete"] == true);
  CHECK(comparable(merged) == comparable(full));
  CHECK(comparable(load(box / "full_j1.json")) == comparable(full));  // any thread count
  CHECK(merged["info"]["shards"].size() == 4u);

  // A shard holds its slice only: runs i with i % 4 == 1 for shard 2/4.
  const nlohmann::json s2 = load(box / "s2.json");
  CHECK(s2["summary"]["complete"] == false);
  CHECK(s2["summary"]["runs_covered"] == 2);
  for (const auto& r : s2["records"]) CHECK(r["run"].get<int>() % 4 == 1);

  // The same runs whatever the slicing: the record of run 5 is identical in shard 2 and full.
  auto find = [](const nlohmann::json& doc, int run, const char* ctrl) {
    for (const auto& r : doc["records"])
      if (r["run"] == run && r["controller"] == ctrl) return r;
    return nlohmann::json();
  };
  CHECK(find(s2, 5, "pid") == find(full, 5, "pid"));
  CHECK_FALSE(find(full, 5, "pid").is_null());

  // Overlapping shards and different configurations are refused.
  CHECK(uuvsim(box, "merge s1.json s1.json --out bad.json") == 2);
  REQUIRE(uuvsim(box, "montecarlo '" + kScenario1 +
                          "' --runs 8 --duration 3 --seed 8 --shard 2/4 --out other.json") == 0);
  CHECK(uuvsim(box, "merge s1.json other.json --out bad.json") == 2);
  CHECK_FALSE(fs::exists(box / "bad.json"));
  // An incomplete merge is written but exits 1.
  CHECK(uuvsim(box, "merge s1.json s2.json --out half.json") == 1);
  CHECK(load(box / "half.json")["summary"]["runs_covered"] == 4);

  // Another seed gives other draws.
  const nlohmann::json other = load(box / "other.json");
  CHECK(find(other, 5, "pid")["draws"] != find(full, 5, "pid")["draws"]);
  fs::remove_all(box);
}

TEST_CASE("montecarlo: the summary counts claims and takes percentiles of the records",
          "[sim][montecarlo]") {
  const fs::path box = fs::temp_directory_path() / ("uuvsim_mc2_" + std::to_string(::getpid()));
  fs::remove_all(box);
  fs::create_directories(box);
  REQUIRE(uuvsim(box, "montecarlo '" + kScenario1 +
                          "' --runs 6 --seed 3 --duration 2 -c pid,edlismc --out a.json") == 0);
  const nlohmann::json doc = load(box / "a.json");
  const nlohmann::json& claims = doc["config"]["claims"];
  REQUIRE(claims["position_m"] == 0.05);  // from scenario1.yaml's claims: block
  const char* figs[4] = {"position_m", "angle_rad", "linear_velocity_mps",
                         "angular_velocity_radps"};
  for (const char* ctrl : {"pid", "edlismc"}) {
    int success = 0;
    std::vector<double> pos;
    for (const auto& r : doc["records"]) {
      if (r["controller"] != ctrl) continue;
      bool met = r["ok"].get<bool>();
      for (const char* f : figs)
        met = met && r["final_max"][f].get<double>() <= claims[f].get<double>();
      CHECK(r["success"] == met);
      success += met;
      pos.push_back(r["final_max"]["position_m"].get<double>());
    }
    const auto& s = doc["summary"]["controllers"][ctrl];
    CHECK(s["runs"] == 6);
    CHECK(s["successes"] == success);
    CHECK(s["success_rate"].get<double>() == Approx(success / 6.0));
    std::sort(pos.begin(), pos.end());
    CHECK(s["final_max"]["position_m"]["max"].get<double>() == pos.back());
    CHECK(s["final_max"]["position_m"]["p50"].get<double>() == Approx((pos[2] + pos[3]) / 2));
  }
  CHECK_FALSE(doc["summary"]["controllers"].contains("dlpid"));
  fs::remove_all(box);
}

TEST_CASE("montecarlo: draws depend on (seed, run) only and stay in their ranges",
          "[sim][montecarlo]") {
  MonteCarloConfig c;
  c.seed = 42;
  const RunDraws a = drawRun(c, 17);
  const RunDraws b = drawRun(c, 17);
  CHECK(a.m0 == b.m0);
  CHECK((a.eta_offset - b.eta_offset).norm() == 0.0);
  c.runs = 5;  // the number of runs does not change a run's draws
  CHECK(drawRun(c, 17).d2 == a.d2);
  CHECK(drawRun(c, 18).m0 != a.m0);
  double lo = 2, hi = 0, dmin = 10, dmax = 0;
  for (int i = 0; i < 2000; ++i) {
    const RunDraws d = drawRun(c, i);
    for (double f : {d.m0, d.Ixx, d.Iyy, d.Izz, d.dt1, d.dt2, d.d1, d.d2}) {
      lo = std::min(lo, f);
      hi = std::max(hi, f);
    }
    dmin = std::min(dmin, d.disturbance);
    dmax = std::max(dmax, d.disturbance);
    CHECK(d.eta_offset.head<3>().cwiseAbs().maxCoeff() <= 0.5);
    CHECK(d.eta_offset.tail<3>().cwiseAbs().maxCoeff() <= 0.05);
  }
  CHECK(lo >= 0.8);
  CHECK(lo < 0.801);
  CHECK(hi <= 1.2);
  CHECK(hi > 1.199);
  CHECK(dmin >= 0.5);
  CHECK(dmin < 0.51);
  CHECK(dmax <= 2.0);
  CHECK(dmax > 1.95);
  // The Gaussian stream: mean 0, variance 1 (20000 draws: 4 sigma bounds).
  SplitMix64 g = runGenerator(1, 2, 3);
  double sum = 0, sq = 0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const double x = g.normal();
    sum += x;
    sq += x * x;
  }
  CHECK(std::abs(sum / n) < 4 / std::sqrt(n));
  CHECK(std::abs(sq / n - 1) < 4 * std::sqrt(2.0 / n));
  // The perturbation reaches the plant only, not the controllers' model.
  const Scenario base = loadScenario(kScenario1);
  const Scenario p = perturbedScenario(base, c, a);
  CHECK(p.plant.m0 == Approx(base.plant.m0 * a.m0));
  CHECK(p.plant.Ip == Approx(base.plant.Ip * a.Ixx));
  CHECK(p.disturbance.amplitude(0) == Approx(base.disturbance.amplitude(0) * a.disturbance));
  CHECK(p.controller(ControllerKind::kEdlismc).model.m0 == base.plant.m0);
}

TEST_CASE("montecarlo: percentiles interpolate between order statistics", "[sim][montecarlo]") {
  const std::vector<double> v{1, 2, 3, 4, 5};
  CHECK(percentile(v, 0) == 1);
  CHECK(percentile(v, 50) == 3);
  CHECK(percentile(v, 100) == 5);
  CHECK(percentile(v, 5) == Approx(1.2));
  CHECK(percentile(v, 95) == Approx(4.8));
  CHECK(percentile({7.0}, 95) == 7);
}

TEST_CASE("montecarlo: a record reads back from its JSON exactly", "[sim][montecarlo]") {
  const Scenario base = loadScenario(kScenario1);
  MonteCarloConfig c;
  c.runs = 3;
  c.duration = 1;
  c.controllers = {ControllerKind::kPid, ControllerKind::kEdlismc};
  const nlohmann::ordered_json doc = runMonteCarlo(base, c, Shard{}, 1, false);
  REQUIRE(doc["records"].size() == 6u);
  std::vector<MonteCarloRecord> records;
  for (const auto& j : doc["records"]) {
    const MonteCarloRecord r = j.get<MonteCarloRecord>();
    CHECK(nlohmann::ordered_json(r) == j);
    CHECK(nlohmann::ordered_json(r).dump() == j.dump());  // key order too
    records.push_back(r);
  }
  // The summary is a function of the records (what merge recomputes).
  CHECK(summarizeMonteCarlo(c.runs, {"pid", "edlismc"}, records) == doc["summary"]);
  // A failed run carries its failure; a NaN figure (written as null) reads back as NaN.
  MonteCarloRecord failed = records.front();
  failed.ok = false;
  failed.success = false;
  failed.failure_time = 0.5;
  failed.failure_message = "CVode failed";
  failed.final_max[ErrorFigure::kAngle] = std::nan("");
  const nlohmann::ordered_json j = failed;
  CHECK(j["failure"]["message"] == "CVode failed");
  CHECK_THAT(j.dump(), Contains("\"angle_rad\":null"));
  const MonteCarloRecord back = nlohmann::ordered_json::parse(j.dump()).get<MonteCarloRecord>();
  CHECK(back.failure_time == 0.5);
  CHECK(std::isnan(back.final_max[ErrorFigure::kAngle]));
  CHECK(back.final_max[ErrorFigure::kPosition] == failed.final_max[ErrorFigure::kPosition]);
  CHECK(back.draws.eta_offset == failed.draws.eta_offset);
}

TEST_CASE("montecarlo: runMonteCarlo refuses a bad configuration before running",
          "[sim][montecarlo]") {
  const Scenario base = loadScenario(kScenario1);  // T = 0.1 s
  auto refused = [&](const MonteCarloConfig& c, const std::string& fragment,
                     const Shard& shard = Shard{}) {
    INFO(fragment);
    CHECK_THROWS_WITH(validateMonteCarlo(base, c, shard), Contains(fragment));
    CHECK_THROWS_AS(runMonteCarlo(base, c, shard, 1, false), MonteCarloConfigError);
  };
  MonteCarloConfig c;
  c.runs = 2;
  c.duration = 1;
  CHECK_NOTHROW(validateMonteCarlo(base, c, Shard{}));
  CHECK_NOTHROW(validateMonteCarlo(base, c, Shard{2, 3}));
  MonteCarloConfig bad = c;
  bad.runs = 0;
  refused(bad, "runs (--runs) must be in [1, 1e8], got 0");
  bad = c;
  bad.controllers.clear();
  refused(bad, "none selected");
  bad.controllers = {ControllerKind::kPid, ControllerKind::kPid};
  refused(bad, "'pid' is listed twice");
  refused(c, "shard (--shard) must be I/N with 1 <= I <= N, got 3/2", Shard{3, 2});
  refused(c, "got 1/0", Shard{1, 0});
  bad = c;
  bad.duration = 2.05;
  refused(bad, "duration (--duration) 2.05 s is not a whole number of control periods (0.1 s)");
  bad.duration = 0.04;
  refused(bad, "not a whole number of control periods");
  bad.duration = -1;
  refused(bad, "duration (--duration) must be in [0, 1e6] s");
  bad.duration = std::nan("");
  refused(bad, "duration (--duration) must be in [0, 1e6] s");
  bad = c;
  bad.param_spread = 1;
  refused(bad, "param_spread (--param-spread) must be in [0, 1), got 1");
  bad = c;
  bad.disturbance_min = 0;
  refused(bad, "--disturbance-min");
  bad.disturbance_min = 2;
  bad.disturbance_max = 1;
  refused(bad, "0 < min <= max, got 2, 1");
  bad = c;
  bad.noise_nu[1] = -0.1;
  refused(bad, "noise_nu (--noise-nu) must be finite and >= 0, got -0.1");
  bad = c;
  bad.offset_eta[0] = std::numeric_limits<double>::infinity();
  refused(bad, "offset_eta (--offset-eta) must be finite and >= 0, got inf");

  // The command line: exit 2, the library's message, no output file.
  const fs::path box = fs::temp_directory_path() / ("uuvsim_mc3_" + std::to_string(::getpid()));
  fs::remove_all(box);
  fs::create_directories(box);
  for (const char* args : {"--duration 2.05", "--runs 0", "--shard 3/2", "--param-spread 1.5",
                           "--noise-eta 0.1,-1", "--disturbance-min 3"}) {
    INFO(args);
    CHECK(uuvsim(box, "montecarlo '" + kScenario1 + "' " + args + " --out mc.json") == 2);
    std::ifstream log(box / "log.txt");
    const std::string text((std::istreambuf_iterator<char>(log)), std::istreambuf_iterator<char>());
    CHECK_THAT(text, Contains("uuvsim montecarlo: ") && Contains("nothing was run"));
    CHECK_FALSE(fs::exists(box / "mc.json"));
  }
  fs::remove_all(box);
}

TEST_CASE("montecarlo: the summary records the integrator; fast ERK unless told otherwise",
          "[sim][montecarlo][erk]") {
  const Scenario base = loadScenario(kScenario1);
  MonteCarloConfig c;
  c.runs = 2;
  c.duration = 1;
  c.controllers = {ControllerKind::kDlismc};
  const nlohmann::ordered_json fast = runMonteCarlo(base, c, Shard{}, 1, false);
  const auto& s = fast["config"]["solver"];
  CHECK(s["integrator"] == "ARKODE ERKStep");
  CHECK(s["method"] == "erk");
  CHECK(s["table"] == erkTableName(fastSolverOptions().table));
  CHECK(s["rtol"] == fastSolverOptions().rtol);
  CHECK(s["atol"] == fastSolverOptions().atol);
  CHECK(perturbedScenario(base, c, drawRun(c, 0)).solver.method == SolverMethod::kErk);
  c.fast_solver = false;
  const nlohmann::ordered_json cv = runMonteCarlo(base, c, Shard{}, 1, false);
  CHECK(cv["config"]["solver"]["integrator"] == "CVODE");
  CHECK(cv["config"]["solver"]["method"] == "adams");
  CHECK(cv["config"]["solver"]["rtol"] == base.solver.rtol);
  CHECK(cv["config"]["solver"]["table"].is_null());
  CHECK(perturbedScenario(base, c, drawRun(c, 0)).solver.method == SolverMethod::kAdams);
  // The same runs with both integrators: the time-triggered controller's figures agree.
  const auto& a = fast["records"][0]["final_max"]["position_m"];
  const auto& b = cv["records"][0]["final_max"]["position_m"];
  CHECK(a.get<double>() == Approx(b.get<double>()).epsilon(1e-4));
}

TEST_CASE("montecarlo: the default trigger keeps EDLISMC near DLISMC at few updates",
          "[sim][montecarlo][robust]") {
  // Issue 14's target, on the first 100 runs of the README's set (seed 1): EDLISMC with the
  // default gains and trigger (confirmed rule, limit events) succeeds within 5 points of
  // DLISMC on the same gains (the target is 3 over 1000 runs, where the gap is 2.4 and 0.6;
  // these first 100 runs show 4 in scenario 1: sampling), with a median of about 11-12 % of the
  // updates. The paper's static rule without limit events, on the same gains, needs far more
  // updates and loses runs. Measured: S1 90 % vs 94 %, median 664; S2 89 % vs 88 %, median 702; the
  // paper's rule S1 85 % at 925 updates (docs/lab/tuning.md, "The robust search" and "The fourth
  // round").
  MonteCarloConfig c;
  c.runs = 100;
  c.seed = 1;
  c.controllers = {ControllerKind::kEdlismc, ControllerKind::kDlismc};
  for (const char* name : {"scenario1", "scenario2"}) {
    INFO(name);
    const Scenario base =
        loadScenario(std::string(UUVTRACK_SOURCE_DIR) + "/scenarios/" + name + ".yaml");
    const nlohmann::ordered_json doc = runMonteCarlo(base, c, Shard{}, 2, false);
    const auto& e = doc["summary"]["controllers"]["edlismc"];
    const auto& d = doc["summary"]["controllers"]["dlismc"];
    const double se = e["success_rate"].get<double>(), sd = d["success_rate"].get<double>();
    CHECK(se >= sd - 0.05);
    CHECK(se >= 0.85);
    const double median = e["triggers"]["p50"].get<double>();
    CHECK(median <= 0.13 * 6000);
    if (std::string(name) == "scenario1") {
      Scenario paper = base;
      auto& trig = paper.controllers[static_cast<std::size_t>(ControllerKind::kEdlismc)].trigger;
      trig.policy = TriggerPolicyParams<double>::paper();  // static, no limit events
      MonteCarloConfig ce = c;
      ce.controllers = {ControllerKind::kEdlismc};
      const nlohmann::ordered_json p = runMonteCarlo(paper, ce, Shard{}, 2, false);
      const auto& pe = p["summary"]["controllers"]["edlismc"];
      CHECK(pe["triggers"]["p50"].get<double>() >= 1.3 * median);
      CHECK(pe["success_rate"].get<double>() <= se - 0.02);
    }
  }
}
