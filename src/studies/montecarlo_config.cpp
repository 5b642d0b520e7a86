// The configuration of a Monte-Carlo study: its option table and help text, the echo
// in the output's "config", the parsing of controller names and the range checks, all
// walks of MonteCarloConfig::describe.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <sstream>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "studies/montecarlo.hpp"
#include "studies/montecarlo_detail.hpp"
#include "uuvtrack/control/controller.hpp"

namespace uuvtrack::sim {

using nlohmann::ordered_json;

namespace montecarlo_detail {

std::string numberText(double v) {
  if (std::isnan(v)) return "nan";
  char buf[40];
  std::snprintf(buf, sizeof buf, "%g", v);
  std::string t = buf;
  const auto e = t.find('e');
  if (e != std::string::npos) {
    std::size_t k = e + 1;
    const bool minus = k < t.size() && t[k] == '-';
    if (k < t.size() && (t[k] == '+' || t[k] == '-')) ++k;
    while (k + 1 < t.size() && t[k] == '0') ++k;
    t = t.substr(0, e + 1) + (minus ? "-" : "") + t.substr(k);
  }
  return t;
}

}  // namespace montecarlo_detail

using montecarlo_detail::numberText;

namespace {

/// The shortest decimal that reads back as exactly v (Python literals).
std::string exactText(double v) {
  char buf[40];
  for (int precision = 1; precision <= 17; ++precision) {
    std::snprintf(buf, sizeof buf, "%.*g", precision, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  std::string t = buf;
  if (t.find_first_of(".eni") == std::string::npos) t += ".0";
  return t;
}

/// "[0, 1)", "(0, 1e3]", "[1, 1e8]".
std::string rangeText(const NumberSpec<double>& s) {
  return std::string(s.has_lo && !s.lo_open ? "[" : "(") + (s.has_lo ? numberText(s.lo) : "-inf") +
         ", " + (s.has_hi ? numberText(s.hi) : "inf") + (s.has_hi && !s.hi_open ? "]" : ")");
}

/// The unit of element `i` of a pair whose spec says "a, b" (the whole unit otherwise).
std::string elementUnit(const char* unit, int i) {
  std::string u = unit;
  const auto comma = u.find(", ");
  if (i < 0 || comma == std::string::npos) return u;
  return i == 0 ? u.substr(0, comma) : u.substr(comma + 2);
}

std::string kindNames(const std::vector<ControllerKind>& kinds) {
  std::string s;
  for (ControllerKind k : kinds) s += (s.empty() ? "" : ",") + std::string(controllerKindName(k));
  return s;
}

/// validateMonteCarlo's walk: each member against its described range.
class CheckVisitor {
 public:
  template <class Int>
  void integer(const char* name, const Int& x, const NumberSpec<double>& spec, EchoAs = {}) {
    check(name, -1, static_cast<double>(x), std::to_string(x), spec);
  }
  void number(const char* name, const double& x, const NumberSpec<double>& spec, EchoAs = {}) {
    check(name, -1, x, numberText(x), spec);
  }
  void pair(const char* name, const std::array<double, 2>& x, const NumberSpec<double>& spec,
            EchoAs = {}) {
    for (int i = 0; i < 2; ++i)
      check(name, i, x[static_cast<std::size_t>(i)], numberText(x[static_cast<std::size_t>(i)]),
            spec);
  }
  template <std::size_t N>
  void kinds(const char* name, const std::vector<ControllerKind>& kinds,
             const EnumTable<ControllerKind, N>& table, const char* /*doc*/, EchoAs = {}) {
    if (kinds.empty()) fail(name, -1, ": none selected");
    for (std::size_t i = 0; i < kinds.size(); ++i) {
      if (findEnum(table, kinds[i]) == nullptr)
        fail(name, static_cast<int>(i), ": not a controller kind");
      for (std::size_t k = 0; k < i; ++k)
        if (kinds[i] == kinds[k])
          fail(name, -1, std::string(": '") + controllerKindName(kinds[i]) + "' is listed twice");
    }
  }
  void flag(const char* /*name*/, const bool& /*b*/, const char* /*doc*/, EchoAs = {}) {}

 private:
  static void check(const char* name, int index, double x, const std::string& text,
                    const NumberSpec<double>& spec) {
    using Fault = NumberSpec<double>::Fault;
    const Fault fault = spec.check(x);
    if (fault == Fault::kNone) return;
    const std::string unit = elementUnit(spec.unit, index);
    fail(name, index,
         (fault == Fault::kNotFinite
              ? std::string(" must be finite")
              : " must be in " + rangeText(spec) + (unit == "-" ? "" : " " + unit)) +
             ", got " + text);
  }
  [[noreturn]] static void fail(const char* name, int index, const std::string& what) {
    throw MonteCarloConfigError(std::string("montecarlo: ") + name +
                                (index >= 0 ? "[" + std::to_string(index) + "]" : "") + " (" +
                                monteCarloOption(name) + ")" + what);
  }
};

/// The configuration's echo in the output's "config": each member under its name (or its
/// EchoAs); `resolve` may write an entry itself (what a member means for this scenario).
class EchoVisitor {
 public:
  using Resolve = std::function<bool(const std::string& key, ordered_json& j)>;
  EchoVisitor(ordered_json& j, Resolve resolve) : j_(j), resolve_(std::move(resolve)) {}

  template <class Int>
  void integer(const char* name, const Int& x, const NumberSpec<double>& /*spec*/, EchoAs as = {}) {
    put(name, as, x);
  }
  void number(const char* name, const double& x, const NumberSpec<double>& /*spec*/,
              EchoAs as = {}) {
    put(name, as, x);
  }
  void pair(const char* name, const std::array<double, 2>& x, const NumberSpec<double>& /*spec*/,
            EchoAs as = {}) {
    put(name, as, x);
  }
  template <std::size_t N>
  void kinds(const char* name, const std::vector<ControllerKind>& kinds,
             const EnumTable<ControllerKind, N>& /*table*/, const char* /*doc*/, EchoAs as = {}) {
    std::vector<std::string> names;
    names.reserve(kinds.size());
    for (ControllerKind k : kinds) names.emplace_back(controllerKindName(k));
    put(name, as, names);
  }
  void flag(const char* name, const bool& b, const char* /*doc*/, EchoAs as = {}) {
    put(name, as, b);
  }

 private:
  template <class T>
  void put(const char* name, EchoAs as, const T& value) {
    const std::string key = as.key != nullptr ? as.key : name;
    if (resolve_ && resolve_(key, j_)) return;
    if (as.index >= 0)
      j_[key][static_cast<std::size_t>(as.index)] = value;
    else
      j_[key] = value;
  }
  ordered_json& j_;
  Resolve resolve_;
};

/// monteCarloOptions' walk: each member as text.
class InfoVisitor {
 public:
  std::vector<MonteCarloOptionInfo> rows;

  template <class Int>
  void integer(const char* name, const Int& x, const NumberSpec<double>& spec, EchoAs as = {}) {
    const bool u64 = std::is_same_v<Int, std::uint64_t>;
    add(name, as, u64 ? "integer (64-bit unsigned)" : "integer", spec.unit,
        u64 ? "[0, 2^64 - 1]" : rangeText(spec), std::to_string(x), std::to_string(x), spec.doc);
  }
  void number(const char* name, const double& x, const NumberSpec<double>& spec, EchoAs as = {}) {
    add(name, as, "number", spec.unit, rangeText(spec), numberText(x), exactText(x), spec.doc);
  }
  void pair(const char* name, const std::array<double, 2>& x, const NumberSpec<double>& spec,
            EchoAs as = {}) {
    add(name, as, "2 numbers", spec.unit, rangeText(spec) + " each",
        numberText(x[0]) + "," + numberText(x[1]),
        "[" + exactText(x[0]) + ", " + exactText(x[1]) + "]", spec.doc);
  }
  template <std::size_t N>
  void kinds(const char* name, const std::vector<ControllerKind>& kinds,
             const EnumTable<ControllerKind, N>& table, const char* doc, EchoAs as = {}) {
    std::string names, python;
    for (const auto& entry : table) names += std::string(entry.name) + ", ";
    for (ControllerKind k : kinds)
      python += (python.empty() ? "" : ", ") + std::string("'") + controllerKindName(k) + "'";
    add(name, as, "controller names", "-", names + "all", kindNames(kinds), "[" + python + "]",
        doc);
  }
  void flag(const char* name, const bool& b, const char* doc, EchoAs as = {}) {
    add(name, as, "true/false", "-", "-", b ? "true" : "false", b ? "True" : "False", doc);
  }

 private:
  void add(const char* name, EchoAs as, std::string type, const char* unit, std::string range,
           std::string value, std::string python, const char* doc) {
    MonteCarloOptionInfo r;
    r.name = name;
    r.option = monteCarloOption(name);
    r.key = as.key != nullptr ? as.key : name;
    if (as.index >= 0) r.key += "[" + std::to_string(as.index) + "]";
    r.type = std::move(type);
    r.unit = unit;
    r.range = std::move(range);
    r.value = std::move(value);
    r.python = std::move(python);
    r.doc = doc;
    r.help =
        r.doc + (r.unit == "-" ? "" : " [" + r.unit + "]") + (r.range == "-" ? "" : "; " + r.range);
    rows.push_back(std::move(r));
  }
};

ordered_json configJson(const Scenario& sc, const MonteCarloConfig& c) {
  ordered_json j;
  j["scenario"] = sc.name;
  j["scenario_file"] = sc.file;
  // The members by their description; two state what they mean for this scenario.
  EchoVisitor echo(j, [&](const std::string& key, ordered_json& out) {
    if (key == "duration_s") {
      out[key] = c.duration > 0 ? c.duration : sc.duration;
      return true;
    }
    if (key == "solver") {
      const SolverOptions o = c.fast_solver ? fastSolverOptions(sc.solver) : sc.solver;
      const bool erk = o.method == SolverMethod::kErk;
      out[key] = {{"integrator", erk ? "ARKODE ERKStep" : "CVODE"},
                  {"method", solverMethodName(o.method)},
                  {"table", erk ? ordered_json(erkTableName(o.table)) : ordered_json()},
                  {"rtol", o.rtol},
                  {"atol", o.atol}};
      out["control_period_s"] = sc.control_period;
      return true;
    }
    return false;
  });
  describeParams(c, echo);
  if (sc.has_estimator) {
    // What the controllers saw: the scenario's sensor groups at their rates, with the
    // study's sigmas (the noise added and the filter's R), raw or through the filter.
    const auto* kind = findEnum(kEstimatorKindNames, sc.estimator.kind);
    ordered_json rates;
    static constexpr const char* kGroup[kNavSensorCount] = {"position", "depth", "attitude",
                                                            "velocity", "angular_rate"};
    for (const NavSensor g : kAllNavSensors)
      rates[kGroup[static_cast<int>(g)]] = sc.estimator.filter.rate(g);
    j["estimator"] = {{"kind", kind ? kind->name : "?"}, {"rates_hz", rates}};
  }
  if (sc.has_claims) {
    ordered_json claims;
    for (const ErrorFigure f : kAllErrorFigures) claims[errorFigureName(f).key] = sc.claims[f];
    j["claims"] = claims;
  } else {
    j["claims"] = nullptr;
  }
  return j;
}

}  // namespace

std::string monteCarloOption(const std::string& name) {
  std::string option = "--" + name;
  std::replace(option.begin(), option.end(), '_', '-');
  return option;
}

std::vector<MonteCarloOptionInfo> monteCarloOptions(const MonteCarloConfig& c) {
  InfoVisitor v;
  describeParams(c, v);
  return v.rows;
}

std::string monteCarloTable() {
  std::string out =
      "| key | option | in `config` | type | unit | range | default | meaning |\n"
      "|---|---|---|---|---|---|---|---|\n";
  for (const MonteCarloOptionInfo& o : monteCarloOptions())
    out += "| `" + o.name + "` | `" + o.option + "` | `" + o.key + "` | " + o.type + " | " +
           o.unit + " | " + o.range + " | " + o.value + " | " + o.doc + " |\n";
  return out;
}

bool controllerKindsFromNames(const std::vector<std::string>& names,
                              std::vector<ControllerKind>& kinds, std::string& error) {
  kinds.clear();
  auto add = [&kinds](ControllerKind k) {
    if (std::find(kinds.begin(), kinds.end(), k) == kinds.end()) kinds.push_back(k);
  };
  for (const std::string& entry : names) {
    std::istringstream list(entry);
    for (std::string name; std::getline(list, name, ',');) {
      ControllerKind k{};
      if (name == "all") {
        for (ControllerKind a : kAllControllers) add(a);
      } else if (controllerKindFromName(name.c_str(), k)) {
        add(k);
      } else {
        error = "'" + name + "' is not one of ";
        for (const auto& e : kControllerKindNames) error += std::string(e.name) + ", ";
        error += "all";
        return false;
      }
    }
  }
  return true;
}

void validateMonteCarlo(const Scenario& base, const MonteCarloConfig& c, const Shard& shard) {
  auto fail = [](const std::string& what) { throw MonteCarloConfigError("montecarlo: " + what); };
  CheckVisitor check;
  describeParams(c, check);
  // The rules across fields.
  if (c.disturbance_max < c.disturbance_min)
    fail(
        "disturbance_max (--disturbance-max) must be >= disturbance_min (--disturbance-min), "
        "got " +
        numberText(c.disturbance_max) + " < " + numberText(c.disturbance_min));
  if (c.duration > 0) {
    const double n = std::round(c.duration / base.control_period);
    if (n < 1 || std::abs(n * base.control_period - c.duration) > 1e-9 * c.duration)
      fail("duration (--duration) " + numberText(c.duration) +
           " s is not a whole number of control periods (" + numberText(base.control_period) +
           " s)");
  }
  if (shard.count < 1 || shard.index < 1 || shard.index > shard.count)
    fail("shard (--shard) must be I/N with 1 <= I <= N, got " + std::to_string(shard.index) + "/" +
         std::to_string(shard.count));
}

ordered_json monteCarloConfigJson(const Scenario& base, const MonteCarloConfig& c) {
  return configJson(base, c);
}

}  // namespace uuvtrack::sim
