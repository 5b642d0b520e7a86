// Numerical faults through the simulator: non-finite measurements (the controller holds its
// last valid command), attitudes near theta = +-90 deg (reported, or the run stops at the
// guard), CVODE failures (time and flag named, partial CSV kept, summary failed), and output
// that is written atomically even when the writer fails.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include "output/run_files.hpp"
#include "run/run.hpp"
#include "run/sim_controller.hpp"
#include "uuvtrack/control/controller.hpp"

using namespace uuvtrack;
using namespace uuvtrack::sim;
namespace fs = std::filesystem;
using Catch::Matchers::Contains;

namespace {

const std::string kStation =
    "name: faults\n"
    "duration: 5\n"
    "control_period: 0.1\n"
    "disturbance: {amplitude: [10, 9, 3, 4, 2, 6], omega: [0.6, 0.5, 0.4, 0.45, 0.3, 0.1]}\n"
    "trajectory: {type: setpoint, pose: [1, -1, 2, 0, 0, 0.5]}\n";

/// Index of the sample at time t (T = 0.1 s).
std::size_t at(double t) { return static_cast<std::size_t>(std::lround(t / 0.1)); }

}  // namespace

TEST_CASE("faults: a non-finite measurement is rejected and the last command held",
          "[sim][faults]") {
  const Scenario sc = parseScenario(kStation, "faults.yaml");
  for (ControllerKind kind : kAllControllers) {
    for (const double bad :
         {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
      RunOptions opt;
      // The sensor fails for four samples, t = 1.0 .. 1.3 s: one channel of eta, or of nu.
      opt.measure = [bad](double t, Vec6& eta, Vec6& nu) {
        if (t > 0.95 && t < 1.35) {
          if (t < 1.15)
            eta(2) = bad;
          else
            nu(5) = bad;
        }
      };
      const RunResult r = runScenario(sc, kind, opt);
      INFO(controllerKindName(kind) << " with " << bad << ": " << r.failure_message);
      REQUIRE(r.ok);  // the plant's state stays finite: the run goes on
      REQUIRE(r.rows.size() == 50u);
      CHECK(r.rejected_samples == 4u);
      CHECK(r.first_rejected_time == Approx(1.0).margin(1e-12));
      REQUIRE(r.warnings.size() == 1u);
      CHECK_THAT(r.warnings[0], Contains("non-finite measurement at t = 1.0"));
      const Vec6 held = r.rows[at(0.9)].tau_sent;
      CHECK(held.allFinite());
      CHECK(held.cwiseAbs().maxCoeff() > 0);
      for (double t : {1.0, 1.1, 1.2, 1.3}) {
        const SampleRow& row = r.rows[at(t)];
        CHECK((row.tau_sent - held).cwiseAbs().maxCoeff() == 0.0);  // exactly the last command
        for (bool b : row.triggered) CHECK_FALSE(b);
      }
      // Control resumes at t = 1.4 s (new thrust, finite).
      CHECK(r.rows[at(1.4)].tau_sent.allFinite());
      CHECK((r.rows[at(1.4)].tau_computed - held).cwiseAbs().maxCoeff() > 0);
      for (const SampleRow& row : r.rows) CHECK(row.tau_sent.allFinite());
      const auto j = summaryJson(sc, r);
      CHECK(j["controller_rejected_samples"] == 4);
      CHECK(j["first_rejected_time_s"].get<double>() == Approx(1.0));
      CHECK(j["status"] == "ok");
    }
  }
}

TEST_CASE("faults: an attitude near theta = +-90 deg is reported", "[sim][faults]") {
  // Station keeping at theta = 83 deg (|cos theta| = 0.12): allowed, but reported.
  const std::string text =
      "name: pitch\nduration: 3\ncontrol_period: 0.1\n"
      "initial_state: {eta: [0, 0, 0, 0, 1.45, 0]}\n"
      "trajectory: {type: setpoint, pose: [0, 0, 0, 0, 1.45, 0]}\n"
      // A PID that holds the pitch within 5 % of cos theta (gains pinned here, so the test
      // does not move with the library's defaults).
      "controllers: {pid: {kp: [1500, 1500, 1500, 1000, 1000, 1000], "
      "ki: [300, 300, 300, 600, 600, 600], kd: [800, 800, 800, 40, 40, 40]}}\n";
  const Scenario sc = parseScenario(text, "pitch.yaml");
  const RunResult r = runScenario(sc, ControllerKind::kPid);
  INFO(r.failure_message);
  CHECK(r.ok);
  CHECK(r.theta_warning_time == 0.0);
  CHECK(r.min_abs_cos_theta == Approx(std::cos(1.45)).epsilon(0.05));
  REQUIRE_FALSE(r.warnings.empty());
  CHECK_THAT(r.warnings[0], Contains("Euler-angle singularity") && Contains("t = 0.0"));
  const auto j = summaryJson(sc, r);
  CHECK(j["attitude"]["near_singularity"] == true);
  CHECK(j["attitude"]["first_near_singularity_time_s"] == 0.0);
  // The same run at theta = 0.5 rad reports nothing.
  const RunResult calm = runScenario(parseScenario(kStation, "faults.yaml"), ControllerKind::kPid);
  CHECK(calm.warnings.empty());
  CHECK(calm.theta_warning_time < 0);
  CHECK(summaryJson(sc, calm)["attitude"]["near_singularity"] == false);
}

TEST_CASE("faults: the controller's gimbal-lock guard stops the run", "[sim][faults]") {
  // cos_theta_min of the PID = 0.2 > |cos 1.45| = 0.12: the controller flags the attitude.
  const std::string text =
      "name: guard\nduration: 3\ncontrol_period: 0.1\n"
      "initial_state: {eta: [0, 0, 0, 0, 1.45, 0]}\n"
      "trajectory: {type: setpoint, pose: [0, 0, 0, 0, 0, 0]}\n"
      "controllers: {pid: {cos_theta_min: 0.2}}\n";
  const RunResult r = runScenario(parseScenario(text, "guard.yaml"), ControllerKind::kPid);
  CHECK_FALSE(r.ok);
  CHECK(r.failure_time == 0.0);
  CHECK_THAT(r.failure_message,
             Contains("gimbal-lock guard at t = 0.0") && Contains("theta = 1.45"));
  CHECK(r.rows.size() == 1u);
}

TEST_CASE("faults: a CVODE failure from absurd gains names the time and the flag",
          "[sim][faults]") {
  // PID gains of 1e9 with a 1e6 N limit: bang-bang thrust tumbles the vehicle within 0.5 s.
  const std::string text =
      "name: absurd\nduration: 5\ncontrol_period: 0.1\nthrust_limit: 1e6\n"
      "trajectory: {type: setpoint, pose: [1, 0, 0, 0, 0, 0]}\n"
      "controllers: {pid: {kp: 1e9, kd: 1e9}}\n";
  const Scenario sc = parseScenario(text, "absurd.yaml");
  const RunResult r = runScenario(sc, ControllerKind::kPid);
  INFO(r.failure_message);
  REQUIRE_FALSE(r.ok);
  CHECK(r.failure_time > 0.0);
  CHECK(r.failure_time < 1.0);
  CHECK_THAT(r.failure_message,
             Contains("(CV_") && Contains(" at t = ") && Contains("while integrating"));
  CHECK(r.rows.size() == at(r.failure_time) + 1);  // every sample up to the failing one
  const auto j = summaryJson(sc, r);
  CHECK(j["status"] == "failed");
  CHECK(j["failure"]["time_s"].get<double>() == r.failure_time);
}

TEST_CASE("faults: a writer that fails before the rename leaves the older result",
          "[sim][faults][output]") {
  const fs::path root = fs::temp_directory_path() / ("uuvsim_commit_" + std::to_string(::getpid()));
  fs::remove_all(root);
  const Scenario sc = parseScenario(kStation, "faults.yaml");
  const RunResult r = runScenario(sc, ControllerKind::kPid);
  const fs::path dir = writeRunAtomically(sc, r, root);
  REQUIRE(fs::exists(dir / "summary.json"));
  std::ifstream in(dir / "summary.json");
  std::stringstream before;
  before << in.rdbuf();

  RunResult other = r;
  other.errors[ErrorFigure::kPosition].rms = 123.0;
  bool reached = false;
  CHECK_THROWS_AS(writeRunAtomically(sc, other, root,
                                     [&](const fs::path& tmp) {
                                       reached = true;
                                       CHECK(fs::exists(tmp / "timeseries.csv"));
                                       CHECK(fs::exists(tmp / "summary.json"));
                                       throw std::runtime_error("injected: disk full");
                                     }),
                  std::runtime_error);
  CHECK(reached);
  std::ifstream again(dir / "summary.json");
  std::stringstream after;
  after << again.rdbuf();
  CHECK(after.str() == before.str());  // the older, complete result is untouched
  int entries = 0;
  for (const auto& e : fs::directory_iterator(root / "faults")) {
    ++entries;
    CHECK(e.path().filename() == "pid");  // no temporary folder left
  }
  CHECK(entries == 1);

  // writeFileAtomically: the target is the old or the new content, never a mix.
  const fs::path f = root / "x.json";
  writeFileAtomically(f, "old\n");
  CHECK_THROWS(writeFileAtomically(root / "missing" / "x.json", "new\n"));
  writeFileAtomically(f, "new\n");
  std::ifstream fx(f);
  std::string line;
  std::getline(fx, line);
  CHECK(line == "new");
  for (const auto& e : fs::directory_iterator(root))
    CHECK(e.path().filename().string().rfind('.', 0) != 0);
  fs::remove_all(root);
}

TEST_CASE("faults: the next write removes what a killed run left, not a live writer's",
          "[sim][faults][output]") {
  // A SIGKILL between the steps of writeRunAtomically leaves hidden .<controller>.tmp.<pid>
  // (and, between its two renames, .<controller>.old.<pid>) folders; writeFileAtomically
  // leaves .<file>.tmp.<pid>.<n>. The next write into that folder removes those of pids
  // that are not alive (pid 999999999 is above any pid_max) and keeps those of live
  // processes (the parent of this test): a concurrent run into the same folder.
  const fs::path root = fs::temp_directory_path() / ("uuvsim_stale_" + std::to_string(::getpid()));
  fs::remove_all(root);
  const Scenario sc = parseScenario(kStation, "faults.yaml");
  const RunResult r = runScenario(sc, ControllerKind::kPid);
  const fs::path dir = root / "faults";
  const std::string dead = "999999999", alive = std::to_string(::getppid());
  auto make = [&](const std::string& name) {
    fs::create_directories(dir / name);
    std::ofstream(dir / name / "summary.json") << "{\"partial\": tr";
  };
  make(".pid.tmp." + dead);      // this controller, killed while writing
  make(".dlpid.tmp." + dead);    // another controller of the same scenario
  make(".edlismc.old." + dead);  // killed between the renames: edlismc itself is missing
  make(".edlismc.tmp." + dead);
  make(".dlismc.tmp." + alive);  // a live writer: kept
  make(".notes.tmp.x12");        // not our pattern: kept
  make("dlismc");
  make(".dlismc.old." + dead);  // dlismc exists: the stale older copy goes
  writeRunAtomically(sc, r, root);
  std::set<std::string> left;
  for (const auto& e : fs::directory_iterator(dir)) left.insert(e.path().filename().string());
  CHECK(left == std::set<std::string>{"pid", "edlismc", "dlismc", ".dlismc.tmp." + alive,
                                      ".notes.tmp.x12"});
  // The older edlismc result was put back, as the failure path of writeRunAtomically does.
  CHECK(fs::exists(dir / "edlismc" / "summary.json"));

  const fs::path f = root / "mc.json";
  for (const std::string& name : {".mc.json.tmp." + dead + ".0", ".mc.json.tmp." + dead + ".7",
                                  ".mc.json.tmp." + alive + ".0", ".other.json.tmp." + dead + ".0"})
    std::ofstream(root / name) << "partial";
  writeFileAtomically(f, "{}\n");
  left.clear();
  for (const auto& e : fs::directory_iterator(root)) left.insert(e.path().filename().string());
  CHECK(left == std::set<std::string>{"faults", "mc.json", ".mc.json.tmp." + alive + ".0",
                                      ".other.json.tmp." + dead + ".0"});
  fs::remove_all(root);
}
