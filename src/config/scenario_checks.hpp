#pragma once
/// \file
/// Internal to src/config/: the reader's checks across fields of a scenario read through
/// its descriptions, each reported at the line that set the field (scenario_checks.cpp).
#include "config/scenario.hpp"
#include "config/scenario_yaml.hpp"

namespace uuvtrack::sim::scenario_read {

void checkScenario(const Reader& r, const Scenario& sc, const FieldMap& fields);
void checkTriggerKeys(const Scenario& sc, const FieldMap& fields);
void checkFaults(const Reader& r, const Scenario& sc, const FieldMap& fields);
void checkEstimator(const Reader& r, Scenario& sc, const FieldMap& fields);
void checkPassiveReference(const Reader& r, const Scenario& sc, const Loc& trajectory);

}  // namespace uuvtrack::sim::scenario_read
