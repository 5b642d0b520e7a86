// The scenario reader's top level: the document (its vehicle file first, then its own
// keys through the descriptions), the defaults that depend on the file, the order of the
// validations, and parseScenario / loadScenario.
#include "config/scenario.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <initializer_list>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "config/input_file.hpp"
#include "config/scenario_checks.hpp"
#include "config/scenario_visitor.hpp"
#include "config/scenario_yaml.hpp"
#include "uuvtrack/control/controller.hpp"

namespace uuvtrack::sim {

Vec6 Disturbance::evaluate(double t) const {
  Vec6 d;
  for (int i = 0; i < 6; ++i) d(i) = amplitude(i) * std::sin(omega(i) * t + phase(i));
  return d;
}

namespace scenario_read {

namespace {

/// The values every controller takes from the scenario: its kind (the section it is in),
/// the control period, the one thrust limit and the controllers' model of the vehicle.
void applyScenarioWide(ControllerParams<double>& p, ControllerKind kind, const Scenario& sc) {
  p.kind = kind;
  p.period = sc.control_period;
  p.tau_max = sc.thrust_limit;
  p.model = sc.controller_model;
}

/// The keys a vehicle file may hold: the vehicle part of a scenario (same names, same
/// descriptions), and free text.
struct VehicleFile {
  using Scalar = double;
  Scenario& sc;
  std::string description;

  template <class Self, class V>
  static void describe(Self& f, V& v) {
    v.text(UUVTRACK_NVP(f, description), "free text (the vehicle and its sources)");
    v.choice(UUVTRACK_NVP(f.sc, vehicle_model), kVehicleModelNames,
             "the model of the plant and of the controllers");
    v.section("vehicle", f.sc.plant, "the paper model's parameters");
    v.section("general_vehicle", f.sc.general_plant, "the general model's parameters");
    ThrusterSection<SimThrusterSetup, SimThrusterModel, long> thrusters{
        f.sc.thrusters, f.sc.thruster_model, f.sc.thruster_count};
    v.section("thrusters", thrusters, "the thrusters and their allocation");
    // The gains tuned for this vehicle: the defaults of every scenario that names the file.
    const bool per_thruster =
        f.sc.thrusters.count > 0 && f.sc.thrusters.trigger == ThrusterTrigger::kPerThruster;
    ControllerSet<std::array<ControllerParams<double>, 4>> set{f.sc.controllers, !per_thruster};
    v.section("controllers", set, "the controller sets tuned for this vehicle");
  }
};

/// Reads the scenario's `vehicle_file` (relative to the scenario's folder) into sc, before
/// the scenario's own keys. Its messages name the vehicle file and its lines.
void readVehicleFile(const Reader& r, const Entry& e, Scenario& sc, FieldMap& fields) {
  const std::string name = r.string(e);
  namespace fs = std::filesystem;
  fs::path path(name);
  if (path.is_relative()) path = fs::path(r.file()).parent_path() / path;
  std::string text;
  try {
    text = readInputFile(path);
  } catch (const InputFileError& err) {
    r.fail(e, "cannot open the vehicle file " + printable(path.string()) + ": " + err.reason());
  }
  const Reader rv(path.string());
  const YAML::Node root = loadYaml(text, rv.file());
  ReadContext ctx{rv, sc, fields};
  ReadVisitor top(ctx, root, "", 1, "");
  VehicleFile view{sc, {}};
  describeParams(view, top);
  top.finish();
  if (top.find("thrusters")) sc.has_thrusters = true;
  sc.vehicle_file = name;
}

Scenario readDocument(const Reader& r, const YAML::Node& root) {
  Scenario sc;
  sc.file = r.file();
  FieldMap fields;
  ReadContext ctx{r, sc, fields};
  ReadVisitor top(ctx, root, "", 1, "");
  if (!top.find("name")) r.fail(1, "name", "required key missing");
  if (!top.find("trajectory")) r.fail(1, "trajectory", "required key missing");
  // Defaults that depend on the file: the controllers start from their default set.
  for (ControllerKind kind : kAllControllers)
    sc.controllers[static_cast<std::size_t>(kind)] = defaultControllerParams<double>(kind);
  if (const Entry* e = top.find("vehicle_file")) readVehicleFile(r, *e, sc, fields);
  describeParams(sc, top);
  top.finish();
  if (top.find("thrusters")) sc.has_thrusters = true;
  // The two models' sections exclude each other (whichever file gave them).
  const bool general = sc.vehicle_model == VehicleModelKind::kGeneral;
  for (const char* key : {"vehicle", "general_vehicle", "thrusters"}) {
    const bool allowed = std::string(key) == "vehicle" ? !general : general;
    if (const Loc* l = fields.find(key, -1); l && !allowed)
      Reader(l->file).fail(l->line, l->key,
                           std::string("not used with vehicle_model: ") +
                               (general ? "general (the paper model's keys are in `vehicle`)"
                                        : "paper (set vehicle_model: general)"));
  }
  if (!top.find("controller_model")) {
    sc.controller_model = sc.plant;
    sc.general_controller_model = sc.general_plant;
  }
  // Controllers that the file does not mention still take the scenario-wide values.
  for (ControllerKind kind : kAllControllers)
    applyScenarioWide(sc.controllers[static_cast<std::size_t>(kind)], kind, sc);
  sc.has_claims = top.find("claims") != nullptr;
  sc.has_sensors = top.find("sensors") != nullptr;
  sc.has_estimator = top.find("estimator") != nullptr;
  // Gains that neither file gave are the repository's defaults, tuned for the paper's
  // 125 kg vehicle: on any other vehicle they run, but nothing says they suit it.
  if (sc.vehicle_model == VehicleModelKind::kGeneral)
    for (ControllerKind kind : kAllControllers) {
      const std::string key = std::string("controllers.") + controllerKindName(kind);
      if (!fields.find(key, -1))
        sc.warnings.push_back(
            key +
            ": no gains for this vehicle in the scenario or its vehicle file; the "
            "defaults were tuned for the paper's 125 kg vehicle");
    }
  sc.samples = static_cast<int>(std::round(sc.duration / sc.control_period));

  checkScenario(r, sc, fields);
  // Sensors against the run: a delay or a dropout that leaves the controller the state at t = 0.
  if (sc.has_sensors) {
    std::string key;
    const std::string problem = sensorsAgainstRun(sc.sensors, sc.samples, key);
    if (!problem.empty()) {
      const Loc* found = fields.find(key, -1);
      const Loc l = found ? *found : Loc{1, key, r.file()};
      Reader(l.file.empty() ? r.file() : l.file).fail(l.line, l.key, problem);
    }
  }
  const Loc doc{1, "(document)", {}};
  auto where = [](const FieldMap& f, const std::string& key) {
    const Loc* l = f.find(key, -1);
    return l ? *l : Loc{1, key, {}};
  };
  if (const ValidationResult v = validate(sc.trajectory); !v.ok)
    failValidation(r, v, fields, "trajectory.", doc);
  if (const ValidationResult v = validate(sc.plant); !v.ok)
    failValidation(r, v, fields, "vehicle.", doc);
  if (!general) {
    if (const ValidationResult v = validate(sc.controller_model); !v.ok) {
      // A bad value the model inherited from `vehicle` is reported where it was set.
      const std::string f = std::string("controller_model.") + v.field;
      failValidation(r, v, fields, fields.find(f, v.index) ? "controller_model." : "vehicle.", doc);
    }
  } else {
    if (const ValidationResult v = validate(sc.general_plant); !v.ok)
      failValidation(r, v, fields, "general_vehicle.", doc);
    if (const ValidationResult v = validate(sc.general_controller_model); !v.ok) {
      const std::string f = std::string("controller_model.") + v.field;
      failValidation(r, v, fields,
                     fields.find(f, v.index) ? "controller_model." : "general_vehicle.", doc);
    }
    if (sc.has_thrusters) {
      if (sc.thrusters.count == 0) {
        const Loc l = where(fields, "thrusters");
        Reader(l.file.empty() ? r.file() : l.file)
            .fail(l.line, "thrusters.list", "required key missing (the thrusters, one entry each)");
      }
      // The shared model first, so that its faults are reported at its own keys.
      if (fields.find("thrusters.model", -1))
        if (const ValidationResult v = validate(sc.thruster_model); !v.ok)
          failValidation(r, v, fields, "thrusters.model.", where(fields, "thrusters"));
      if (const ValidationResult v = validate(sc.thrusters); !v.ok)
        failValidation(r, v, fields, "thrusters.setup.", where(fields, "thrusters"));
      checkTriggerKeys(sc, fields);
      checkPassiveReference(r, sc, where(fields, "trajectory"));
    }
  }
  checkFaults(r, sc, fields);
  checkEstimator(r, sc, fields);
  for (ControllerKind kind : kAllControllers) {
    const ControllerParams<double>& p = sc.controller(kind);
    // period, tau_max and model were checked above with the same ranges, at their own keys.
    const std::string section = std::string("controllers.") + controllerKindName(kind);
    if (const ValidationResult v = validate(p); !v.ok)
      failValidation(r, v, fields, section + ".", where(fields, section));
  }
  return sc;
}

}  // namespace

}  // namespace scenario_read

using scenario_read::loadYaml;
using scenario_read::printable;
using scenario_read::readDocument;
using scenario_read::Reader;

Scenario parseScenario(const std::string& yaml_text, const std::string& file) {
  const Reader r(file);
  const YAML::Node root = loadYaml(yaml_text, file);
  auto lineOf = [](const YAML::Mark& mark) { return std::to_string(std::max(mark.line, 0) + 1); };
  try {
    return readDocument(r, root);
  } catch (const ScenarioError&) {
    throw;
  } catch (const YAML::Exception& e) {  // anything the explicit checks did not catch
    throw ScenarioError(file + ":" + lineOf(e.mark) + ": key '(document)': " + printable(e.msg));
  } catch (const std::exception& e) {
    throw ScenarioError(file + ":1: key '(document)': " + printable(e.what()));
  }
}

Scenario loadScenario(const std::string& path) {
  std::string text;
  try {
    text = readInputFile(path);
  } catch (const InputFileError& e) {
    throw ScenarioError(path + ":1: key '(document)': cannot open the file: " + e.reason());
  }
  return parseScenario(text, path);
}

}  // namespace uuvtrack::sim
