// uuvtrack.sim: scenarios, the simulator's runs and Monte-Carlo studies, and the plant.
#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <memory>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "config/error_figures.hpp"
#include "config/scenario.hpp"
#include "output/run_files.hpp"
#include "params.hpp"
#include "plant/erk_plant.hpp"
#include "plant/plant.hpp"
#include "run/run.hpp"
#include "run/sim_controller.hpp"
#include "scenario_controller.hpp"
#include "studies/montecarlo.hpp"

namespace uuvtrack::python {

namespace {

using sim::Scenario;
using Vec6 = Vector6<double>;
using Vec12 = Vector12<double>;

/// nlohmann JSON -> Python objects, through the json module (keeps the key order).
py::object fromJson(const nlohmann::ordered_json& j) {
  const py::object loads = py::module_::import("json").attr("loads");
  return loads(j.dump(-1, ' ', false, nlohmann::ordered_json::error_handler_t::replace));
}

/// A scenario from a file path, a dict (with a scenario file's keys) or a Scenario. A dict is
/// read by the scenario reader as the JSON text of json.dumps(dict, indent=1), so messages
/// have the reader's form "<dict>:LINE: key 'a.b': message", LINE a line of that text.
Scenario scenarioOf(const py::object& source) {
  if (py::isinstance<Scenario>(source)) return source.cast<Scenario>();
  if (py::isinstance<py::dict>(source)) {
    const py::object dumps = py::module_::import("json").attr("dumps");
    std::string text;
    try {
      text = dumps(source, py::arg("indent") = 1).cast<std::string>();
    } catch (const py::error_already_set& e) {
      throw sim::ScenarioError(std::string("<dict>:1: key '(document)': not JSON-serialisable: ") +
                               e.what());
    }
    return sim::parseScenario(text, "<dict>");
  }
  if (py::isinstance<py::str>(source) || py::hasattr(source, "__fspath__")) {
    const std::string path = py::str(py::module_::import("os").attr("fspath")(source));
    return sim::loadScenario(path);
  }
  throw py::type_error("a scenario is a file path, a dict or a uuvtrack.sim.Scenario");
}

/// A controller given to run(): a kind name, a parameter dict or a uuvtrack.Controller's
/// params. Names take the scenario's parameters; the others replace that kind's entry. A
/// dict that carries a general vehicle replaces the controllers' model and their view of
/// the thrusters too (the plant keeps the scenario's: same count).
ControllerKind controllerOf(const py::object& controller, Scenario& sc) {
  if (py::isinstance<py::str>(controller))
    return kindFromName(controller.cast<std::string>(), "controller");
  py::object params = controller;
  if (py::hasattr(controller, "params") && !py::isinstance<py::dict>(controller))
    params = controller.attr("params");
  if (carriesGeneralVehicle(params)) {
    ControllerKind kind{};
    const Scenario from = controllerScenario(params, "controller", kind);
    if (sc.vehicle_model != sim::VehicleModelKind::kGeneral)
      throw ParameterError(
          "controller: key 'vehicle_model': the dict carries a general vehicle; the "
          "scenario's vehicle is the paper model");
    if (from.has_thrusters != sc.has_thrusters ||
        (sc.has_thrusters && from.thrusters.count != sc.thrusters.count))
      throw ParameterError("controller: key 'thrusters': the dict gives " +
                           std::to_string(from.has_thrusters ? from.thrusters.count : 0) +
                           " thrusters, the scenario's vehicle has " +
                           std::to_string(sc.has_thrusters ? sc.thrusters.count : 0));
    sc.general_controller_model = from.general_controller_model;
    if (sc.has_thrusters) {
      if (!sc.plant_thrusters) sc.plant_thrusters = sc.thrusters;  // the plant keeps its own
      sc.thrusters = from.thrusters;
      sc.thruster_model = from.thruster_model;
    }
    sc.controllers[static_cast<std::size_t>(kind)] = from.controller(kind);
    return kind;
  }
  const ControllerParams<double> p = controllerParamsFromDict(params, "controller");
  sc.controllers[static_cast<std::size_t>(p.kind)] = p;
  return p.kind;
}

/// json.dumps of a parameter dict: numpy arrays and scalars as their lists and numbers.
std::string dictJson(const py::handle& d, const std::string& origin) {
  const py::object dumps = py::module_::import("json").attr("dumps");
  const py::cpp_function plain([](const py::object& o) -> py::object {
    if (py::hasattr(o, "tolist")) return o.attr("tolist")();
    throw py::type_error("a " + typeName(o) + " is not a number, a name or a list");
  });
  try {
    return dumps(d, py::arg("indent") = 1, py::arg("default") = plain).cast<std::string>();
  } catch (const py::error_already_set& e) {
    throw ParameterError(origin +
                         ": key '(params)': not readable as a scenario section: " + e.what());
  }
}

/// A scenario reader's message "FILE:LINE: key 'K': message" for the document that
/// controllerScenario() makes, told in the dict's own keys: "ORIGIN: key 'K2': message".
[[noreturn]] void failAtDictKey(const sim::ScenarioError& e, const std::string& origin,
                                const std::string& section) {
  const std::string what = e.what();
  const std::string mark = ": key '";
  const std::size_t at = what.find(mark);
  const std::size_t close = at == std::string::npos ? at : what.find('\'', at + mark.size());
  if (close == std::string::npos) throw ParameterError(origin + ": " + what);
  std::string key = what.substr(at + mark.size(), close - at - mark.size());
  // `whole`: the key for `from` itself; `under`: the prefix of its members' keys.
  auto replacePrefix = [&key](const std::string& from, const std::string& whole,
                              const std::string& under) {
    if (key == from) {
      key = whole;
      return true;
    }
    if (key.compare(0, from.size() + 1, from + ".") != 0) return false;
    key = under + key.substr(from.size() + 1);
    return true;
  };
  if (!replacePrefix(section, "kind", "") &&
      !replacePrefix("general_vehicle", "controller_model", "controller_model."))
    replacePrefix("duration", "control_period", "control_period.");
  throw ParameterError(origin + ": key '" + key + what.substr(close));
}

}  // namespace

bool carriesGeneralVehicle(const py::handle& params) {
  if (!py::isinstance<py::dict>(params)) return false;
  const py::dict d = py::reinterpret_borrow<py::dict>(params);
  if (!d.contains("vehicle_model")) return false;
  const py::object model = d["vehicle_model"];
  return py::isinstance<py::str>(model) && model.cast<std::string>() == "general";
}

Scenario controllerScenario(const py::handle& params, const std::string& origin,
                            ControllerKind& kind) {
  const py::dict in = py::reinterpret_borrow<py::dict>(params);
  if (!in.contains("kind"))
    throw ParameterError(origin +
                         ": key 'kind': required key missing (one of edlismc, "
                         "dlismc, pid, dlpid)");
  const py::object kind_item = in["kind"];
  if (!py::isinstance<py::str>(kind_item))
    throw ParameterError(origin + ": key 'kind': expected a name (a string)");
  kind = kindFromName(kind_item.cast<std::string>());
  if (!in.contains("controller_model"))
    throw ParameterError(origin +
                         ": key 'controller_model': required key missing (the vehicle's "
                         "general model, with vehicle_model general)");
  // A scenario document around the dict: its vehicle as the simulated and the controllers'
  // one, a one-sample run on a set point, and its other keys as controllers.<kind>.
  const std::string section = std::string("controllers.") + controllerKindName(kind);
  py::dict doc, controller, controllers, trajectory;
  doc["name"] = "controller_params";
  trajectory["type"] = "setpoint";
  trajectory["pose"] = py::list(py::make_tuple(0, 0, 0, 0, 0, 0));
  for (const auto& item : in) {
    const std::string key = py::str(item.first);
    if (key == "kind" || key == "vehicle_model") continue;
    if (key == "controller_model") {
      doc["general_vehicle"] = item.second;
    } else if (key == "thrusters" || key == "thrust_limit") {
      doc[item.first] = item.second;
    } else if (key == "control_period") {
      doc["control_period"] = item.second;
      doc["duration"] = item.second;  // one sample: any period is a whole number of them
    } else {
      controller[item.first] = item.second;
    }
  }
  if (!doc.contains("duration")) doc["duration"] = Scenario{}.control_period;
  doc["trajectory"] = trajectory;
  doc["vehicle_model"] = "general";
  controllers[py::str(controllerKindName(kind))] = controller;
  doc["controllers"] = controllers;
  try {
    return sim::parseScenario(dictJson(doc, origin), origin);
  } catch (const sim::ScenarioError& e) {
    failAtDictKey(e, origin, section);
  }
}

py::dict scenarioControllerParams(const Scenario& sc, ControllerKind kind) {
  if (sc.vehicle_model != sim::VehicleModelKind::kGeneral)
    return controllerParamsToDict(sc.controller(kind));
  const nlohmann::ordered_json doc = sim::dumpScenarioJson(sc);
  py::dict d;
  d["kind"] = controllerKindName(kind);
  d["control_period"] = fromJson(doc["control_period"]);
  d["thrust_limit"] = fromJson(doc["thrust_limit"]);
  d["vehicle_model"] = "general";
  d["controller_model"] = fromJson(doc["controller_model"]);
  if (sc.has_thrusters) d["thrusters"] = fromJson(doc["thrusters"]);
  const py::dict own = fromJson(doc["controllers"][controllerKindName(kind)]);
  for (const auto& item : own) d[item.first] = item.second;
  return d;
}

namespace {

/// The columns of timeseries.csv under names a program can use: the CSV header's names
/// without their unit bracket ("sent_u[N]" -> "sent_u", unit "N"; "trig_u" -> unit "").
struct Columns {
  std::vector<std::string> names, units;
};

Columns columnsOf(const sim::RunResult& run) {
  const std::string header = sim::csvHeader(run.thruster_count, run.has_current);
  Columns c;
  for (std::size_t b = 0, e = 0; b <= header.size(); b = e + 1) {
    e = header.find(',', b);
    if (e == std::string::npos) e = header.size();
    const std::string column = header.substr(b, e - b);
    const std::size_t open = column.find('[');
    c.names.push_back(column.substr(0, open));
    c.units.push_back(open == std::string::npos
                          ? std::string()
                          : column.substr(open + 1, column.size() - open - 2));  // no ']'
  }
  return c;
}

/// The columns of timeseries.csv as numpy arrays, keyed by the names of columnsOf.
py::dict timeseries(const sim::RunResult& run) {
  const Columns names = columnsOf(run);
  const auto n = static_cast<py::ssize_t>(run.rows.size());
  std::vector<py::array_t<double>> cols;
  cols.reserve(names.names.size());
  for (std::size_t c = 0; c < names.names.size(); ++c) cols.emplace_back(n);
  std::vector<double*> data;
  data.reserve(cols.size());
  for (auto& col : cols) data.push_back(col.mutable_data());
  for (py::ssize_t k = 0; k < n; ++k) {
    std::size_t c = 0;  // the column table of timeseries.csv (sim::forEachColumn)
    sim::forEachColumn(run.rows[static_cast<std::size_t>(k)], run.thruster_count, run.has_current,
                       [&](double v, bool /*flag*/) { data[c++][k] = v; });
  }
  py::dict d;
  for (std::size_t c = 0; c < names.names.size(); ++c) d[py::str(names.names[c])] = cols[c];
  return d;
}

/// The unit of every column of timeseries(), in its order ("" for flags and sliding variables).
py::dict units(const sim::RunResult& run) {
  const Columns c = columnsOf(run);
  py::dict d;
  for (std::size_t i = 0; i < c.names.size(); ++i) d[py::str(c.names[i])] = c.units[i];
  return d;
}

/// The columns as one numpy structured array (float64 fields named as timeseries()), the
/// units in its dtype's metadata.
py::object records(const sim::RunResult& run) {
  const py::module_ np = py::module_::import("numpy");
  const py::dict cols = timeseries(run);
  py::list fields;
  for (const auto& item : cols) fields.append(py::make_tuple(item.first, "f8"));
  py::dict metadata;
  metadata["units"] = units(run);
  const py::object dtype = np.attr("dtype")(fields, py::arg("metadata") = metadata);
  py::object out = np.attr("empty")(run.rows.size(), dtype);
  for (const auto& item : cols) out[item.first] = item.second;
  return out;
}

/// A pandas DataFrame of the columns (units in .attrs["units"]) when pandas imports, else
/// records(run).
py::object dataframe(const sim::RunResult& run) {
  py::module_ pandas;
  try {
    pandas = py::module_::import("pandas");
  } catch (py::error_already_set& e) {
    if (!e.matches(PyExc_ImportError)) throw;
    return records(run);
  }
  py::object df = pandas.attr("DataFrame")(timeseries(run));
  df.attr("attrs")["units"] = units(run);
  return df;
}

/// A time for a message: "%.17g" keeps t0 and t1 apart when they differ by an ulp.
std::string fmtTime(double t) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", t);
  return buf;
}

/// One run: the scenario it ran on and its result.
struct PyRunResult {
  Scenario scenario;
  sim::RunResult run;
};

/// <uuvtrack.sim.Result scenario='scenario1' controller='edlismc' status='ok' t=0..99.9 s,
/// 1000 samples, final_max position=0.0123 m ..., events 1234/6000, claims met>; a failed
/// run: its time and the start of its message (failure_message has it whole).
std::string resultRepr(const PyRunResult& r) {
  const sim::RunResult& run = r.run;
  std::string s = "<uuvtrack.sim.Result scenario='" + run.scenario + "' controller='" +
                  run.controller + "' status='" + (run.ok ? "ok" : "failed") + "'";
  if (!run.rows.empty())
    s += " t=" + fmtNumber(run.rows.front().t) + ".." + fmtNumber(run.rows.back().t) + " s";
  s += ", " + std::to_string(run.rows.size()) + (run.rows.size() == 1 ? " sample" : " samples");
  if (!run.ok) {  // the figures of a run cut short say nothing; the message is in full below
    constexpr std::size_t kShown = 100;
    const std::string& m = run.failure_message;
    return s + ", failed at t=" + fmtNumber(run.failure_time) +
           " s: " + (m.size() > kShown ? m.substr(0, kShown) + "..." : m) + ">";
  }
  s += ", final_max";
  for (const sim::ErrorFigure f : sim::kAllErrorFigures) {
    const sim::ErrorFigureName& name = sim::errorFigureName(f);
    s += std::string(" ") + name.label + "=" + fmtNumber(run.errors[f].final_max) + " " + name.unit;
  }
  long events = 0;
  for (const int n : run.triggers) events += n;
  s += ", events " + std::to_string(events) + "/" + std::to_string(6 * run.rows.size());
  if (run.has_thrusters) {
    long commands = 0;
    for (int i = 0; i < run.thruster_count; ++i)
      commands += run.thruster_commands[static_cast<std::size_t>(i)];
    s += ", thruster commands " + std::to_string(commands) + "/" +
         std::to_string(static_cast<std::size_t>(run.thruster_count) * run.rows.size());
  }
  const nlohmann::ordered_json summary = sim::summaryJson(r.scenario, run);
  if (summary.contains("claims_met")) {
    const nlohmann::ordered_json& met = summary["claims_met"];
    std::string missed;
    for (const sim::ErrorFigureName& name : sim::kErrorFigureNames)
      if (met.contains(name.key) && !met[name.key].get<bool>())
        missed += (missed.empty() ? "" : ",") + std::string(name.label);
    s += missed.empty() ? ", claims met" : ", claims missed: " + missed;
  }
  return s + ">";
}

/// CvodePlant or ErkPlant, as the scenario's solver section chooses (as runScenario does),
/// with the scenario's vehicle model and current. tau is the generalised force: for a vehicle
/// with thrusters, B times the thrusts (the plant does not clip it; the thrusters' spin-up
/// lag of the simulator is not applied here).
class PyPlant {
 public:
  explicit PyPlant(const Scenario& sc)
      : name_(sc.name),
        eta0_(sc.eta0),
        nu0_(sc.nu0),
        current_(sc.current, sc.control_period, sc.duration) {
    const double limit =
        sc.has_thrusters ? std::numeric_limits<double>::infinity() : sc.thrust_limit;
    if (sc.solver.method == sim::SolverMethod::kErk) {
      erk_ = std::make_unique<sim::ErkPlant>(sim::plantVehicle(sc), sc.disturbance, sc.solver,
                                             sc.cos_theta_min, limit);
      erk_->setCurrent(&current_);
    } else {
      cvode_ = std::make_unique<sim::CvodePlant>(sim::plantVehicle(sc), sc.disturbance, sc.solver,
                                                 sc.cos_theta_min, limit);
      cvode_->setCurrent(&current_);
    }
  }

  Vec12 advance(double t0, double t1, const Vec6& tau, const Vec12& x0) {
    Vec12 x = x0;
    const sim::AdvanceResult r =
        erk_ ? erk_->advance(t0, t1, tau, x) : cvode_->advance(t0, t1, tau, x);
    if (!r.ok)
      throw std::runtime_error(r.message + " while integrating [" + std::to_string(t0) + ", " +
                               std::to_string(t1) + "] s");
    return x;
  }
  Vec12 derivative(double t, const Vec12& x, const Vec6& tau) const {
    return erk_ ? erk_->derivative(t, x, tau) : cvode_->derivative(t, x, tau);
  }
  py::dict stats() const {
    const sim::SolverStats& s = erk_ ? erk_->stats() : cvode_->stats();
    py::dict d;
    d["steps"] = s.steps;
    d["rhs_evals"] = s.rhs_evals;
    d["error_test_fails"] = s.error_test_fails;
    d["nonlinear_iters"] = s.nonlinear_iters;
    d["reinits"] = erk_ ? erk_->reinits() : cvode_->reinits();
    return d;
  }
  std::string repr() const {
    return "<uuvtrack.sim.Plant scenario='" + name_ + "' integrator='" +
           (erk_ ? "ARKODE ERKStep" : "CVODE") + "'>";
  }
  Vec12 initialState() const {
    Vec12 x;
    x << eta0_, nu0_;
    return x;
  }

 private:
  std::string name_;
  Vec6 eta0_, nu0_;
  sim::CurrentField current_;  // before the plants, which keep a pointer to it
  std::unique_ptr<sim::CvodePlant> cvode_;
  std::unique_ptr<sim::ErkPlant> erk_;
};

/// uuvtrack.sim.montecarlo's keyword arguments, read through MonteCarloConfig::describe:
/// every member is a keyword (None: its default). A value of the wrong type raises
/// MonteCarloConfigError naming the key, an unknown keyword TypeError; the ranges are
/// validateMonteCarlo's, which names the key too.
class MonteCarloKwargs {
 public:
  explicit MonteCarloKwargs(py::dict kwargs) : kwargs_(std::move(kwargs)) {}

  template <class Int>
  void integer(const char* name, Int& x, const NumberSpec<double>& /*spec*/, sim::EchoAs = {}) {
    const py::handle v = take(name);
    if (!v) return;
    if (py::isinstance<py::bool_>(v) || PyIndex_Check(v.ptr()) == 0)
      fail(name, "expected an integer, got " + typeName(v));
    const auto i = py::reinterpret_steal<py::object>(PyNumber_Index(v.ptr()));
    if constexpr (std::is_unsigned_v<Int>) {
      const unsigned long long u = PyLong_AsUnsignedLongLong(i.ptr());
      if (PyErr_Occurred() != nullptr || u > std::numeric_limits<Int>::max()) {
        PyErr_Clear();
        fail(name, "must be in [0, 2^64 - 1], got " + std::string(py::repr(v)));
      }
      x = static_cast<Int>(u);
    } else {
      int overflow = 0;
      const long long l = PyLong_AsLongLongAndOverflow(i.ptr(), &overflow);
      if (overflow != 0 || l < std::numeric_limits<Int>::min() ||
          l > std::numeric_limits<Int>::max())
        fail(name, "out of the range of an integer, got " + std::string(py::repr(v)));
      x = static_cast<Int>(l);
    }
  }
  void number(const char* name, double& x, const NumberSpec<double>& /*spec*/, sim::EchoAs = {}) {
    const py::handle v = take(name);
    if (v && !toDouble(v, x)) fail(name, "expected a number, got " + typeName(v));
  }
  void pair(const char* name, std::array<double, 2>& x, const NumberSpec<double>& /*spec*/,
            sim::EchoAs = {}) {
    const py::handle v = take(name);
    if (!v) return;
    if (py::isinstance<py::str>(v) || PySequence_Check(v.ptr()) == 0 || py::len(v) != 2)
      fail(name, "expected two numbers (position or linear, angle or angular)");
    const auto seq = py::reinterpret_borrow<py::sequence>(v);
    for (std::size_t i = 0; i < 2; ++i)
      if (!toDouble(seq[i], x[i]))
        fail(name, "[" + std::to_string(i) + "]: expected a number, got " + typeName(seq[i]));
  }
  template <std::size_t N>
  void kinds(const char* name, std::vector<ControllerKind>& kinds,
             const EnumTable<ControllerKind, N>& /*table*/, const char* /*doc*/, sim::EchoAs = {}) {
    const py::handle v = take(name);
    if (!v) return;
    std::vector<std::string> names;
    if (py::isinstance<py::str>(v)) {
      names.push_back(v.cast<std::string>());
    } else if (PySequence_Check(v.ptr()) != 0) {
      for (const py::handle item : py::reinterpret_borrow<py::sequence>(v)) {
        if (!py::isinstance<py::str>(item))
          fail(name, "expected controller names (strings), got " + typeName(item));
        names.push_back(item.cast<std::string>());
      }
    } else {
      fail(name, "expected a controller name or a list of names, got " + typeName(v));
    }
    std::string error;
    if (!sim::controllerKindsFromNames(names, kinds, error)) fail(name, error);
  }
  void flag(const char* name, bool& b, const char* /*doc*/, sim::EchoAs = {}) {
    const py::handle v = take(name);
    if (!v) return;
    if (!py::isinstance<py::bool_>(v)) fail(name, "expected True or False, got " + typeName(v));
    b = v.cast<bool>();
  }

  /// Every keyword must have been a member.
  void finish() const {
    for (const auto& item : kwargs_) {
      const std::string k = py::str(item.first);
      if (std::find(names_.begin(), names_.end(), k) != names_.end()) continue;
      std::string message = "montecarlo() got an unexpected keyword argument '" + k;
      message += "' (the options: ";
      for (const std::string& n : names_) {
        message += n;
        message += ", ";
      }
      message += "jobs)";
      throw py::type_error(message);
    }
  }

 private:
  py::handle take(const char* name) {
    names_.emplace_back(name);
    if (!kwargs_.contains(name)) return py::handle();
    const py::handle v = kwargs_[name];
    return v.is_none() ? py::handle() : v;
  }
  [[noreturn]] static void fail(const char* name, const std::string& message) {
    throw sim::MonteCarloConfigError(std::string("montecarlo: ") + name + ": " + message);
  }
  py::dict kwargs_;
  std::vector<std::string> names_;
};

/// A MonteCarloConfig as the dict of its keywords (montecarlo_defaults()).
class MonteCarloDict {
 public:
  py::dict out;
  template <class Int>
  void integer(const char* name, const Int& x, const NumberSpec<double>& /*spec*/,
               sim::EchoAs = {}) {
    out[name] = x;
  }
  void number(const char* name, const double& x, const NumberSpec<double>& /*spec*/,
              sim::EchoAs = {}) {
    out[name] = x;
  }
  void pair(const char* name, const std::array<double, 2>& x, const NumberSpec<double>& /*spec*/,
            sim::EchoAs = {}) {
    py::list l;
    l.append(x[0]);
    l.append(x[1]);
    out[name] = l;
  }
  template <std::size_t N>
  void kinds(const char* name, const std::vector<ControllerKind>& kinds,
             const EnumTable<ControllerKind, N>& /*table*/, const char* /*doc*/, sim::EchoAs = {}) {
    py::list l;
    for (ControllerKind k : kinds) l.append(controllerKindName(k));
    out[name] = l;
  }
  void flag(const char* name, const bool& b, const char* /*doc*/, sim::EchoAs = {}) {
    out[name] = b;
  }
};

/// montecarlo's docstring: its signature (inspect.signature reads it) and one line per
/// keyword, all from the description.
std::string monteCarloDoc() {
  const std::vector<sim::MonteCarloOptionInfo> options = sim::monteCarloOptions();
  std::string signature = "montecarlo(scenario, *, jobs=1";
  std::string lines;
  for (const sim::MonteCarloOptionInfo& o : options) {
    signature += ", " + o.name + "=" + o.python;
    lines += "  " + o.name + " (" + o.option + "): " + o.help + "\n";
  }
  return signature +
         ")\n--\n\nA Monte-Carlo study, as `uuvsim montecarlo` (the same options, seeds and "
         "output document, as a dict: config, summary, records). scenario: a file path, a dict "
         "or a Scenario; jobs: threads (1 .. 256, more are clamped; a thread the system will not "
         "start is done without). The keywords (None: the default; "
         "montecarlo_defaults() has them all):\n" +
         lines +
         "A bad value, or a study whose records would not fit in memory, raises "
         "MonteCarloConfigError (a ValueError) naming the keyword before any run; an unknown "
         "keyword TypeError.";
}

}  // namespace

void bindSim(py::module_& s) {
  py::register_exception<sim::ScenarioError>(s, "ScenarioError", PyExc_ValueError);
  py::register_exception<sim::MonteCarloConfigError>(s, "MonteCarloConfigError", PyExc_ValueError);
  // An output path that is not ours to replace is bad input; a failed write stays RuntimeError.
  py::register_exception<sim::OutputPathError>(s, "OutputPathError", PyExc_ValueError);

  py::class_<Scenario>(s, "Scenario", "A scenario file, read and validated (load(file_or_dict)).")
      .def_readonly("file", &Scenario::file)
      .def_readonly("name", &Scenario::name)
      .def_readonly("description", &Scenario::description)
      .def_readonly("duration", &Scenario::duration, "[s]")
      .def_readonly("control_period", &Scenario::control_period, "[s]")
      .def_readonly("samples", &Scenario::samples)
      .def_readonly("thrust_limit", &Scenario::thrust_limit, "[N, N m]")
      .def_readonly("eta0", &Scenario::eta0, "eta(0) [m, rad]")
      .def_readonly("nu0", &Scenario::nu0, "nu(0) [m/s, rad/s]")
      .def(
          "reference",
          [](const Scenario& sc, const py::object& t) {
            return sc.trajectory.evaluate(realNumber(t, "Scenario.reference", "t"));
          },
          py::arg("t"), "The reference eta_d, eta_d_dot, eta_d_ddot at t [s].")
      .def(
          "disturbance",
          [](const Scenario& sc, const py::object& t) {
            return Vec6(sc.disturbance.evaluate(realNumber(t, "Scenario.disturbance", "t")));
          },
          py::arg("t"), "tau_d(t) [N, N m]")
      .def(
          "controller_params",
          [](const Scenario& sc, const std::string& kind) {
            return scenarioControllerParams(sc, kindFromName(kind));
          },
          py::arg("kind"),
          "The scenario's parameters of one controller, as Controller() takes them. For "
          "vehicle_model general the dict carries the vehicle too (vehicle_model, "
          "controller_model and, with thrusters, thrusters, as in the scenario file), and "
          "Controller(dict) is the simulator's controller of that vehicle.")
      .def(
          "vehicle",
          [](const Scenario& sc) {
            return sc.vehicle_model == sim::VehicleModelKind::kGeneral ? toDict(sc.general_plant)
                                                                       : toDict(sc.plant);
          },
          "The simulated vehicle's parameters (Model(params) or, for vehicle_model general, "
          "GeneralModel(params) takes them).")
      .def(
          "to_dict", [](const Scenario& sc) { return fromJson(sim::dumpScenarioJson(sc)); },
          "Every value of the scenario (defaults filled in) with the file's keys; load() reads "
          "it back.")
      .def("__repr__",
           [](const Scenario& sc) { return "<uuvtrack.sim.Scenario '" + sc.name + "'>"; });

  s.def("load", &scenarioOf, py::arg("scenario"),
        "Reads a scenario: a file path or a dict with a scenario file's keys. Raises "
        "ScenarioError with the simulator's message (file, line, key).");

  py::class_<PyRunResult>(s, "Result", "One run of the simulator.")
      .def_property_readonly(
          "summary",
          [](const PyRunResult& r) { return fromJson(sim::summaryJson(r.scenario, r.run)); },
          "The content of summary.json as a dict.")
      .def_property_readonly(
          "timeseries", [](const PyRunResult& r) { return timeseries(r.run); },
          "The columns of timeseries.csv as numpy arrays, in its order, keyed by the header's "
          "names without the unit bracket (\"x\", \"sent_u\", \"u1\"; the units: units).")
      .def_property_readonly(
          "units", [](const PyRunResult& r) { return units(r.run); },
          "The unit of every column of timeseries, by name (\"m\", \"rad/s\", \"N\", "
          "\"Nm\"; \"\" for the 0/1 event flags and the sliding variables).")
      .def(
          "to_records", [](const PyRunResult& r) { return records(r.run); },
          "The columns as a numpy structured array (one float64 field per column of "
          "timeseries, same names); the units in dtype.metadata['units'].")
      .def(
          "to_dataframe", [](const PyRunResult& r) { return dataframe(r.run); },
          "The columns as a pandas DataFrame (units in .attrs['units']) when pandas can be "
          "imported, else as to_records(): a numpy structured array.")
      .def_property_readonly("ok", [](const PyRunResult& r) { return r.run.ok; })
      .def_property_readonly("failure_message",
                             [](const PyRunResult& r) { return r.run.failure_message; })
      .def(
          "write",
          [](const PyRunResult& r, const std::string& dir) {
            sim::writeRunFiles(r.scenario, r.run, dir);
          },
          py::arg("dir"),
          "Writes timeseries.csv and summary.json into dir, each through a temporary file and a "
          "rename. Raises OutputPathError (a ValueError) when dir or a file's name is not a "
          "folder or a regular file, RuntimeError naming the file when a write fails (the "
          "older file stays).")
      .def("__repr__", &resultRepr);

  s.def(
      "run",
      [](const py::object& scenario, const py::object& controller, bool fast_solver) {
        auto r = std::make_unique<PyRunResult>();
        r->scenario = scenarioOf(scenario);
        if (fast_solver) r->scenario.solver = sim::fastSolverOptions(r->scenario.solver);
        const ControllerKind kind = controllerOf(controller, r->scenario);
        {
          py::gil_scoped_release release;
          r->run = sim::runScenario(r->scenario, kind);
        }
        return r;
      },
      py::arg("scenario"), py::arg("controller") = "edlismc", py::arg("fast_solver") = false,
      "One closed-loop run, as `uuvsim run` (fast_solver: as --solver fast). scenario: a file "
      "path, a dict or a Scenario; controller: a kind name (the scenario's parameters), a "
      "parameter dict or a uuvtrack.Controller (its parameters).");

  {
    // The signature is the first line of the generated docstring.
    py::options options;
    options.disable_function_signatures();
    s.def(
        "montecarlo",
        [](const py::object& scenario, int jobs, const py::kwargs& kwargs) {
          const Scenario sc = scenarioOf(scenario);
          sim::MonteCarloConfig c;
          MonteCarloKwargs reader(kwargs);
          describeParams(c, reader);
          reader.finish();
          nlohmann::ordered_json doc;
          {
            py::gil_scoped_release release;
            doc = sim::runMonteCarlo(sc, c, sim::Shard{}, jobs, false);
          }
          return fromJson(doc);
        },
        py::arg("scenario"), py::kw_only(), py::arg("jobs") = 1, monteCarloDoc().c_str());
  }
  s.def(
      "montecarlo_defaults",
      [] {
        const sim::MonteCarloConfig defaults;
        MonteCarloDict d;
        describeParams(defaults, d);
        return d.out;
      },
      "The keywords of montecarlo() with their defaults (one per member of the study's "
      "description), as a dict.");

  py::class_<PyScenarioController>(
      s, "Controller",
      "The controller the simulator runs on a scenario's vehicle: for a vehicle with "
      "thrusters the thruster controller (allocation, per-thruster or per-DoF gate).")
      .def(py::init([](const py::object& scenario, const std::string& kind) {
             return std::make_unique<PyScenarioController>(
                 scenarioOf(scenario), kindFromName(kind, "kind"), "sim.Controller");
           }),
           py::arg("scenario"), py::arg("kind") = "edlismc")
      .def(
          "update",
          [](PyScenarioController& c, const py::object& t, const py::object& eta,
             const py::object& nu, const py::object& reference) {
            const char* f = "sim.Controller.update";
            return c.update(realNumber(t, f, "t"), vec6(eta, f, "eta", NonFinite::kAllow),
                            vec6(nu, f, "nu", NonFinite::kAllow),
                            referenceOf(reference, f, "reference"));
          },
          py::arg("t"), py::arg("eta"), py::arg("nu"), py::arg("reference"),
          "One control period; returns tau_sent [N, N m] (B u_sent with thrusters), to be "
          "held until the next call (Plant.advance takes it). A NaN or infinite measurement "
          "is rejected by the law, as in uuvtrack.Controller.update.")
      .def_property_readonly("status", &PyScenarioController::status,
                             "The latest update(), the shape of uuvtrack.Controller.status: "
                             "tau_computed, tau_sent, nu_d, sliding variables, trigger and "
                             "saturation flags, per-DoF event counts and intervals (with "
                             "thrusters an event is a change of B u_sent).")
      .def_property_readonly("thrusters", &PyScenarioController::thrusters,
                             "u_computed, u_sent [N], tau_sent, sent, saturated, commands per "
                             "thruster; None without thrusters.")
      .def("set_thruster_health", &PyScenarioController::setThrusterHealth, py::arg("index"),
           py::arg("fraction"),
           "Tells the controller of a thruster fault (Controller::setThrusterHealth): thruster "
           "`index` (0-based) now gives `fraction` in [0, 1] of its commanded thrust (0: dead; "
           "a dead thruster is sent no further command). The allocation redistributes over "
           "the thrusters that remain. Returns whether they still produce every actuated DoF. "
           "ValueError for an index outside the vehicle's thrusters (every index without "
           "thrusters) or a fraction outside [0, 1] or not finite.")
      .def_property_readonly(
          "kind",
          [](const PyScenarioController& c) { return std::string(controllerKindName(c.kind())); })
      .def("__repr__", [](const PyScenarioController& c) {
        return "<uuvtrack.sim.Controller kind='" + std::string(controllerKindName(c.kind())) +
               "' thrusters=" + std::to_string(c.thrusterCount()) + ">";
      });

  py::class_<PyPlant>(s, "Plant",
                      "The simulator's plant of a scenario: vehicle, disturbance, thrust limit "
                      "and integrator (CVODE or ARKODE ERKStep, per the solver section).")
      .def(py::init([](const py::object& scenario) {
             return std::make_unique<PyPlant>(scenarioOf(scenario));
           }),
           py::arg("scenario"))
      .def(
          "advance",
          [](PyPlant& p, const py::object& t0_in, const py::object& t1_in, const py::object& tau,
             const py::object& x) {
            const char* f = "Plant.advance";
            const double t0 = realNumber(t0_in, f, "t0"), t1 = realNumber(t1_in, f, "t1");
            if (!(t1 > t0))
              throw py::value_error(std::string(f) + ": t1: must be > t0 (" + fmtTime(t0) +
                                    " s), got " + fmtTime(t1) + " s: the plant steps forward");
            return p.advance(t0, t1, vec6(tau, f, "tau"), realVector<12>(x, f, "x"));
          },
          py::arg("t0"), py::arg("t1"), py::arg("tau"), py::arg("x"),
          "Integrates x = [eta; nu] from t0 to t1 > t0 with tau [N, N m] held (clipped to the "
          "thrust limit); returns x(t1). Raises ValueError for a zero or backward step or a "
          "non-finite input, RuntimeError on a numerical failure.")
      .def(
          "derivative",
          [](const PyPlant& p, const py::object& t, const py::object& x, const py::object& tau) {
            const char* f = "Plant.derivative";
            return p.derivative(realNumber(t, f, "t"), realVector<12>(x, f, "x"),
                                vec6(tau, f, "tau"));
          },
          py::arg("t"), py::arg("x"), py::arg("tau"), "dx/dt at t")
      .def_property_readonly("initial_state", &PyPlant::initialState, "[eta(0); nu(0)]")
      .def_property_readonly("stats", &PyPlant::stats, "Integrator counters so far")
      .def("__repr__", &PyPlant::repr);
}

}  // namespace uuvtrack::python
