#include "params.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace uuvtrack::python {

namespace {

using sim::kMaxMagnitude;  // the scenario files' bound on any number

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

}  // namespace

bool toDouble(const py::handle& value, double& out) {
  if (py::isinstance<py::bool_>(value) || py::isinstance<py::str>(value) ||
      PyNumber_Check(value.ptr()) == 0)
    return false;
  const double v = PyFloat_AsDouble(value.ptr());
  if (v == -1.0 && PyErr_Occurred() != nullptr) {
    PyErr_Clear();
    return false;
  }
  out = v;
  return true;
}

std::string typeName(const py::handle& value) {
  return py::str(py::type::handle_of(value).attr("__name__"));
}

DictReader::DictReader(const std::string& origin, const py::handle& dict, std::string key_prefix,
                       std::string field_prefix, FieldKeys& fields)
    : origin_(origin),
      key_prefix_(std::move(key_prefix)),
      field_prefix_(std::move(field_prefix)),
      fields_(fields) {
  if (!py::isinstance<py::dict>(dict))
    fail(key_prefix_.empty() ? "(params)" : key_prefix_, "expected a dict of keys");
  dict_ = py::reinterpret_borrow<py::dict>(dict);
  for (const auto& item : dict_)
    if (!py::isinstance<py::str>(item.first))
      fail(key_prefix_.empty() ? "(params)" : key_prefix_, "keys must be strings");
}

void DictReader::fail(const std::string& key, const std::string& message) const {
  throw ParameterError(origin_ + ": key '" + key + "': " + message);
}

std::string DictReader::key(const char* name) const {
  return key_prefix_.empty() ? std::string(name) : key_prefix_ + "." + name;
}

py::handle DictReader::take(const char* name) {
  allowed_.emplace_back(name);
  if (!dict_.contains(name)) return py::handle();
  return dict_[name];
}

void DictReader::finish() const {
  for (const auto& item : dict_) {
    const std::string k = item.first.cast<std::string>();
    if (std::find(allowed_.begin(), allowed_.end(), k) != allowed_.end()) continue;
    std::string list;
    for (const std::string& a : allowed_) list += (list.empty() ? "" : ", ") + a;
    fail(key(k.c_str()), "unknown key (allowed here: " + list + ")");
  }
}

double DictReader::checked(const py::handle& value, const std::string& key,
                           const NumberSpec<double>& spec) const {
  double v = 0;
  if (!toDouble(value, v)) fail(key, "expected a number, got " + typeName(value));
  if (!std::isfinite(v)) fail(key, "must be finite");
  if (std::abs(v) > kMaxMagnitude)
    fail(key, "absurd magnitude " + fmt(v) + " (limit " + fmt(kMaxMagnitude) + ")");
  const auto fault = spec.check(v);
  if (fault != NumberSpec<double>::Fault::kNone) fail(key, sim::rangeMessage(spec, fault));
  return v;
}

void DictReader::number(const char* name, double& x, const NumberSpec<double>& spec) {
  const py::handle item = take(name);
  if (!item) {
    if (spec.required) fail(key(name), "required key missing");
    return;
  }
  x = checked(item, key(name), spec);
  record(name);
}

void DictReader::integer(const char* name, long& x, const NumberSpec<double>& spec) {
  const py::handle item = take(name);
  if (!item) {
    if (spec.required) fail(key(name), "required key missing");
    return;
  }
  const double v = checked(item, key(name), spec);
  if (v != std::floor(v)) fail(key(name), "must be an integer");
  x = static_cast<long>(v);
  record(name);
}

void DictReader::vector(const char* name, Vector6<double>& x, const NumberSpec<double>& spec) {
  const py::handle item = take(name);
  if (!item) {
    if (spec.required) fail(key(name), "required key missing");
    return;
  }
  record(name);
  double scalar = 0;
  if (toDouble(item, scalar) && !py::isinstance<py::sequence>(item)) {
    if (!spec.broadcast) fail(key(name), "expected a list of 6 numbers");
    x.setConstant(checked(item, key(name), spec));
    return;
  }
  if (py::isinstance<py::str>(item) || PySequence_Check(item.ptr()) == 0)
    fail(key(name), spec.broadcast ? "expected a number or a list of 6 numbers"
                                   : "expected a list of 6 numbers");
  const py::sequence seq = py::reinterpret_borrow<py::sequence>(item);
  if (seq.size() != 6) fail(key(name), "expected 6 values, got " + std::to_string(seq.size()));
  for (std::size_t i = 0; i < 6; ++i)
    x(static_cast<Eigen::Index>(i)) =
        checked(seq[i], key(name) + "[" + std::to_string(i) + "]", spec);
}

void DictReader::flag(const char* name, bool& b, const char* /*doc*/) {
  const py::handle item = take(name);
  if (!item) return;
  if (!py::isinstance<py::bool_>(item)) fail(key(name), "expected true or false (a bool)");
  b = item.cast<bool>();
  record(name);
}

void DictReader::text(const char* name, std::string& s, const char* /*doc*/) {
  const py::handle item = take(name);
  if (!item) return;
  if (!py::isinstance<py::str>(item)) fail(key(name), "expected a string");
  s = item.cast<std::string>();
  record(name);
}

void DictWriter::vector(const char* name, const Vector6<double>& x,
                        const NumberSpec<double>& /*spec*/) {
  py::list l;
  for (int i = 0; i < 6; ++i) l.append(x(i));
  out_[name] = l;
}

void failValidation(const std::string& origin, const ValidationResult& v, const FieldKeys& fields,
                    const std::string& field_prefix) {
  const std::string field = field_prefix + v.field;
  const std::string msg = v.message != nullptr ? v.message : "invalid";
  const std::string element = v.index >= 0 ? "[" + std::to_string(v.index) + "]" : "";
  if (const std::string* k = fields.find(field))
    throw ParameterError(origin + ": key '" + *k + element + "': " + msg);
  throw ParameterError(origin + ": key '" + field + element + "' (not set: its default): " + msg);
}

}  // namespace uuvtrack::python
