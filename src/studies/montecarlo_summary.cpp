// The records of a Monte-Carlo study as JSON (written and read back exactly), the
// per-controller summary statistics over them (percentiles), and the merge of shard
// files into one study.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "studies/montecarlo.hpp"
#include "studies/montecarlo_detail.hpp"

namespace uuvtrack::sim {

using montecarlo_detail::kKind;
using montecarlo_detail::kVersion;
using nlohmann::ordered_json;

namespace {

/// A number that was written from a double: null stands for NaN (nlohmann writes
/// non-finite numbers as null).
double number(const ordered_json& j) {
  return j.is_null() ? std::numeric_limits<double>::quiet_NaN() : j.get<double>();
}

ordered_json figuresJson(const PerErrorFigure<double>& v) {
  ordered_json j;
  for (const ErrorFigure f : kAllErrorFigures) j[errorFigureName(f).key] = v[f];
  return j;
}

PerErrorFigure<double> figuresFrom(const ordered_json& j) {
  PerErrorFigure<double> v;
  for (const ErrorFigure f : kAllErrorFigures) v[f] = number(j.at(errorFigureName(f).key));
  return v;
}

std::vector<double> vec6Json(const Vec6& v) { return {v.data(), v.data() + 6}; }

Vec6 vec6From(const ordered_json& j) {
  if (!j.is_array() || j.size() != 6)
    throw std::runtime_error("expected a list of 6 numbers, got " + j.dump());
  Vec6 v;
  for (std::size_t i = 0; i < 6; ++i) v(static_cast<Eigen::Index>(i)) = number(j[i]);
  return v;
}

std::vector<double> vec3Json(const Vector3<double>& v) { return {v.data(), v.data() + 3}; }

Vector3<double> vec3From(const ordered_json& j) {
  if (!j.is_array() || j.size() != 3)
    throw std::runtime_error("expected a list of 3 numbers, got " + j.dump());
  Vector3<double> v;
  for (std::size_t i = 0; i < 3; ++i) v(static_cast<Eigen::Index>(i)) = number(j[i]);
  return v;
}

ordered_json stats(std::vector<double> v) {
  if (v.empty()) return nullptr;
  std::sort(v.begin(), v.end());
  return ordered_json{{"p5", percentile(v, 5)},
                      {"p50", percentile(v, 50)},
                      {"p95", percentile(v, 95)},
                      {"max", v.back()}};
}

}  // namespace

// ------------------------------------------------------------------ records

void to_json(ordered_json& j, const RunDraws& d) {
  j = ordered_json{{"m0", d.m0},
                   {"Ixx", d.Ixx},
                   {"Iyy", d.Iyy},
                   {"Izz", d.Izz},
                   {"dt1", d.dt1},
                   {"dt2", d.dt2},
                   {"d1", d.d1},
                   {"d2", d.d2},
                   {"disturbance", d.disturbance},
                   {"eta_offset", vec6Json(d.eta_offset)},
                   {"nu_offset", vec6Json(d.nu_offset)}};
  if (d.general) {
    j["added_mass"] = vec6Json(d.added_mass);
    j["cg_offset"] = vec3Json(d.cg_offset);
    j["cb_offset"] = vec3Json(d.cb_offset);
  }
  if (!d.thruster_gain.empty()) {
    j["thruster_gain"] = d.thruster_gain;
    j["thruster_lag"] = d.thruster_lag;
  }
}

void from_json(const ordered_json& j, RunDraws& d) {
  d = RunDraws{};
  const std::pair<const char*, double*> factors[] = {
      {"m0", &d.m0},   {"Ixx", &d.Ixx}, {"Iyy", &d.Iyy},
      {"Izz", &d.Izz}, {"dt1", &d.dt1}, {"dt2", &d.dt2},
      {"d1", &d.d1},   {"d2", &d.d2},   {"disturbance", &d.disturbance}};
  for (const auto& [key, target] : factors) *target = number(j.at(key));
  d.eta_offset = vec6From(j.at("eta_offset"));
  d.nu_offset = vec6From(j.at("nu_offset"));
  d.general = j.contains("added_mass");
  if (d.general) {
    d.added_mass = vec6From(j.at("added_mass"));
    d.cg_offset = vec3From(j.at("cg_offset"));
    d.cb_offset = vec3From(j.at("cb_offset"));
  }
  if (j.contains("thruster_gain")) {
    for (const auto& g : j.at("thruster_gain")) d.thruster_gain.push_back(number(g));
    for (const auto& l : j.at("thruster_lag")) d.thruster_lag.push_back(number(l));
    if (d.thruster_lag.size() != d.thruster_gain.size())
      throw std::runtime_error("thruster_gain and thruster_lag differ in length");
  }
}

void to_json(ordered_json& j, const MonteCarloRecord& r) {
  j = ordered_json::object();
  j["run"] = r.run;
  j["controller"] = r.controller;
  j["ok"] = r.ok;
  j["success"] = r.success;
  if (!r.ok) j["failure"] = {{"time_s", r.failure_time}, {"message", r.failure_message}};
  j["final_max"] = figuresJson(r.final_max);
  j["rms"] = figuresJson(r.rms);
  j["triggers"] = r.triggers;
  if (r.has_thrusters) j["thruster_command_fraction"] = r.thruster_command_fraction;
  j["rejected_samples"] = r.rejected_samples;
  j["min_abs_cos_theta"] = r.min_abs_cos_theta;
  j["draws"] = r.draws;
}

void from_json(const ordered_json& j, MonteCarloRecord& r) {
  r = MonteCarloRecord{};
  r.run = j.at("run").get<int>();
  r.controller = j.at("controller").get<std::string>();
  r.ok = j.at("ok").get<bool>();
  r.success = j.at("success").get<bool>();
  if (const auto f = j.find("failure"); f != j.end()) {
    r.failure_time = number(f->at("time_s"));
    r.failure_message = f->at("message").get<std::string>();
  }
  r.final_max = figuresFrom(j.at("final_max"));
  r.rms = figuresFrom(j.at("rms"));
  r.triggers = j.at("triggers").get<int>();
  if (const auto c = j.find("thruster_command_fraction"); c != j.end()) {
    r.has_thrusters = true;
    r.thruster_command_fraction = number(*c);
  }
  r.rejected_samples = j.at("rejected_samples").get<std::uint32_t>();
  r.min_abs_cos_theta = number(j.at("min_abs_cos_theta"));
  r.draws = j.at("draws").get<RunDraws>();
}

double percentile(const std::vector<double>& sorted, double p) {
  if (sorted.empty()) return 0;
  const double pos = p / 100.0 * static_cast<double>(sorted.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(pos));
  const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
  const double frac = pos - static_cast<double>(lo);
  return sorted[lo] + (sorted[hi] - sorted[lo]) * frac;
}

ordered_json summarizeMonteCarlo(int runs, const std::vector<std::string>& controllers,
                                 const std::vector<MonteCarloRecord>& records) {
  // Records sorted by (run, controller order of the config) so the summary and the file do
  // not depend on the slicing.
  ordered_json summary;
  std::set<int> covered;
  for (const MonteCarloRecord& r : records) covered.insert(r.run);
  summary["runs_covered"] = covered.size();
  summary["complete"] = static_cast<int>(covered.size()) == runs;
  ordered_json per;
  for (const std::string& name : controllers) {
    int n = 0, ok = 0, success = 0;
    PerErrorFigure<std::vector<double>> figs;
    std::vector<double> triggers, commands;
    for (const MonteCarloRecord& r : records) {
      if (r.controller != name) continue;
      ++n;
      if (r.success) ++success;
      if (!r.ok) continue;
      ++ok;
      for (const ErrorFigure f : kAllErrorFigures) figs[f].push_back(r.final_max[f]);
      triggers.push_back(r.triggers);
      if (r.has_thrusters) commands.push_back(r.thruster_command_fraction);
    }
    ordered_json s;
    s["runs"] = n;
    s["ok_runs"] = ok;
    s["failed_runs"] = n - ok;
    s["successes"] = success;
    s["success_rate"] = n ? static_cast<double>(success) / n : 0.0;
    ordered_json fm;
    for (const ErrorFigure f : kAllErrorFigures) fm[errorFigureName(f).key] = stats(figs[f]);
    s["final_max"] = fm;
    s["triggers"] = stats(triggers);
    if (!commands.empty()) s["thruster_command_fraction"] = stats(commands);
    per[name] = s;
  }
  summary["controllers"] = per;
  return summary;
}

ordered_json mergeMonteCarlo(const std::vector<ordered_json>& docs) {
  if (docs.empty()) throw std::runtime_error("nothing to merge");
  const ordered_json& config = docs.front().at("config");
  std::map<std::pair<int, std::size_t>, MonteCarloRecord> by_key;
  std::vector<std::string> names;
  std::map<std::string, std::size_t> order;
  for (const auto& n : config.at("controllers")) {
    names.push_back(n.get<std::string>());
    order.emplace(names.back(), order.size());
  }
  ordered_json shards = ordered_json::array();
  double wall = 0;
  for (std::size_t f = 0; f < docs.size(); ++f) {
    const ordered_json& d = docs[f];
    if (d.value("kind", "") != kKind || d.value("version", 0) != kVersion)
      throw std::runtime_error("file " + std::to_string(f + 1) +
                               " is not a uuvsim montecarlo summary");
    if (d.at("config") != config)
      throw std::runtime_error(
          "file " + std::to_string(f + 1) +
          " has a different configuration (scenario, seed, runs, controllers or "
          "randomisation) than file 1");
    for (const auto& j : d.at("records")) {
      MonteCarloRecord r = j.get<MonteCarloRecord>();
      const auto key = std::make_pair(r.run, order.at(r.controller));
      const std::string controller = r.controller;
      if (!by_key.emplace(key, std::move(r)).second)
        throw std::runtime_error("run " + std::to_string(key.first) + " (" + controller +
                                 ") appears in more than one file: overlapping shards");
    }
    for (const auto& s : d.at("info").at("shards")) shards.push_back(s);
    wall += d.at("info").value("wall_s", 0.0);
  }
  std::vector<MonteCarloRecord> records;
  records.reserve(by_key.size());
  for (auto& [key, r] : by_key) records.push_back(std::move(r));
  ordered_json doc;
  doc["kind"] = kKind;
  doc["version"] = kVersion;
  doc["config"] = config;
  doc["summary"] = summarizeMonteCarlo(config.at("runs").get<int>(), names, records);
  doc["records"] = records;
  doc["info"] = {{"shards", shards}, {"jobs", nullptr}, {"wall_s", wall}};
  return doc;
}

}  // namespace uuvtrack::sim
