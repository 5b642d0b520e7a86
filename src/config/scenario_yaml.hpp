#pragma once
/// \file
/// Internal to src/config/ (the scenario reader's files): the YAML layer under the reader,
/// messages of the form "FILE:LINE: key 'K': message", numbers (with multiples of pi),
/// the unique keys of a mapping and the line each field was set at. Not a public header.
#include <cmath>
#include <cstddef>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "config/scenario.hpp"

namespace uuvtrack::sim::scenario_read {

/// A message safe to print: control and non-ASCII bytes as \xNN, at most 300 characters
/// (a fuzzed or binary file must not write raw bytes or megabytes to the terminal).
std::string printable(const std::string& s);

/// %g.
std::string fmt(double v);

/// Where a value came from, for messages (file: the vehicle file, or empty for the
/// scenario file itself).
struct Loc {
  int line = 1;
  std::string key;
  std::string file;
};

/// One key: value pair of a YAML mapping.
struct Entry {
  std::string key;  ///< full dotted path, e.g. "controllers.edlismc.location.alpha1"
  int line = 1;     ///< 1-based line of the key
  YAML::Node value;
};

/// The values of one file (the scenario or its vehicle file) and its messages: fail()
/// throws ScenarioError("FILE:LINE: key 'K': message").
class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(int line, const std::string& key, const std::string& msg) const {
    throw ScenarioError(file_ + ":" + std::to_string(line) + ": key '" + printable(key) +
                        "': " + printable(msg));
  }
  [[noreturn]] void fail(const Entry& e, const std::string& msg) const { fail(e.line, e.key, msg); }

  static int lineOf(const YAML::Node& n) { return n.Mark().line + 1; }

  /// A number: a YAML scalar holding a decimal, or a multiple of pi ("0.025*pi", "-pi/2").
  double number(const YAML::Node& n, int line, const std::string& key) const {
    if (!n.IsScalar()) fail(line, key, "expected a number");
    const std::string& s = n.Scalar();
    double value = 0;
    if (!parseNumber(s, value)) fail(line, key, "expected a number, got '" + s + "'");
    if (!std::isfinite(value)) fail(line, key, "must be finite, got '" + s + "'");
    if (std::abs(value) > kMaxMagnitude)
      fail(line, key, "absurd magnitude " + fmt(value) + " (limit " + fmt(kMaxMagnitude) + ")");
    return value;
  }
  double number(const Entry& e) const { return number(e.value, e.line, e.key); }

  bool boolean(const Entry& e) const {
    bool b = false;
    if (!e.value.IsScalar() || !YAML::convert<bool>::decode(e.value, b))
      fail(e, "expected true or false");
    return b;
  }

  std::string string(const Entry& e) const {
    if (!e.value.IsScalar()) fail(e, "expected a string");
    return e.value.Scalar();
  }

  const std::string& file() const { return file_; }

 private:
  /// A decimal (YAML .nan and .inf included), or [sign][coefficient][*]pi[/denominator].
  static bool parseNumber(const std::string& text, double& out);
  /// An unsigned decimal at s[i]: (digits[.digits*] | .digits)([eE][+-]digits)?; advances i.
  static bool scanDecimal(const std::string& s, std::size_t& i, double& out);
  static std::string trim(const std::string& s);

  std::string file_;
};

/// The key: value pairs of one YAML mapping, unique. Which keys are allowed is known only
/// after the section's description has been walked (ReadVisitor::finish()).
class Map {
 public:
  Map(const Reader& r, const YAML::Node& node, const std::string& path, int line) : path_(path) {
    if (!node.IsMap())
      r.fail(line, path.empty() ? "(document)" : path, "expected a mapping of keys");
    for (auto it = node.begin(); it != node.end(); ++it) {
      const int kline = Reader::lineOf(it->first);
      if (!it->first.IsScalar()) r.fail(kline, path, "keys must be plain names");
      const std::string full = join(it->first.Scalar());
      for (const Entry& e : entries_)
        if (e.key == full)
          r.fail(kline, full, "duplicate key (first on line " + std::to_string(e.line) + ")");
      entries_.push_back(Entry{full, kline, it->second});
    }
  }

  const Entry* find(const std::string& key) const {
    const std::string full = join(key);
    for (const Entry& e : entries_)
      if (e.key == full) return &e;
    return nullptr;
  }
  std::string join(const std::string& k) const { return path_.empty() ? k : path_ + "." + k; }
  const std::vector<Entry>& entries() const { return entries_; }

 private:
  std::string path_;
  std::vector<Entry> entries_;
};

/// Maps the field paths of the descriptions (as validate() names them) back to the YAML
/// node that set them.
class FieldMap {
 public:
  void add(const std::string& field, const Loc& loc) { locs_[field] = loc; }
  /// Finds the node for (field, index): the element when it has its own line, else the key.
  const Loc* find(const std::string& field, int index) const {
    if (index >= 0) {
      auto it = locs_.find(field + "[" + std::to_string(index) + "]");
      if (it != locs_.end()) return &it->second;
    }
    auto it = locs_.find(field);
    return it != locs_.end() ? &it->second : nullptr;
  }

 private:
  std::map<std::string, Loc> locs_;
};

/// A failed validate(): the message at the line that set the field, or at the section's
/// line when the value came from a default or a preset.
[[noreturn]] void failValidation(const Reader& r, const ValidationResult& v, const FieldMap& fields,
                                 const std::string& path_prefix, const Loc& section);

/// Everything the reader knows beside the YAML: the scenario read so far (for the values a
/// controller takes from the scenario) and where each field was set.
struct ReadContext {
  const Reader& r;
  Scenario& sc;
  FieldMap& fields;
};

/// Parses YAML text. Messages keep the "FILE:LINE: key 'K': message" form; problems of the
/// whole document use the key '(document)'.
YAML::Node loadYaml(const std::string& text, const std::string& file);

}  // namespace uuvtrack::sim::scenario_read
