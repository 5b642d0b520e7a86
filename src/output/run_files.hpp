#pragma once
/// \file
/// What a run leaves on disk: summary.json and timeseries.csv (one column table), written
/// whole and put into place atomically. Host-only.
#include <filesystem>
#include <functional>
#include <string>

#include <nlohmann/json.hpp>

#include "config/scenario.hpp"
#include "run/run.hpp"

namespace uuvtrack::sim {

/// summary.json content.
nlohmann::ordered_json summaryJson(const Scenario& scenario, const RunResult& run);

/// Writes timeseries.csv and summary.json into `dir` (created).
void writeRunFiles(const Scenario& scenario, const RunResult& run,
                   const std::filesystem::path& dir);

/// Called with the temporary folder after both files are written, before the rename (tests
/// inject failures here).
using BeforeCommitHook = std::function<void(const std::filesystem::path& tmp)>;

/// Writes into a temporary sibling of out_root/<scenario>/<controller> and renames it into
/// place (replacing an older result). Returns the final folder. On any failure the
/// temporary folder is removed and an older result is left as it was. First removes what a
/// killed run left in out_root/<scenario>: hidden .<controller>.tmp.<pid> folders, and
/// .<controller>.old.<pid> ones (put back as <controller> when that is missing), for pids
/// that are not alive (docs/simulator.md, "Atomic output").
std::filesystem::path writeRunAtomically(const Scenario& scenario, const RunResult& run,
                                         const std::filesystem::path& out_root,
                                         const BeforeCommitHook& before_commit = {});

/// The CSV header (column names with units); with thrusters, the per-thruster columns
/// u_i[N], thrust_i[N] and trig_t_i follow the others; with a current, current_n, current_e,
/// current_d [m/s] after those.
std::string csvHeader(bool thrusters = false, bool current = false);

/// Writes `content` to a temporary sibling of `path` and renames it over `path`, so `path`
/// is either absent, the old file or the complete new one. Throws std::runtime_error. First
/// removes the .<file>.tmp.<pid>.<n> siblings of processes that are not alive.
void writeFileAtomically(const std::filesystem::path& path, const std::string& content);

}  // namespace uuvtrack::sim
