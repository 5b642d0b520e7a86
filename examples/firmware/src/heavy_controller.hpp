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
// and checks that each of them, and the initial state, disturbance and helix of the image,
// are the file's (a change to one side fails it).
//
// The skeleton (types, construction, helix, plant, program) is thruster_image.hpp's, with
// N = 8; this file is the vehicle: its configuration (heavy_setup.cpp, -Os, with the
// validation and the instantiations of the skeleton's one-time code) and its disturbance.
#include "thruster_image.hpp"
#include "uuvtrack/core/describe.hpp"
#include "uuvtrack/dynamics/presets/bluerov2_heavy.hpp"

namespace fw {
namespace heavy {

using image::Model;
using image::Scalar;
using image::Vec6;
using Image = image::Thrusters<8>;
constexpr int kThrusters = Image::kThrusters;
using Setup = Image::Setup;
using Controller = Image::Controller;
using VecN = Image::VecN;
using Config = Image::Config;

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

/// The vehicle of the skeleton: eight thrusters, the configuration above, and the
/// disturbance amplitudes of bluerov2_helix.yaml (about 5 % of the Heavy's force):
/// tau_d(t) = [5 sin 0.6t, 4.5 sin 0.5t, 4 sin 0.4t, 1 sin 0.45t, 0.5 sin 0.3t, 1.5 sin 0.1t].
struct Vehicle : Image {
  static constexpr Config (*defaultConfig)() = heavy::defaultConfig;
  static constexpr Scalar kDisturbance[6] = {5.0f, 4.5f, 4.0f, 1.0f, 0.5f, 1.5f};
};

/// image::build() for eight thrusters (instantiated in heavy_setup.cpp).
inline Controller& build(StaticInstance<Controller>& slot, const Config& c, bool event_triggered) {
  return image::build<kThrusters>(slot, c, event_triggered);
}

}  // namespace heavy
}  // namespace fw
