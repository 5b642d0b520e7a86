// The uuvsim binary: exit codes, messages, and what it leaves on disk.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "uuvsim_runner.hpp"

namespace fs = std::filesystem;
using Catch::Matchers::Contains;
using uuvtrack_test::uuvsim;

namespace {

const std::string kGood =
    "name: small\n"
    "duration: 2\n"
    "control_period: 0.1\n"
    "trajectory: {type: setpoint, pose: [1, 0, 0, 0, 0, 0]}\n";

}  // namespace

TEST_CASE("uuvsim: a bad field fails with file, line and key and writes nothing", "[sim][cli]") {
  uuvtrack_test::TempFolder box("cli_bad");
  box.write("bad.yaml",
            "name: broken\n"
            "duration: 2\n"
            "control_period: -0.1\n"
            "trajectory: {type: setpoint, pose: [1, 0, 0, 0, 0, 0]}\n");
  std::string log;
  const int rc = uuvsim(box.dir, "run bad.yaml --out out", log);
  INFO(log);
  CHECK(rc != 0);
  CHECK_THAT(log, Contains("bad.yaml:3: key 'control_period': must be > 0"));
  CHECK_FALSE(fs::exists(box.dir / "out" / "broken"));
  CHECK_FALSE(fs::exists(box.dir / "out"));
  // One bad file among good ones: nothing runs at all.
  box.write("good.yaml", kGood);
  CHECK(uuvsim(box.dir, "run good.yaml bad.yaml --out out", log) != 0);
  CHECK_FALSE(fs::exists(box.dir / "out"));
  // validate reports the same and exits non-zero; a good file validates.
  CHECK(uuvsim(box.dir, "validate bad.yaml", log) != 0);
  CHECK_THAT(log, Contains("bad.yaml:3: key 'control_period'"));
  CHECK(uuvsim(box.dir, "validate good.yaml", log) == 0);
}

TEST_CASE("uuvsim: an unknown controller name is refused", "[sim][cli]") {
  // Malformed scenario files: tests/badinput/ (tests/sim/test_badinput.cpp).
  uuvtrack_test::TempFolder box("cli_ctrl");
  std::string log;
  box.write("good.yaml", kGood);
  CHECK(uuvsim(box.dir, "run good.yaml --controller lqr --out out", log) == 2);
  CHECK_THAT(log, Contains("unknown controller 'lqr'"));
  CHECK_FALSE(fs::exists(box.dir / "out"));
}

TEST_CASE("uuvsim: a missing file, a folder and a usage error are bad input (exit 2)",
          "[sim][cli]") {
  // docs/simulator.md: 2 for bad input. A missing file used to be CLI11's ExistingFile
  // check (exit 105); it is now the reader's "FILE:1: key '(document)': ..." message.
  uuvtrack_test::TempFolder box("cli_missing");
  box.write("good.yaml", kGood);
  fs::create_directories(box.dir / "folder.yaml");
  std::string log;
  for (const char* verb : {"run", "validate", "montecarlo"}) {
    INFO(verb);
    const std::string extra = std::string(verb) == "validate" ? "" : " --out out";
    CHECK(uuvsim(box.dir, std::string(verb) + " nope.yaml" + extra, log) == 2);
    CHECK_THAT(log, Contains("nope.yaml:1: key '(document)': cannot open the file"));
    CHECK(uuvsim(box.dir, std::string(verb) + " folder.yaml" + extra, log) == 2);
    CHECK_THAT(log, Contains("folder.yaml:1: key '(document)': cannot open the file"));
    CHECK_FALSE(fs::exists(box.dir / "out"));
  }
  // A missing file among good ones: nothing runs.
  CHECK(uuvsim(box.dir, "run good.yaml nope.yaml --out out", log) == 2);
  CHECK_THAT(log, Contains("nope.yaml:1: key '(document)': cannot open the file") &&
                      Contains("nothing was run"));
  CHECK_FALSE(fs::exists(box.dir / "out"));
  CHECK(uuvsim(box.dir, "merge nope.json --out merged.json", log) == 2);
  CHECK_THAT(log, Contains("nope.json: cannot open the file"));
  CHECK(uuvsim(box.dir, "merge folder.yaml --out merged.json", log) == 2);
  CHECK_THAT(log, Contains("folder.yaml: cannot open the file"));
  CHECK_FALSE(fs::exists(box.dir / "merged.json"));
  // Command-line usage errors: CLI11's message, exit 2; --help still exits 0.
  CHECK(uuvsim(box.dir, "run", log) == 2);
  CHECK_THAT(log, Contains("scenarios is required"));
  CHECK(uuvsim(box.dir, "run good.yaml --no-such-option", log) == 2);
  CHECK(uuvsim(box.dir, "frobnicate", log) == 2);
  CHECK(uuvsim(box.dir, "montecarlo good.yaml --runs many", log) == 2);
  CHECK_FALSE(fs::exists(box.dir / "out"));
  CHECK(uuvsim(box.dir, "--help", log) == 0);
  CHECK_THAT(log, Contains("montecarlo"));
}

TEST_CASE("uuvsim: a run writes summary and CSV atomically", "[sim][cli]") {
  uuvtrack_test::TempFolder box("cli_good");
  box.write("good.yaml", kGood);
  std::string log;
  REQUIRE(uuvsim(box.dir, "run good.yaml --controller pid,edlismc --out out", log) == 0);
  INFO(log);
  CHECK_THAT(log, Contains("edlismc") && Contains("pid") && Contains("Triggers"));
  for (const char* c : {"pid", "edlismc"}) {
    const fs::path d = box.dir / "out" / "small" / c;
    CHECK(fs::exists(d / "timeseries.csv"));
    std::ifstream js(d / "summary.json");
    const nlohmann::json j = nlohmann::json::parse(js);
    CHECK(j["status"] == "ok");
    CHECK(j["samples"] == 20);
    CHECK(j["controller"] == c);
    CHECK(j["scenario"] == "small");
    for (const char* k : {"duration_s", "control_period_s", "triggers", "trigger_interval_s",
                          "errors", "saturated_fraction", "solver"})
      CHECK(j.contains(k));
  }
  CHECK_FALSE(fs::exists(box.dir / "out" / "small" / "dlpid"));
  // A rerun replaces the result; no temporary folders remain.
  REQUIRE(uuvsim(box.dir, "run good.yaml -c pid --out out", log) == 0);
  int entries = 0;
  for (const auto& e : fs::directory_iterator(box.dir / "out" / "small")) {
    ++entries;
    CHECK(e.path().filename().string().rfind('.', 0) != 0);
  }
  CHECK(entries == 2);
}

TEST_CASE("uuvsim: run prints a claims verdict and summary.json agrees with the errors",
          "[sim][cli]") {
  uuvtrack_test::TempFolder box("cli_claims");
  // One claim no run can miss, one no moving run can meet: both verdicts appear.
  box.write("claims.yaml", kGood +
                               "claims: {position_m: 100, angle_rad: 0.5, "
                               "linear_velocity_mps: 1.0e-12, angular_velocity_radps: 0.5}\n");
  std::string log;
  // A missed claim is a verdict, not a failure: exit 0.
  REQUIRE(uuvsim(box.dir, "run claims.yaml -c pid,edlismc --out out", log) == 0);
  INFO(log);
  CHECK_THAT(log,
             Contains("Claims of claims.yaml") && Contains("MISSED") && Contains("claims missed"));
  for (const char* c : {"pid", "edlismc"}) {
    std::ifstream js(box.dir / "out" / "small" / c / "summary.json");
    REQUIRE(js);
    const nlohmann::json j = nlohmann::json::parse(js);
    REQUIRE(j.contains("claims_met"));
    bool all = j["status"] == "ok";
    for (const auto& [key, claim] : j["claims"].items()) {
      const nlohmann::json& e = j["errors"][key]["final_max"];
      const bool met = e.is_number() && e.get<double>() <= claim.get<double>();
      CHECK(j["claims_met"][key] == met);
      all = all && met;
    }
    CHECK(j["claims_met"].size() == j["claims"].size());
    CHECK(j["claims_met"]["position_m"] == true);
    CHECK(j["claims_met"]["linear_velocity_mps"] == false);
    CHECK(j["claims_all_met"] == all);
  }
  // A file without claims gets no verdict.
  box.write("good.yaml", kGood);
  REQUIRE(uuvsim(box.dir, "run good.yaml -c pid --out plain", log) == 0);
  CHECK_THAT(log, Contains("Claims: none"));
  std::ifstream js(box.dir / "plain" / "small" / "pid" / "summary.json");
  const nlohmann::json j = nlohmann::json::parse(js);
  CHECK_FALSE(j.contains("claims_met"));
  CHECK_FALSE(j.contains("claims_all_met"));
}

TEST_CASE("uuvsim: a numerical failure keeps the CSV, marks the summary and exits non-zero",
          "[sim][cli]") {
  uuvtrack_test::TempFolder box("cli_fail");
  box.write("fail.yaml", kGood + "solver: {max_steps: 3}\n");  // CVODE: too much work
  std::string log;
  const int rc = uuvsim(box.dir, "run fail.yaml -c dlismc --out out", log);
  INFO(log);
  CHECK(rc != 0);
  CHECK_THAT(log, Contains("CV_TOO_MUCH_WORK") && Contains("t = 0"));
  const fs::path d = box.dir / "out" / "small" / "dlismc";
  std::ifstream js(d / "summary.json");
  REQUIRE(js);
  const nlohmann::json j = nlohmann::json::parse(js);
  CHECK(j["status"] == "failed");
  CHECK(j["failure"]["time_s"] == 0.0);
  CHECK_THAT(j["failure"]["message"].get<std::string>(), Contains("CV_TOO_MUCH_WORK"));
  std::ifstream csv(d / "timeseries.csv");
  int lines = 0;
  for (std::string l; std::getline(csv, l);) ++lines;
  CHECK(lines == 2);  // header + the sample at t = 0
}

TEST_CASE("uuvsim: a run killed at any moment leaves no complete-looking output",
          "[sim][cli][output]") {
  // 50 000 samples (about 1 s of simulation, then a 37 MB CSV), killed with SIGKILL at
  // several moments, during the simulation and during the writing. Invariant:
  // out/long/pid is absent, or it is complete (the summary parses, the CSV has every row).
  uuvtrack_test::TempFolder box("cli_kill");
  box.write("long.yaml",
            "name: long\nduration: 500\ncontrol_period: 0.01\n"
            "trajectory: {type: setpoint, pose: [1, 0, 0, 0, 0, 0]}\n");
  int absent = 0, complete = 0;
  for (const char* delay : {"0.1", "0.3", "0.5", "0.7", "0.9", "1.1", "1.3", "1.6", "2.0", ""}) {
    fs::remove_all(box.dir / "out");
    std::string log;
    if (*delay)
      uuvsim(box.dir,
             std::string("run long.yaml -c pid --out out & p=$!; sleep ") + delay +
                 "; kill -9 $p 2>/dev/null; wait $p",
             log);
    else
      uuvsim(box.dir, "run long.yaml -c pid --out out", log);  // not killed: must be complete
    const fs::path d = box.dir / "out" / "long" / "pid";
    INFO("killed after " << delay << " s");
    if (!fs::exists(d)) {
      CHECK(*delay);
      ++absent;
      continue;
    }
    std::ifstream js(d / "summary.json");
    REQUIRE(js);
    const nlohmann::json j = nlohmann::json::parse(js);
    CHECK(j["samples"] == 50000);
    std::ifstream csv(d / "timeseries.csv");
    int lines = 0;
    for (std::string l; std::getline(csv, l);) ++lines;
    CHECK(lines == 50001);
    ++complete;
  }
  INFO(absent << " kills before the rename, " << complete << " complete");
  CHECK(absent >= 1);    // the 0.1 s kill lands in the simulation
  CHECK(complete >= 1);  // the run that is not killed
}
