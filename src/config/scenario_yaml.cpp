// The YAML layer of the scenario reader: printable messages, the number syntax (decimals
// and multiples of pi), the loading of a document and the message of a failed validate()
// at the line that set the field.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include <yaml-cpp/yaml.h>

#include "config/scenario.hpp"
#include "config/scenario_yaml.hpp"

namespace uuvtrack::sim::scenario_read {

namespace {

constexpr double kPi = 3.14159265358979323846;

}  // namespace

std::string printable(const std::string& s) {
  std::string out;
  for (const char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    if (c >= 0x20 && c < 0x7f) {
      out += ch;
    } else {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02x", static_cast<unsigned>(c));
      out += buf;
    }
    if (out.size() > 300) return out + "...";
  }
  return out;
}

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

bool Reader::parseNumber(const std::string& text, double& out) {
  // Plain number (strtod also accepts nan/inf, which number() then rejects as non-finite).
  const std::string s = trim(text);
  if (s.empty()) return false;
  if (s == ".nan" || s == ".NaN" || s == ".NAN") {
    out = std::nan("");
    return true;
  }
  if (s == ".inf" || s == "+.inf" || s == ".Inf" || s == "+.Inf") {
    out = HUGE_VAL;
    return true;
  }
  if (s == "-.inf" || s == "-.Inf") {
    out = -HUGE_VAL;
    return true;
  }
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (end && *end == '\0' && end != s.c_str()) {
    out = v;
    return true;
  }
  // Multiples of pi: [sign][coefficient][*]pi[/denominator], scanned by hand (no
  // std::regex: libstdc++'s recurses per character and trips GCC 12's
  // -Wmaybe-uninitialized under the sanitizers).
  std::size_t i = 0;
  auto spaces = [&] {
    while (i < s.size() && (s[i] == ' ' || s[i] == '\t')) ++i;
  };
  bool negative = false;
  if (i < s.size() && (s[i] == '+' || s[i] == '-')) negative = s[i++] == '-';
  spaces();
  double value = kPi;
  double coefficient = 0;
  if (scanDecimal(s, i, coefficient)) value *= coefficient;
  spaces();
  if (i < s.size() && s[i] == '*') ++i;
  spaces();
  if (s.compare(i, 2, "pi") != 0) return false;
  i += 2;
  spaces();
  if (i < s.size() && s[i] == '/') {
    ++i;
    spaces();
    double den = 0;
    if (!scanDecimal(s, i, den) || den == 0) return false;
    value /= den;
  }
  if (i != s.size()) return false;
  out = negative ? -value : value;
  return true;
}
bool Reader::scanDecimal(const std::string& s, std::size_t& i, double& out) {
  auto digit = [&](std::size_t k) { return k < s.size() && s[k] >= '0' && s[k] <= '9'; };
  std::size_t k = i;
  bool any = false;
  while (digit(k)) ++k, any = true;
  if (k < s.size() && s[k] == '.') {
    ++k;
    while (digit(k)) ++k, any = true;
  }
  if (!any) return false;
  if (k < s.size() && (s[k] == 'e' || s[k] == 'E')) {
    std::size_t e = k + 1;
    if (e < s.size() && (s[e] == '+' || s[e] == '-')) ++e;
    if (digit(e)) {
      while (digit(e)) ++e;
      k = e;
    }
  }
  out = std::strtod(s.substr(i, k - i).c_str(), nullptr);
  i = k;
  return true;
}
std::string Reader::trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t");
  return s.substr(b, e - b + 1);
}

[[noreturn]] void failValidation(const Reader& r, const ValidationResult& v, const FieldMap& fields,
                                 const std::string& path_prefix, const Loc& section) {
  const std::string field = path_prefix + v.field;
  const std::string msg = v.message ? v.message : "invalid";
  const std::string element = v.index >= 0 ? "[" + std::to_string(v.index) + "]" : "";
  if (const Loc* loc = fields.find(field, v.index)) {
    const bool has_element = loc->key.find('[') != std::string::npos;
    const Reader in_file(loc->file.empty() ? r.file() : loc->file);  // a vehicle file's value
    in_file.fail(loc->line, has_element ? loc->key : loc->key + element, msg);
  }
  r.fail(section.line, section.key, field + element + " (not set in this file): " + msg);
}

YAML::Node loadYaml(const std::string& text, const std::string& file) {
  auto lineOf = [](const YAML::Mark& mark) { return std::to_string(std::max(mark.line, 0) + 1); };
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ScenarioError(file + ":" + lineOf(e.mark) +
                        ": key '(document)': YAML syntax error: " + printable(e.msg));
  } catch (const std::exception& e) {
    throw ScenarioError(file + ":1: key '(document)': YAML reader failed: " + printable(e.what()));
  }
  if (!root.IsDefined() || root.IsNull())
    throw ScenarioError(file + ":1: key '(document)': the file is empty");
  return root;
}

}  // namespace uuvtrack::sim::scenario_read
