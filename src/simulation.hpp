#pragma once
/// \file
/// One closed-loop run: the controller sampled every T on the measured state, the CVODE
/// plant in between with the sent thrust held. Metrics, CSV and summary.json. Host-only.
#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "plant.hpp"
#include "scenario.hpp"

namespace uuvtrack::sim {

/// What is logged at one control sample t_k (one CSV row).
struct SampleRow {
  double t = 0;
  Vec6 eta, eta_d, nu, nu_d, tau_computed, tau_sent, s_location, s_speed;
  Vec6 e_nu;  ///< velocity error nu - J(eta)^-1 eta_d_dot [m/s, rad/s]
  std::array<bool, 6> triggered{};
  std::array<bool, 6> saturated{};
};

/// rms over the run of the Euclidean norm of a 3-axis error, and the largest single-axis
/// absolute error over the last `final_window` seconds.
struct ErrorFigure {
  double rms = 0;
  double final_max = 0;
};

struct IntervalFigure {
  double min = 0, max = 0, mean = 0;  ///< [s]; 0 with fewer than two events
};

/// Result of one run. `ok` is false after a numerical failure (rows stop there).
struct RunResult {
  std::string scenario;
  std::string controller;
  bool ok = true;
  double failure_time = 0;   ///< [s]
  std::string failure_message;
  std::vector<SampleRow> rows;
  Vec12 final_state = Vec12::Zero();  ///< x at the last time reached
  double final_time = 0;
  std::array<int, 6> triggers{};
  std::array<IntervalFigure, 6> trigger_interval{};
  std::array<double, 6> saturated_fraction{};
  ErrorFigure position, angle, linear_velocity, angular_velocity;
  SolverStats solver;
  double wall_s = 0;   ///< wall time of the simulation loop (no file output) [s]
  std::uint32_t rejected_samples = 0;
};

/// The window of the final_max figures [s], as in the paper's convergence claims.
inline constexpr double kFinalWindow = 20.0;

/// Runs one controller on one scenario. Never throws for numerical failure (see ok).
RunResult runScenario(const Scenario& scenario, ControllerKind kind);

/// summary.json content.
nlohmann::ordered_json summaryJson(const Scenario& scenario, const RunResult& run);

/// Writes timeseries.csv and summary.json into `dir` (created).
void writeRunFiles(const Scenario& scenario, const RunResult& run, const std::filesystem::path& dir);

/// Writes into a temporary sibling of out_root/<scenario>/<controller> and renames it into
/// place (replacing an older result). Returns the final folder.
std::filesystem::path writeRunAtomically(const Scenario& scenario, const RunResult& run,
                                         const std::filesystem::path& out_root);

/// The CSV header (column names with units).
std::string csvHeader();

}  // namespace uuvtrack::sim
