// libFuzzer target: the scenario reader on arbitrary bytes. Every input must either parse
// into a scenario or fail with a ScenarioError of the form "FILE:LINE: key 'K': message";
// any other exception, a crash, a sanitizer report or a hang is a finding.
// Built and run by scripts/ci-gates.sh (clang++ -fsanitize=fuzzer,address,undefined).
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "config/scenario.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const uuvtrack::sim::Scenario sc = uuvtrack::sim::parseScenario(text, "fuzz.yaml");
    // A scenario that parses is usable: the values the simulator divides by are sane.
    if (!(sc.control_period > 0) || sc.samples < 1 || !(sc.thrust_limit > 0)) std::abort();
  } catch (const uuvtrack::sim::ScenarioError& e) {
    const std::string what = e.what();
    if (what.rfind("fuzz.yaml:", 0) != 0 || what.find(": key '") == std::string::npos) {
      std::fprintf(stderr, "badly formed message: %s\n", what.c_str());
      std::abort();
    }
  }
  return 0;
}
