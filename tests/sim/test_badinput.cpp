// The bad-input table: every file in tests/badinput/ is a malformed scenario, and
// tests/badinput/cases.tsv gives the line and key its error must name. Each one is checked
// twice: through parseScenario (the library entry point) and through `uuvsim run` (exit 2,
// the message on stderr, nothing written).
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "config/scenario.hpp"
#include "uuvsim_runner.hpp"

namespace fs = std::filesystem;
using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;
using uuvtrack_test::slurp;

namespace {

const fs::path kBadDir = fs::path(UUVTRACK_SOURCE_DIR) / "tests" / "badinput";

struct Row {
  std::string file, key, fragment;
  int line = 0;
};

std::vector<Row> readTable() {
  std::ifstream in(kBadDir / "cases.tsv");
  std::vector<Row> rows;
  for (std::string l; std::getline(in, l);) {
    if (l.empty() || l[0] == '#') continue;
    std::stringstream ss(l);
    Row r;
    std::string line;
    std::getline(ss, r.file, '\t');
    std::getline(ss, line, '\t');
    std::getline(ss, r.key, '\t');
    std::getline(ss, r.fragment);
    r.line = std::stoi(line);
    rows.push_back(r);
  }
  return rows;
}

}  // namespace

TEST_CASE("bad input: the table covers every file in tests/badinput", "[sim][badinput]") {
  const std::vector<Row> rows = readTable();
  CHECK(rows.size() >= 20u);
  std::set<std::string> listed, present;
  for (const Row& r : rows) CHECK(listed.insert(r.file).second);  // no row twice
  for (const auto& e : fs::directory_iterator(kBadDir))
    if (e.path().extension() == ".yaml") present.insert(e.path().filename().string());
  CHECK(listed == present);
}

TEST_CASE("bad input: parseScenario names the file, the line and the key", "[sim][badinput]") {
  for (const Row& r : readTable()) {
    const std::string prefix = r.file + ":" + std::to_string(r.line) + ": key '" + r.key + "': ";
    std::string what = "(no error)";
    try {
      uuvtrack::sim::parseScenario(slurp(kBadDir / r.file), r.file);
    } catch (const uuvtrack::sim::ScenarioError& e) {
      what = e.what();
    }
    INFO(r.file << " -> " << what);
    CHECK_THAT(what, StartsWith(prefix) && Contains(r.fragment));
  }
}

TEST_CASE("bad input: uuvsim run exits 2 with the message and writes nothing",
          "[sim][badinput][cli]") {
  const uuvtrack_test::TempFolder box("badinput");
  for (const Row& r : readTable()) {
    const fs::path out = box.dir / "out";
    const fs::path log = box.dir / "log.txt";
    fs::remove_all(out);  // each row on its own: one that wrongly writes must not hide others
    // Run from tests/badinput with a relative name, so the message starts with it.
    const uuvtrack_test::UuvsimResult res = uuvtrack_test::callUuvsim(
        kBadDir, "run '" + r.file + "' --out '" + out.string() + "'", log);
    const int rc = res.code;
    const std::string& text = res.output;
    INFO(r.file << " -> rc " << rc << ": " << text);
    CHECK(rc == 2);
    CHECK_THAT(text, Contains(r.file + ":" + std::to_string(r.line) + ": key '" + r.key + "': ") &&
                         Contains(r.fragment) && Contains("nothing was run"));
    CHECK_FALSE(fs::exists(out));
  }
}
