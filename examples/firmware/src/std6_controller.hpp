#pragma once
// The controller of the standard BlueROV2 image (main_std6.cpp): the float EDLISMC
// (ThrusterIsmc: the dual loop on the general model, its speed loop told the force the
// allocation achieves) in front of the six T200s of vehicles/bluerov2.yaml,
// direction-preserving scaling, one trigger channel per thruster, pitch passive. The same
// composition as the 8-thruster images (heavy_controller.hpp) with N = 6 and the setup's
// `actuated` mask: Controller::update() leaves pitch to the vehicle's righting moment (the
// law sees its reference at the measured pose) and the allocation does not try to produce a
// pitch moment. All of it from include/uuvtrack/ presets; nothing here is new control code.
//
// The numbers are those of scenarios/bluerov2_std_helix.yaml: the `controllers.edlismc`
// gains and trigger and the `thrusters` sigma and xi of its vehicle file
// (vehicles/bluerov2.yaml, whose gains are the Heavy's, listed in heavy_controller.hpp),
// over ControllerParams' defaults (T = 0.1 s, tau_max = 200: the scenario's control_period
// and thrust_limit). The controller's model is the preset bluerov2Std()
// (uuvtrack/dynamics/presets/bluerov2.hpp). tests/sim/test_bluerov2_std.cpp reads the file
// with the simulator's reader and checks each number, and the initial state, disturbance and
// helix of std6_helix.hpp, against it.
//
// Construction is in std6_setup.cpp (-Os, runs once); the step path (update()) is
// instantiated where it is called, in the -O2 unit std6_step.cpp.
#include "static_instance.hpp"
#include "uuvtrack/allocation/thruster_setup.hpp"
#include "uuvtrack/control/actuation.hpp"
#include "uuvtrack/control/controller_params.hpp"
#include "uuvtrack/control/thruster_controller.hpp"
#include "uuvtrack/dynamics/general_model.hpp"
#include "uuvtrack/dynamics/general_params.hpp"
#include "uuvtrack/dynamics/presets/bluerov2.hpp"
#include "uuvtrack/guidance/reference.hpp"

namespace fw {
namespace std6 {

constexpr int kThrusters = 6;
constexpr int kCurvePoints = 14;
using Setup = uuvtrack::ThrusterSetup<float, kThrusters, kCurvePoints>;
using Law = uuvtrack::ThrusterIsmc<float, kThrusters>;
// The gates compile the file's trigger rule (filtered) and no other.
constexpr uuvtrack::TriggerRuleSet kRules =
    uuvtrack::kTriggerRules<uuvtrack::TriggerPolicy::kFiltered>;
using Controller = uuvtrack::ThrusterController<Law, kThrusters, kCurvePoints, kRules>;
using Model = uuvtrack::GeneralModel<float>;
using Actuation = uuvtrack::AllocatedActuation<float, kThrusters>;
using VecN = Controller::Command;

/// Everything the controller is built from: the gains, the controller's model of the
/// vehicle, the thrusters.
struct Config {
  uuvtrack::ControllerParams<float> controller;
  uuvtrack::GeneralVehicleParams<float> vehicle;
  Setup thrusters;
};

/// The configuration of scenarios/bluerov2_std_helix.yaml (the numbers of the file comment).
/// A compile-time preset, validated in full by the host test, not in the image.
Config defaultConfig();

/// Builds the controller of a validated configuration in `slot` (placement new, no heap;
/// the model and the allocation in static storage). event_triggered: the per-thruster gate
/// (EDLISMC), otherwise every thruster gets its command at every sample (DLISMC).
Controller& build(StaticInstance<Controller>& slot, const Config& c, bool event_triggered);

/// One control period (law, allocation, per-thruster gate): controller.update(). Out of
/// line (std6_step.cpp, -O2), so that its instructions and its stack use are its own.
const VecN& controllerStep(Controller& controller, float t, const uuvtrack::Vector6<float>& eta,
                           const uuvtrack::Vector6<float>& nu,
                           const uuvtrack::Reference<float>& ref);

}  // namespace std6
}  // namespace fw
