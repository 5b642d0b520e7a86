#pragma once
/// \file
/// Internal to src/config/ (included by scenario.cpp only): ReadVisitor, which reads one
/// YAML mapping through a describe() walk, and the presets a section may start from
/// (vehicle, general vehicle, thrusters, estimator, controllers). Not a public header.
#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "config/scenario.hpp"
#include "config/scenario_yaml.hpp"
#include "uuvtrack/control/controller.hpp"
#include "uuvtrack/dynamics/presets/bluerov2_heavy.hpp"
#include "uuvtrack/dynamics/presets/general_presets.hpp"
#include "uuvtrack/estimation/presets/bluerov2_nav.hpp"

namespace uuvtrack::sim::scenario_read {

/// Presets: named starting points a section may name with `preset:` before its own keys.
/// Vehicle: the paper's Table 1 (vehicles/paper_table1.yaml holds the same numbers).
inline constexpr std::array<const char*, 1> kVehiclePresets = {"table1"};
/// General vehicle: the library's registry, kGeneralVehiclePresetNames (the BlueROV2 Heavy,
/// whose numbers vehicles/bluerov2_heavy.yaml holds with their sources, and Table 1).
/// Thrusters: the BlueROV2 Heavy's frame and T200s (dynamics/presets/bluerov2_heavy.hpp).
inline constexpr std::array<const char*, 1> kThrusterPresets = {"bluerov2_heavy"};
/// Controllers: the library's one registry, kControllerPresetNames (controller_presets.hpp).

/// A thruster model of the library's presets in the simulator's capacity (the same points).
template <int K>
SimThrusterModel simThrusterModel(const ThrusterModelParams<double, K>& m) {
  static_assert(K <= kSimMaxCurvePoints, "curve larger than the simulator's capacity");
  SimThrusterModel s;
  for (std::size_t i = 0; i < static_cast<std::size_t>(K); ++i) s.curve[i] = m.curve[i];
  s.points = m.points;
  s.reversed = m.reversed;
  s.neutral = m.neutral;
  s.dead_band = m.dead_band;
  s.forward_limit = m.forward_limit;
  s.reverse_limit = m.reverse_limit;
  s.time_constant = m.time_constant;
  return s;
}

/// Reads one YAML mapping through a description: every described member found in the
/// mapping is parsed and checked against its range, the line of every field is recorded
/// under its described path, and keys that the description does not name are errors.
class ReadVisitor {
 public:
  static constexpr bool kVisitsOptional = true;

  /// `path` prefixes the recorded field paths ("ismc." for the members of an inlined
  /// section); `yaml` is the mapping itself.
  ReadVisitor(ReadContext& ctx, const YAML::Node& node, const std::string& yaml_key, int line,
              std::string path)
      : ctx_(ctx),
        map_(ctx.r, node, yaml_key, line),
        yaml_key_(yaml_key),
        line_(line),
        path_(std::move(path)) {}

  void number(const char* name, double& x, const NumberSpec<double>& spec) {
    if (const Entry* e = take(name, spec.required)) {
      x = checked(e->value, e->line, e->key, spec);
      record(name, *e);
    }
  }
  void integer(const char* name, long& x, const NumberSpec<double>& spec) {
    if (const Entry* e = take(name, spec.required)) {
      const double v = checked(e->value, e->line, e->key, spec);
      if (v != std::floor(v)) ctx_.r.fail(*e, "must be an integer");
      x = static_cast<long>(v);
      record(name, *e);
    }
  }
  void vector(const char* name, Vec6& x, const NumberSpec<double>& spec) {
    const Entry* e = take(name, spec.required);
    if (!e) return;
    record(name, *e);
    if (e->value.IsScalar() && spec.broadcast) {
      x.setConstant(checked(e->value, e->line, e->key, spec));
      return;
    }
    if (!e->value.IsSequence())
      ctx_.r.fail(*e, spec.broadcast ? "expected a number or a list of 6 numbers"
                                     : "expected a list of 6 numbers");
    if (e->value.size() != 6)
      ctx_.r.fail(*e, "expected 6 values, got " + std::to_string(e->value.size()));
    for (std::size_t i = 0; i < 6; ++i) {
      const YAML::Node item = e->value[i];
      const std::string index = "[" + std::to_string(i) + "]";
      const Loc loc{Reader::lineOf(item), e->key + index, ctx_.r.file()};
      x(static_cast<int>(i)) = checked(item, loc.line, loc.key, spec);
      ctx_.fields.add(path_ + name + index, loc);
    }
  }
  /// A list of numbers: `[a, b, ...]`, at most N (waypoint missions).
  template <std::size_t N>
  void numberList(const char* name, std::array<double, N>& x, int& count,
                  const NumberSpec<double>& spec) {
    const Entry* e = take(name, spec.required);
    if (!e) return;
    record(name, *e);
    const std::size_t n = listSize(*e, N, "numbers");
    for (std::size_t i = 0; i < n; ++i) {
      const YAML::Node item = e->value[i];
      const Loc loc{Reader::lineOf(item), e->key + "[" + std::to_string(i) + "]", ctx_.r.file()};
      x[i] = checked(item, loc.line, loc.key, spec);
      ctx_.fields.add(path_ + name + "[" + std::to_string(i) + "]", loc);
    }
    count = static_cast<int>(n);
  }
  /// A list of 6-vectors: `[[x, y, z, phi, theta, psi], ...]`, at most N.
  template <std::size_t N>
  void vectorList(const char* name, std::array<Vec6, N>& x, int& count,
                  const NumberSpec<double>& spec) {
    const Entry* e = take(name, spec.required);
    if (!e) return;
    record(name, *e);
    const std::size_t n = listSize(*e, N, "lists of 6 numbers");
    for (std::size_t i = 0; i < n; ++i) {
      const YAML::Node row = e->value[i];
      const std::string row_key = e->key + "[" + std::to_string(i) + "]";
      if (!row.IsSequence() || row.size() != 6)
        ctx_.r.fail(Reader::lineOf(row), row_key, "expected a list of 6 numbers");
      ctx_.fields.add(path_ + name + "[" + std::to_string(i) + "]",
                      Loc{Reader::lineOf(row), row_key, ctx_.r.file()});
      for (std::size_t j = 0; j < 6; ++j) {
        const YAML::Node item = row[j];
        const Loc loc{Reader::lineOf(item), row_key + "[" + std::to_string(j) + "]", ctx_.r.file()};
        x[i](static_cast<int>(j)) = checked(item, loc.line, loc.key, spec);
      }
    }
    count = static_cast<int>(n);
  }
  /// A list of mappings, at most N, each read through its description: `- {key: value}`.
  /// An item's fields are recorded at `name[i].field`.
  template <class Sub, std::size_t N>
  void sectionList(const char* name, std::array<Sub, N>& items, int& count, const char* /*doc*/) {
    const Entry* e = take(name, false);
    if (!e) return;
    record(name, *e);
    const std::size_t n = listSize(*e, N, "mappings");
    for (std::size_t i = 0; i < n; ++i) {
      const YAML::Node item = e->value[i];
      const std::string index = "[" + std::to_string(i) + "]";
      ctx_.fields.add(path_ + name + index,
                      Loc{Reader::lineOf(item), e->key + index, ctx_.r.file()});
      ReadVisitor child(ctx_, item, e->key + index, Reader::lineOf(item),
                        path_ + name + index + ".");
      child.prepare(items[i]);
      describeParams(items[i], child);
      child.finish();
    }
    count = static_cast<int>(n);
  }
  void flag(const char* name, bool& b, const char* /*doc*/) {
    if (const Entry* e = take(name, false)) {
      b = ctx_.r.boolean(*e);
      record(name, *e);
    }
  }
  void text(const char* name, std::string& s, const char* /*doc*/) {
    if (const Entry* e = take(name, false)) {
      s = ctx_.r.string(*e);
      record(name, *e);
    }
  }
  template <class Enum, std::size_t N>
  void choice(const char* name, Enum& value, const EnumTable<Enum, N>& table, const char* /*doc*/) {
    const Entry* e = take(name, false);
    if (!e) return;
    const std::string s = ctx_.r.string(*e);
    std::string all;
    for (const auto& entry : table) {
      if (s == entry.name) {
        value = entry.value;
        record(name, *e);
        return;
      }
      all += (all.empty() ? "" : ", ") + std::string(entry.name);
    }
    ctx_.r.fail(*e, "'" + s + "' is not one of: " + all);
  }
  template <class Sub>
  void section(const char* name, Sub& sub, const char* /*doc*/) {
    const Entry* e = take(name, false);
    if (!e) return;
    record(name, *e);
    ReadVisitor child(ctx_, e->value, e->key, e->line, path_ + name + ".");
    child.prepare(sub);
    describeParams(sub, child);
    child.finish();
    child.complete(sub);
  }
  template <class Sub>
  void inlined(const char* name, Sub& sub, const char* /*doc*/) {
    const std::string outer = path_;
    path_ += std::string(name) + ".";
    describeParams(sub, *this);
    path_ = outer;
  }

  /// Every key of the mapping must have been named by the description.
  void finish() const {
    for (const Entry& e : map_.entries()) {
      const std::string k = e.key.substr(yaml_key_.empty() ? 0 : yaml_key_.size() + 1);
      if (std::find(allowed_.begin(), allowed_.end(), k) == allowed_.end()) {
        std::string list;
        for (const std::string& a : allowed_) list += (list.empty() ? "" : ", ") + a;
        ctx_.r.fail(e.line, e.key, "unknown key (allowed here: " + list + ")");
      }
    }
  }

  const Entry* find(const std::string& key) const { return map_.find(key); }
  const std::string& path() const { return path_; }

 private:
  // What a section starts from before its own keys are read.
  template <class Sub>
  void prepare(Sub& /*sub*/) {}
  void prepare(VehicleParams<double>& v) {
    if (yaml_key_ == "controller_model") v = ctx_.sc.plant;  // each value defaults to vehicle's
    if (const Entry* e = take("preset", false)) {
      choosePreset(*e, kVehiclePresets);
      v = VehicleParams<double>{};  // table1 is the default of VehicleParams
    }
  }
  void prepare(GeneralVehicleParams<double>& v) {
    if (yaml_key_ == "controller_model") v = ctx_.sc.general_plant;  // defaults to the plant's
    if (const Entry* e = take("preset", false))
      v = generalVehiclePreset<double>(
          kGeneralVehiclePresetNames[choosePreset(*e, kGeneralVehiclePresetNames)].value);
  }
  template <class Setup, class Model, class Count>
  void prepare(ThrusterSection<Setup, Model, Count>& t) {
    if (const Entry* e = take("preset", false)) {
      choosePreset(*e, kThrusterPresets);
      t.model = simThrusterModel(t200At16V<double>());
      t.setup = Scenario::noThrusters();
      const ThrusterConfig<double, 8> heavy = bluerov2HeavyThrusters<double>();
      for (int i = 0; i < 8; ++i) {
        t.setup[i].geometry = heavy.thrusters[static_cast<std::size_t>(i)];
        t.setup[i].model = t.model;
      }
      t.setup.count = 8;
      t.count = 8;
    }
  }
  /// `estimator:` may start from a named navigation suite (kNavigationPresetNames).
  void prepare(EstimatorSection& e) {
    if (const Entry* p = take("preset", false))
      e.filter = navigationPreset<double>(
          kNavigationPresetNames[choosePreset(*p, kNavigationPresetNames)].value);
  }
  /// A thruster of the list starts from the section's `model` (read before the list).
  void prepare(Thruster<double, kSimMaxCurvePoints>& t) { t.model = ctx_.sc.thruster_model; }
  /// After a section is read. `thrusters`: a list needs its declared count, and a `model`
  /// given without a list (a scenario over its vehicle file) sets its keys on every
  /// thruster already listed, so no key of it is read without effect.
  template <class Sub>
  void complete(Sub& /*sub*/) {}
  template <class Setup, class Model, class Count>
  void complete(ThrusterSection<Setup, Model, Count>& t) {
    const Entry* list = find("list");
    const Entry* count = find("count");
    if (list && !count)
      ctx_.r.fail(line_, map_.join("count"), "required key missing (with `list`)");
    if (count && !list)
      ctx_.r.fail(*count,
                  "`count` declares the length of `list`, which this section does not give");
    if (list && t.count != t.setup.count)
      ctx_.r.fail(*list, "the list gives " + std::to_string(t.setup.count) +
                             " thrusters, `count` declares " + std::to_string(t.count));
    const Entry* model = find("model");
    if (model && !list)
      for (int i = 0; i < t.setup.count; ++i) {
        const std::string item = path_ + "setup.list[" + std::to_string(i) + "].model.";
        ReadVisitor each(ctx_, model->value, model->key, model->line, item);
        describeParams(t.setup[i].model, each);
        each.finish();
      }
  }
  void prepare(Trajectory<double>& tr) {
    // The type decides which keys follow: it must be there, and is read first.
    if (!find("type")) ctx_.r.fail(line_, map_.join("type"), "required key missing");
    tr = Trajectory<double>{};
  }
  template <class P>
  void prepare(ControllerSection<P>& section) {
    ControllerParams<double>& p = section.params;
    const ControllerKind kind = p.kind;
    if (const Entry* e = take("preset", false)) {
      const std::size_t i = choosePreset(*e, kControllerPresetNames);
      const ControllerPreset preset = kControllerPresetNames[i].value;
      if (!presetAppliesTo(preset, kind))
        ctx_.r.fail(*e, std::string("preset '") + kControllerPresetNames[i].name +
                            "' exists only for edlismc and dlismc");
      p = controllerPreset<double>(preset, kind);
    }
    p.kind = kind;  // the scenario-wide values follow once the whole file is read
  }
  /// The index of the entry's name in `names` (an array of names, or an EnumTable).
  template <class Names>
  std::size_t choosePreset(const Entry& e, const Names& names) {
    const std::string s = ctx_.r.string(e);
    std::string all;
    for (std::size_t i = 0; i < names.size(); ++i) {
      if (s == nameOf(names[i])) return i;
      all += (i ? ", " : "") + std::string(nameOf(names[i]));
    }
    ctx_.r.fail(e, "'" + s + "' is not one of: " + all);
  }
  static const char* nameOf(const char* name) { return name; }
  template <class Enum>
  static const char* nameOf(const EnumName<Enum>& entry) {
    return entry.name;
  }

  /// The length of a list entry, checked against the capacity of its array.
  std::size_t listSize(const Entry& e, std::size_t capacity, const char* what) const {
    if (!e.value.IsSequence()) ctx_.r.fail(e, std::string("expected a list of ") + what);
    if (e.value.size() > capacity)
      ctx_.r.fail(e, "at most " + std::to_string(capacity) + " entries, got " +
                         std::to_string(e.value.size()));
    return e.value.size();
  }
  /// The entry of a described key (nullptr when absent, an error when required).
  const Entry* take(const char* name, bool required) {
    allowed_.emplace_back(name);
    const Entry* e = map_.find(name);
    if (!e && required) ctx_.r.fail(line_, map_.join(name), "required key missing");
    return e;
  }
  void record(const char* name, const Entry& e) {
    ctx_.fields.add(path_ + name, Loc{e.line, e.key, ctx_.r.file()});
  }
  double checked(const YAML::Node& n, int line, const std::string& key,
                 const NumberSpec<double>& spec) const {
    const double v = ctx_.r.number(n, line, key);
    const auto fault = spec.check(v);
    if (fault != NumberSpec<double>::Fault::kNone)
      ctx_.r.fail(line, key, rangeMessage(spec, fault));
    return v;
  }

  ReadContext& ctx_;
  Map map_;
  std::string yaml_key_;
  int line_;
  std::string path_;
  std::vector<std::string> allowed_;
};

}  // namespace uuvtrack::sim::scenario_read
