// uuvsim: runs scenario files through the uuvtrack controllers and the CVODE plant.
//   uuvsim run SCENARIO... [--controller edlismc|dlismc|pid|dlpid|all] [--out DIR]
//              [--solver scenario|fast]
//   uuvsim validate SCENARIO...
//   uuvsim montecarlo SCENARIO [--shard I/N] [--out FILE] [--jobs J] [--resume] [--quiet]
//                     [OPTION...]
//                     (the options of MonteCarloConfig::describe: --runs, --seed, ...)
//   uuvsim merge FILE... --out FILE
//   uuvsim dump SCENARIO [--json]  (the effective configuration on stdout)
//   uuvsim params [--montecarlo]   (every scenario-file key, or montecarlo option, as a
//                                   Markdown table)
// Exit codes: 0 ok, 1 a run failed numerically (merge: runs missing), 2 bad input (files,
// options), 3 an I/O or other error.
#include <algorithm>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <iostream>
#include <limits>
#include <sstream>
#include <string>
#include <system_error>
#include <thread>
#include <type_traits>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>

#include "config/input_file.hpp"
#include "config/scenario.hpp"
#include "output/run_files.hpp"
#include "run/feasibility.hpp"
#include "run/run.hpp"
#include "run/sim_controller.hpp"
#include "studies/montecarlo.hpp"
#include "uuvtrack/control/controller.hpp"

namespace {

using uuvtrack::ControllerKind;
using uuvtrack::describeParams;
using uuvtrack::EnumTable;
using uuvtrack::NumberSpec;
using namespace uuvtrack::sim;

const char* const kChannels[6] = {"tau_u", "tau_v", "tau_w", "tau_p", "tau_q", "tau_r"};

/// loadScenario: a folder, a device or a file over the size limit is refused by the reader
/// (src/config/input_file.hpp).
Scenario readScenario(const std::string& file) { return loadScenario(file); }

/// Reads every file; prints each error. Returns false if any failed.
bool loadAll(const std::vector<std::string>& files, std::vector<Scenario>& out) {
  bool ok = true;
  for (const std::string& f : files) {
    try {
      out.push_back(readScenario(f));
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
  if (sc.has_thrusters) {
    // What goes on the bus: commands per thruster (the per-DoF counts of a thruster vehicle
    // only say where the sent force changed, docs/simulator.md).
    std::printf("Thruster commands sent (count, ratio to %d)\n", sc.samples);
    std::printf("%-12s", "controller");
    const int count = sc.thrusters.count;
    for (int i = 1; i <= count; ++i) std::printf(" %12s%d", "t", i);
    std::printf(" %13s\n", "all");
    for (const RunResult& r : runs) {
      std::printf("%-12s", r.controller.c_str());
      int total = 0;
      for (int i = 0; i < count; ++i) {
        const int n = r.thruster_commands[static_cast<std::size_t>(i)];
        std::printf(" %6d %5.1f%%", n, 100.0 * n / sc.samples);
        total += n;
      }
      std::printf(" %6d %5.1f%%\n", total, 100.0 * r.thrusterCommandFraction());
    }
  }
  std::printf("%s (count, ratio to %d)\n",
              sc.has_thrusters ? "Changes of the sent force per channel" : "Triggers per channel",
              sc.samples);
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
  std::printf("%-12s", "controller");
  for (const ErrorFigureName& n : kErrorFigureNames)
    std::printf(" %19s", (std::string(n.label) + "[" + n.unit + "]").c_str());
  std::printf(" %8s %9s  %s\n", "steps", "wall[ms]", "status");
  for (const RunResult& r : runs) {
    std::printf("%-12s", r.controller.c_str());
    for (const ErrorStats& f : r.errors.values) std::printf(" %9.4f /%8.4f", f.rms, f.final_max);
    std::printf(" %8ld %9.2f  %s\n", r.solver.steps, 1e3 * r.wall_s,
                r.ok ? "ok" : ("FAILED: " + r.failure_message).c_str());
  }
}

/// The verdict of the scenario's `claims:` block per controller: each error figure's
/// final_max (the last kFinalWindow seconds) against its claim. Printed only; the exit code
/// does not depend on it.
void printClaims(const Scenario& sc, const std::vector<RunResult>& runs) {
  if (!sc.has_claims) {
    std::printf("Claims: none (no claims: block in %s)\n", sc.file.c_str());
    return;
  }
  std::printf("Claims of %s (max |single axis| over the last %g s <= claim)\n", sc.file.c_str(),
              kFinalWindow);
  std::printf("%-12s", "claim");
  for (const ErrorFigure f : kAllErrorFigures) {
    const ErrorFigureName& n = errorFigureName(f);
    char head[64];
    std::snprintf(head, sizeof head, "%s <= %g", n.label, sc.claims[f]);
    std::printf(" %19s", head);
  }
  std::printf("  verdict\n");
  for (const RunResult& r : runs) {
    const PerErrorFigure<bool> met = claimsMet(r.errors, sc.claims);
    std::printf("%-12s", r.controller.c_str());
    for (const ErrorFigure f : kAllErrorFigures)
      std::printf(" %10.4g %-8s", r.errors[f].final_max, met[f] ? "met" : "MISSED");
    const bool all = r.ok && withinClaims(r.errors, sc.claims);
    std::printf("  %s\n", all ? "all claims met" : r.ok ? "claims missed" : "run failed");
  }
}

/// Names (or "all") to kinds, without repeats; false after printing an error.
bool parseControllers(const std::vector<std::string>& controllers,
                      std::vector<ControllerKind>& kinds) {
  for (const std::string& c : controllers) {
    std::vector<ControllerKind> add;
    if (c == "all") {
      add.assign(kAllControllers.begin(), kAllControllers.end());
    } else {
      ControllerKind k{};
      if (!uuvtrack::controllerKindFromName(c.c_str(), k)) {
        std::cerr << "uuvsim: unknown controller '" << c
                  << "' (edlismc, dlismc, pid, dlpid, all)\n";
        return false;
      }
      add.push_back(k);
    }
    for (ControllerKind k : add)
      if (std::find(kinds.begin(), kinds.end(), k) == kinds.end()) kinds.push_back(k);
  }
  return true;
}

/// --solver: "scenario" (the file's `solver:` section) or "fast" (fastSolverOptions()).
bool parseSolverChoice(const std::string& s, bool& fast) {
  if (s == "fast" || s == "scenario") {
    fast = s == "fast";
    return true;
  }
  std::cerr << "uuvsim: --solver '" << s << "' must be fast or scenario\n";
  return false;
}

/// One `warning:` line per reader warning (Scenario::warnings) and per channel where the
/// reference needs more force than there is (src/run/feasibility.hpp). A warning, not an
/// error: the exit code is unchanged.
void printFeasibilityWarnings(const Scenario& sc) {
  for (const std::string& w : sc.warnings) std::cerr << sc.file << ": warning: " << w << '\n';
  for (const FeasibilityExcess& e : checkFeasibility(sc))
    std::cerr << sc.file << ": warning: " << feasibilityMessage(e) << '\n';
  for (const DisturbanceRejection& r : disturbanceRejection(sc))
    if (!r.met()) std::cerr << sc.file << ": warning: " << disturbanceRejectionMessage(r) << '\n';
}

int runCommand(const std::vector<std::string>& files, const std::vector<std::string>& controllers,
               const std::string& out, const std::string& solver) {
  bool fast = false;
  if (!parseSolverChoice(solver, fast)) return 2;
  std::vector<ControllerKind> kinds;
  if (!parseControllers(controllers, kinds)) return 2;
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
  // An --out that is a device or a file is found before any run (OutputPathError: exit 2).
  checkOutputFolder(out);
  if (fast)
    for (Scenario& sc : scenarios) sc.solver = fastSolverOptions(sc.solver);
  bool all_ok = true;
  for (const Scenario& sc : scenarios) {
    printFeasibilityWarnings(sc);
    std::vector<RunResult> runs;
    for (ControllerKind k : kinds) {
      runs.push_back(runScenario(sc, k));
      const RunResult& r = runs.back();
      for (const std::string& w : r.warnings)
        std::cerr << sc.file << ": " << r.controller << ": warning: " << w << '\n';
      const auto dir = writeRunAtomically(sc, r, out);
      if (!r.ok) {
        all_ok = false;
        std::cerr << sc.file << ": " << r.controller << ": run failed at t = " << r.failure_time
                  << " s: " << r.failure_message << " (partial output in " << dir.string() << ")\n";
      }
    }
    printTables(sc, runs);
    printClaims(sc, runs);
  }
  std::printf("\nOutputs in %s/<scenario>/<controller>/{timeseries.csv,summary.json}\n",
              out.c_str());
  return all_ok ? 0 : 1;
}

struct MonteCarloArgs {
  std::string scenario;
  std::string shard = "1/1";
  std::string out;
  int jobs = 0;
  bool resume = false;
  std::string solver;  ///< the older spelling of --fast-solver: fast or scenario
  bool quiet = false;  ///< no progress on stderr (output/progress.hpp)
  MonteCarloConfig config;
};

/// Short and older names of some options, beside the member's own.
constexpr std::pair<const char*, const char*> kMonteCarloAliases[] = {
    {"runs", "-n"}, {"seed", "-s"}, {"controllers", "--controller,-c"}};

/// Decimal digits, with a sign for a signed type, at most the type's largest value (CLI11
/// would read "010" as octal, "-1" and 2^64 as the largest unsigned).
template <class Int>
CLI::Validator decimalInteger() {
  return CLI::Validator(
      [](std::string& s) {
        const std::size_t sign = std::is_signed_v<Int> && !s.empty() && s[0] == '-' ? 1 : 0;
        const bool digits =
            s.size() > sign && std::all_of(s.begin() + static_cast<long>(sign), s.end(),
                                           [](char ch) { return ch >= '0' && ch <= '9'; });
        if (!digits) return "'" + s + "' is not a decimal integer";
        // CLI11 gives the largest value for a number above it: refused here, with the range.
        const std::size_t first = std::min(s.find_first_not_of('0', sign), s.size() - 1);
        const std::string magnitude = s.substr(std::max(first, sign));
        const std::string largest = std::to_string(std::numeric_limits<Int>::max());
        const bool above = magnitude.size() > largest.size() ||
                           (magnitude.size() == largest.size() && magnitude > largest);
        return above && sign == 0 ? "'" + s + "' is above the largest value, " + largest
                                  : std::string();
      },
      "", "decimal");
}

/// The options of `uuvsim montecarlo`, one per member of MonteCarloConfig::describe: named
/// by monteCarloOption (and kMonteCarloAliases), with the member's doc, unit, range and
/// default as help. The ranges are validateMonteCarlo's (after parsing, with the option).
class MonteCarloCli {
 public:
  MonteCarloCli(CLI::App& app, MonteCarloConfig& c) : app_(app), info_(monteCarloOptions(c)) {
    describeParams(c, *this);
  }

  template <class Int>
  void integer(const char* /*name*/, Int& x, const NumberSpec<double>& /*spec*/, EchoAs = {}) {
    done(app_.add_option(names(), x, info().help)->check(decimalInteger<Int>()));
  }
  void number(const char* /*name*/, double& x, const NumberSpec<double>& /*spec*/, EchoAs = {}) {
    done(app_.add_option(names(), x, info().help));
  }
  void pair(const char* /*name*/, std::array<double, 2>& x, const NumberSpec<double>& /*spec*/,
            EchoAs = {}) {
    done(app_.add_option(names(), x, info().help)->delimiter(','));
  }
  template <std::size_t N>
  void kinds(const char* /*name*/, std::vector<ControllerKind>& kinds,
             const EnumTable<ControllerKind, N>& /*table*/, const char* /*doc*/, EchoAs = {}) {
    const std::string option = info().option;
    auto take = [&kinds, option](const std::vector<std::string>& names) {
      std::string error;
      if (!controllerKindsFromNames(names, kinds, error)) throw CLI::ValidationError(option, error);
    };
    done(app_.add_option_function<std::vector<std::string>>(names(), take, info().help)
             ->delimiter(','));
  }
  void flag(const char* /*name*/, bool& b, const char* /*doc*/, EchoAs = {}) {
    done(app_.add_flag(names() + ",!--no-" + info().option.substr(2), b, info().help));
  }

 private:
  const MonteCarloOptionInfo& info() const { return info_[next_]; }
  std::string names() const {
    std::string all = info().option;
    for (const auto& [name, alias] : kMonteCarloAliases)
      if (info().name == name) all += std::string(",") + alias;
    return all;
  }
  void done(CLI::Option* o) {
    o->default_str(info().value);
    ++next_;
  }
  CLI::App& app_;
  std::vector<MonteCarloOptionInfo> info_;
  std::size_t next_ = 0;
};

bool parseShard(const std::string& s, Shard& shard) {
  char slash = 0;
  std::istringstream in(s);
  // The form only; the range 1 <= I <= N is validateMonteCarlo's.
  return (in >> shard.index >> slash >> shard.count) && slash == '/' && in.eof();
}

void printMonteCarlo(const nlohmann::ordered_json& doc) {
  const auto& cfg = doc["config"];
  const auto& sum = doc["summary"];
  std::printf("\n== Monte-Carlo %s: %d runs, seed %llu, %d of them here%s\n",
              cfg["scenario"].get<std::string>().c_str(), cfg["runs"].get<int>(),
              static_cast<unsigned long long>(cfg["seed"].get<std::uint64_t>()),
              sum["runs_covered"].get<int>(), sum["complete"].get<bool>() ? "" : " (incomplete)");
  if (cfg["claims"].is_null())
    std::printf("no claims: block in the scenario file: success = the run completed\n");
  std::printf("%-10s %8s %8s %9s ", "controller", "success", "failed", "rate");
  for (const ErrorFigureName& n : kErrorFigureNames)
    std::printf(" %-24s", (std::string(n.label) + " p50/p95 [" + n.unit + "]").c_str());
  // A thruster vehicle: the share of thruster commands (the per-DoF counts change whenever
  // a thruster it shares is resent, docs/vehicles.md).
  bool thrusters = false;
  for (const auto& [name, s] : sum["controllers"].items())
    thrusters = thrusters || s.contains("thruster_command_fraction");
  std::printf(" %s\n", thrusters ? "thruster commands p50" : "triggers p50");
  for (const auto& [name, s] : sum["controllers"].items()) {
    std::printf("%-10s %8d %8d %8.1f%% ", name.c_str(), s["successes"].get<int>(),
                s["failed_runs"].get<int>(), 100.0 * s["success_rate"].get<double>());
    for (const ErrorFigureName& n : kErrorFigureNames) {
      const auto& st = s["final_max"][n.key];
      if (st.is_null())
        std::printf(" %-24s", "-");
      else
        std::printf(" %11.4g/%-12.4g", st["p50"].get<double>(), st["p95"].get<double>());
    }
    if (thrusters) {
      if (!s.contains("thruster_command_fraction") || s["thruster_command_fraction"].is_null())
        std::printf(" -\n");
      else
        std::printf(" %.1f%%\n", 100.0 * s["thruster_command_fraction"]["p50"].get<double>());
    } else if (s["triggers"].is_null()) {
      std::printf(" -\n");
    } else {
      std::printf(" %.0f\n", s["triggers"]["p50"].get<double>());
    }
  }
}

/// Why the study's output `out` (and its journal) cannot be written, or "": the folder is
/// made if missing, and must then be a writable folder; `out` and the journal must be
/// absent or regular files (a device or a folder is never replaced).
std::string unusableOutput(const std::string& out, const std::string& journal) {
  namespace fs = std::filesystem;
  const fs::path path(out);
  if (out.empty() || !path.has_filename()) return "not a file name";
  const fs::path parent = path.has_parent_path() ? path.parent_path() : fs::path(".");
  std::error_code ec;
  fs::create_directories(parent, ec);
  if (!fs::is_directory(parent, ec))
    return "its folder " + parent.string() + " is not a folder and cannot be made" +
           (ec ? " (" + ec.message() + ")" : std::string());
  if (::access(parent.c_str(), W_OK | X_OK) != 0)
    return "its folder " + parent.string() + " is not writable";
  for (const std::string& f : {out, journal}) {
    const fs::file_status st = fs::status(f, ec);
    if (st.type() != fs::file_type::not_found && st.type() != fs::file_type::regular)
      return f + " exists and is not a regular file (never replaced)";
  }
  return {};
}

/// One warning per ISMC controller of the study whose quasi-static disturbance rejection
/// (disturbanceRejection(), docs/equations.md C-6a) ends below the study's largest disturbance
/// factor: its worst channel, and the share of the log-uniform draws above that factor (runs
/// expected to lose the channel, whatever the trigger does).
void printRejectionWarnings(const Scenario& sc, const MonteCarloConfig& c) {
  const std::vector<DisturbanceRejection> all = disturbanceRejection(sc);
  for (ControllerKind kind : c.controllers) {
    const DisturbanceRejection* worst = nullptr;  // into `all`, which outlives the loop
    for (const DisturbanceRejection& r : all)
      if (r.kind == kind && (worst == nullptr || r.factor() < worst->factor())) worst = &r;
    if (worst == nullptr || worst->factor() >= c.disturbance_max) continue;
    const double lo = std::max(worst->factor(), c.disturbance_min);
    const double share =
        c.disturbance_max > c.disturbance_min
            ? std::log(c.disturbance_max / lo) / std::log(c.disturbance_max / c.disturbance_min)
            : 1.0;
    std::fprintf(stderr,
                 "%s: warning: %s rejects the disturbance on %s only up to a factor %.3g (%.4g "
                 "of %.4g, docs/equations.md C-6a); --disturbance-max is %g, so about %.0f %% of "
                 "the draws exceed it and may lose that channel whatever the trigger does\n",
                 sc.file.c_str(), controllerKindName(kind),
                 kThrustChannelNames[static_cast<std::size_t>(worst->channel)], worst->factor(),
                 worst->rejected(), worst->disturbance, c.disturbance_max, 100 * share);
  }
}

int monteCarloCommand(MonteCarloArgs& a) {
  Scenario sc;
  try {
    sc = readScenario(a.scenario);
  } catch (const ScenarioError& e) {
    std::cerr << e.what() << "\nuuvsim: nothing was run\n";
    return 2;
  }
  MonteCarloConfig& c = a.config;
  Shard shard;
  if (!parseShard(a.shard, shard)) {
    std::cerr << "uuvsim: --shard '" << a.shard << "' must be I/N with 1 <= I <= N\n";
    return 2;
  }
  if (!a.solver.empty() && !parseSolverChoice(a.solver, c.fast_solver)) return 2;
  if (a.jobs < 0) {
    std::cerr << "uuvsim: --jobs must be >= 0 (0: the hardware's threads), got " << a.jobs
              << "\nuuvsim: nothing was run\n";
    return 2;
  }
  int jobs = a.jobs > 0 ? a.jobs : static_cast<int>(std::thread::hardware_concurrency());
  if (jobs < 1) jobs = 1;
  if (jobs > kMaxMonteCarloJobs) {
    std::cerr << "uuvsim: --jobs " << jobs << " clamped to " << kMaxMonteCarloJobs << '\n';
    jobs = kMaxMonteCarloJobs;
  }
  // Every check before the first run: the configuration (and its memory), then the output.
  try {
    checkMonteCarloRunnable(sc, c, shard);
  } catch (const MonteCarloConfigError& e) {
    std::cerr << "uuvsim " << e.what() << "\nuuvsim: nothing was run\n";
    return 2;
  }
  printRejectionWarnings(sc, c);
  std::string out = a.out;
  if (out.empty())
    out = "out/" + sc.name + "/montecarlo" +
          (shard.count == 1
               ? std::string()
               : "-" + std::to_string(shard.index) + "of" + std::to_string(shard.count)) +
          ".json";
  const std::string journal_path = monteCarloJournalPath(out);
  if (const std::string why = unusableOutput(out, journal_path); !why.empty()) {
    std::cerr << "uuvsim montecarlo: --out " << out << ": " << why << "\nuuvsim: nothing was run\n";
    return 2;
  }
  std::error_code ec;
  const bool has_journal = std::filesystem::exists(journal_path, ec);
  if (has_journal && !a.resume) {
    std::cerr << "uuvsim montecarlo: " << journal_path
              << " holds the runs of an interrupted study: --resume finishes it, or remove it\n"
                 "uuvsim: nothing was run\n";
    return 2;
  }
  MonteCarloRunOptions options;
  options.jobs = jobs;
  options.progress = !a.quiet;  // a bar on a terminal, else lines (output/progress.hpp)
  const nlohmann::ordered_json header = monteCarloJournalHeader(monteCarloConfigJson(sc, c), shard);
  nlohmann::ordered_json doc;
  try {
    if (has_journal) options.finished = readMonteCarloJournal(journal_path, header, c, shard);
    if (a.resume)
      std::fprintf(stderr, "uuvsim montecarlo: --resume: %zu records from %s\n",
                   options.finished.size(), has_journal ? journal_path.c_str() : "(no journal)");
    MonteCarloJournal journal(journal_path, header, has_journal);
    options.on_record = [&journal](const MonteCarloRecord& r) { journal.append(r); };
    doc = runMonteCarlo(sc, c, shard, options);
  } catch (const MonteCarloConfigError& e) {
    if (!has_journal) std::filesystem::remove(journal_path, ec);
    std::cerr << "uuvsim " << e.what() << "\nuuvsim: nothing was run\n";
    return 2;
  }
  writeFileAtomically(out, doc.dump(1) + "\n");
  std::filesystem::remove(journal_path, ec);
  printMonteCarlo(doc);
  std::printf("wall time %.1f s with %d threads; written %s\n", doc["info"]["wall_s"].get<double>(),
              doc["info"]["jobs"].get<int>(), out.c_str());
  return 0;
}

int mergeCommand(const std::vector<std::string>& files, const std::string& out) {
  std::vector<nlohmann::ordered_json> docs;
  for (const std::string& f : files) {
    std::string text;
    try {
      text = readInputFile(f, kMaxStudyFileBytes, "kMaxStudyFileBytes");
    } catch (const InputFileError& e) {
      std::cerr << f << ": cannot open the file: " << e.reason() << '\n';
      return 2;
    }
    try {
      docs.push_back(nlohmann::ordered_json::parse(text));
    } catch (const std::exception& e) {
      std::cerr << f << ": not JSON: " << e.what() << '\n';
      return 2;
    }
  }
  nlohmann::ordered_json doc;
  try {
    doc = mergeMonteCarlo(docs);
  } catch (const std::exception& e) {
    std::cerr << "uuvsim merge: " << e.what() << '\n';
    return 2;
  }
  const std::filesystem::path path(out);
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
  writeFileAtomically(path, doc.dump(1) + "\n");
  printMonteCarlo(doc);
  std::printf("merged %zu files; written %s\n", files.size(), out.c_str());
  return doc["summary"]["complete"].get<bool>() ? 0 : 1;
}

}  // namespace

namespace {

int uuvsimMain(int argc, char** argv) {
  CLI::App app{
      "uuvsim: trajectory-tracking simulations of the uuvtrack controllers "
      "(EDLISMC, DLISMC, PID, DLPID) on a CVODE-integrated 6-DoF UUV"};
  app.require_subcommand(1);

  std::vector<std::string> run_files;
  std::vector<std::string> controllers{"all"};
  std::string out = "out";
  CLI::App* run =
      app.add_subcommand("run", "Run scenarios, write DIR/<scenario>/<controller>/, print tables");
  // No CLI::ExistingFile checks: the scenario reader reports a missing file as bad input
  // ("FILE:1: key '(document)': cannot open the file", exit 2) like any other fault.
  run->add_option("scenarios", run_files, "Scenario YAML files")->required();
  run->add_option("--controller,-c", controllers,
                  "edlismc, dlismc, pid, dlpid or all (repeatable, or comma separated)")
      ->delimiter(',')
      ->capture_default_str();
  run->add_option("--out,-o", out, "Output directory")->capture_default_str();
  std::string run_solver = "scenario";
  run->add_option("--solver", run_solver,
                  "Plant integrator: scenario (the file's solver: section) or fast (ERK, "
                  "docs/performance.md)")
      ->capture_default_str();

  std::vector<std::string> validate_files;
  CLI::App* val =
      app.add_subcommand("validate", "Check scenario files (exit 0 when all are valid)");
  val->add_option("scenarios", validate_files, "Scenario YAML files")->required();

  std::string dump_file;
  CLI::App* dump = app.add_subcommand(
      "dump", "Print the effective configuration of a scenario as YAML (every default filled in)");
  bool dump_json = false;
  dump->add_option("scenario", dump_file, "Scenario YAML file")->required();
  dump->add_flag("--json", dump_json, "JSON with the same keys instead of YAML (for scripts)");
  CLI::App* params = app.add_subcommand(
      "params", "Print the table of every scenario-file key (docs/parameters.md) as Markdown");
  bool params_montecarlo = false;
  params->add_flag("--montecarlo", params_montecarlo,
                   "The table of the montecarlo options instead (docs/parameters.md)");

  MonteCarloArgs mc;
  CLI::App* montecarlo = app.add_subcommand(
      "montecarlo",
      "Robustness study: runs with the plant perturbed, scaled disturbances, measurement "
      "noise and random initial offsets; writes a summary JSON with per-run records");
  montecarlo->add_option("scenario", mc.scenario, "Scenario YAML file")->required();
  montecarlo
      ->add_option("--shard", mc.shard,
                   "Run the I-th of N disjoint slices (i % N == I-1), 1 <= I <= N")
      ->capture_default_str();
  montecarlo->add_option("--out,-o", mc.out,
                         "Summary JSON (default out/<scenario>/montecarlo[-IofN].json)");
  montecarlo->add_option("--jobs,-j", mc.jobs,
                         "Threads (default 0: hardware concurrency; at most " +
                             std::to_string(kMaxMonteCarloJobs) + ", more are clamped)");
  montecarlo->add_flag("--resume", mc.resume,
                       "Finish an interrupted study: keep the records of FILE.partial (the "
                       "journal), compute only the missing runs");
  // Not a member of MonteCarloConfig: it changes what is printed, not the study or its file.
  montecarlo->add_flag("--quiet,-q", mc.quiet,
                       "No progress on stderr (else a bar on a terminal, a line every 10 % or "
                       "10 s elsewhere)");
  const MonteCarloCli mc_options(*montecarlo, mc.config);
  montecarlo
      ->add_option("--solver", mc.solver,
                   "fast: --fast-solver, scenario: --no-fast-solver (as uuvsim run --solver)")
      ->excludes(montecarlo->get_option("--fast-solver"));

  std::vector<std::string> merge_files;
  std::string merge_out;
  CLI::App* merge =
      app.add_subcommand("merge", "Combine montecarlo shard summaries into one (exact)");
  merge->add_option("files", merge_files, "Shard summary JSON files")->required();
  merge->add_option("--out,-o", merge_out, "Merged summary JSON")->required();

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // CLI11 prints the message (or the help); a usage error is bad input like the rest.
    return app.exit(e) == 0 ? 0 : 2;
  }

  try {
    if (*run) return runCommand(run_files, controllers, out, run_solver);
    if (*montecarlo) return monteCarloCommand(mc);
    if (*merge) return mergeCommand(merge_files, merge_out);
    if (*params) {
      std::fputs((params_montecarlo ? monteCarloTable() : parameterTables()).c_str(), stdout);
      return 0;
    }
    if (*dump) {
      std::vector<Scenario> one;
      if (!loadAll({dump_file}, one)) return 2;
      const std::string text =
          dump_json ? dumpScenarioJson(one.front()).dump(2) + "\n" : dumpScenario(one.front());
      std::fputs(text.c_str(), stdout);
      return 0;
    }
    std::vector<Scenario> scenarios;
    const bool ok = loadAll(validate_files, scenarios);
    for (const Scenario& sc : scenarios) {
      std::printf("%s: ok (name '%s', %g s, T = %g s, %d samples)\n", sc.file.c_str(),
                  sc.name.c_str(), sc.duration, sc.control_period, sc.samples);
      std::fflush(stdout);
      printFeasibilityWarnings(sc);
    }
    return ok ? 0 : 2;
  } catch (const OutputPathError& e) {  // an output path that is not ours to replace
    std::cerr << "uuvsim: " << e.what() << '\n';
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "uuvsim: " << e.what() << '\n';
    return 3;
  }
}

}  // namespace

int main(int argc, char** argv) {
  // Over a per-file size limit (RLIMIT_FSIZE) write(2) then fails with EFBIG, which the
  // writers report, instead of SIGXFSZ ending the process without a word.
  std::signal(SIGXFSZ, SIG_IGN);
  // Nothing escapes main: CLI11's own set-up and the error printing can throw too.
  try {
    return uuvsimMain(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "uuvsim: %s\n", e.what());
  } catch (...) {
    std::fprintf(stderr, "uuvsim: unknown error\n");
  }
  return 3;
}
