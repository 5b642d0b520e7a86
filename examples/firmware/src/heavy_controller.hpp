#pragma once
// The 8-thruster controller of the firmware example, shared by main_thrusters.cpp and the
// thruster C facade (c_api/uuvtrack_thr8_c.cpp): the float EDLISMC (ThrusterIsmc: the dual
// loop on the general model, its speed loop told the force the allocation achieves) in
// front of the BlueROV2 Heavy's eight T200s, direction-preserving scaling, one trigger
// channel per thruster. All of it from include/uuvtrack/ presets; nothing here is new
// control code.
//
// The numbers are those of scenarios/bluerov2_helix.yaml (the `controllers.edlismc` gains
// and trigger and the `thrusters` sigma and xi of its vehicle file), so that the
// firmware runs the controller the simulator documents (docs/lab/bluerov2-gains.md: how the
// gains were found). Rates per channel (x y z phi theta psi, u v w p q r):
//   location: alpha1 = [1.9 1.9 1.9 13 13 13],
//             alpha2 = [0.456 0.456 0.456 10.304 3.904 4.647],
//             eps    = [1.5 1.5 1.5 1.561 2.225 1.108]
//   speed:    alpha1 = 1 on every channel,
//             alpha2 = [2.963 3.135 3.565 4.256 2.318 2.817],
//             eps    = [1.088 1.398 1.331 6.349 6.519 5.998]
//   trigger:  policy filtered (the static rule on a first-order low-pass of each thruster's
//             command, time constant 0.034 s; the filtered value is what is sent),
//             min_interval 0 (one period)
//   thrusters: sigma = 0.02, xi = 0.731 N (per-thruster gate, |u_i - u_held,i| >= sigma |u_i|
//             + xi on the filtered u_i), direction-preserving scaling (vehicle file)
//             coupling measured (the file's; the default is none)
// Everything else is ControllerParams' default, from which the simulator's reader starts too:
// T = 0.1 s and tau_max = 200 (the scenario's control_period and thrust_limit), no
// anti-windup, analytic nu_d_dot. The controller's
// model is the Heavy preset, the numbers of vehicles/bluerov2_heavy.yaml
// (tests/sim/test_vehicle_files.cpp). The images carry no scenario reader, so the numbers are
// written out here; tests/sim/test_firmware_scenario.cpp reads the file with the simulator's reader
// and checks that each of them, and the initial state, disturbance and helix of heavy_helix.hpp,
// are the file's (a change to one side fails it).
//
// The construction and validation code is in heavy_setup.cpp, compiled with -Os (it runs
// once, before the loop: size matters, speed does not); the step path (update()) is
// instantiated where it is called, in -O2 translation units.
#include "static_instance.hpp"
#include "uuvtrack/allocation/thruster_setup.hpp"
#include "uuvtrack/control/actuation.hpp"
#include "uuvtrack/control/controller_params.hpp"
#include "uuvtrack/control/thruster_controller.hpp"
#include "uuvtrack/core/describe.hpp"
#include "uuvtrack/dynamics/general_model.hpp"
#include "uuvtrack/dynamics/general_params.hpp"
#include "uuvtrack/dynamics/presets/bluerov2_heavy.hpp"

namespace fw {
namespace heavy {

constexpr int kThrusters = 8;
constexpr int kCurvePoints = 14;
using Setup = uuvtrack::ThrusterSetup<float, kThrusters, kCurvePoints>;
// The image's controller: the ISMC law on the general model in front of the eight
// thrusters (Controller<ThrusterIsmc, ThrusterOutput>); the trigger mode and the saturation
// method are the setup's, chosen at run time. The gates compile the file's trigger rule
// (filtered) and no other: validateTunable() refuses any other policy.
using Law = uuvtrack::ThrusterIsmc<float, kThrusters>;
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

/// The configuration of scenarios/bluerov2_helix.yaml (the numbers of the file comment).
Config defaultConfig();

/// What firmware validates at run time: the parameters a user may change (the C facade's
/// configuration): the sections of ControllerParams this controller reads (period, tau_max,
/// cos_theta_min, ismc, trigger; not the paper's vehicle `model`, which the general model
/// replaces, nor the PID sections) and the per-thruster thresholds sigma and xi. The vehicle,
/// the geometry and the thrust curve are compile-time presets, checked by the full
/// validate() below in the host test (tests/control/test_firmware_thrusters.cpp): their
/// validation would cost the image 5 KB of text. Fields as for validate().
uuvtrack::ValidationResult validateTunable(const Config& c);

/// validate() of the three parts in full: the sections of ControllerParams this controller reads
/// (period, tau_max, cos_theta_min, ismc, trigger; not the paper's vehicle `model`, which
/// the general model replaces, nor the PID sections), the vehicle and the thrusters. The
/// field is reported with its part's prefix ("controller.ismc.speed.eps", "vehicle.m",
/// "thrusters.sigma").
uuvtrack::ValidationResult validate(const Config& c);

/// Builds the controller of a validated configuration in `slot` (placement new, no heap).
/// event_triggered: the per-thruster gate (EDLISMC), otherwise every thruster gets its
/// command at every sample (DLISMC).
Controller& build(StaticInstance<Controller>& slot, const Config& c, bool event_triggered);

}  // namespace heavy
}  // namespace fw
