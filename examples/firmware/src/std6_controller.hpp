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
// helix of the image, against it.
//
// The skeleton (types, construction, helix, plant, program) is thruster_image.hpp's, with
// N = 6; this file is the vehicle: its configuration (std6_setup.cpp, -Os, with the
// instantiations of the skeleton's one-time code) and its disturbance.
#include "thruster_image.hpp"
#include "uuvtrack/dynamics/presets/bluerov2.hpp"

namespace fw {
namespace std6 {

using image::Scalar;
using image::Vec6;
using Image = image::Thrusters<6>;
constexpr int kThrusters = Image::kThrusters;
using Config = Image::Config;

/// The configuration of scenarios/bluerov2_std_helix.yaml (the numbers of the file comment).
/// A compile-time preset, validated in full by the host test, not in the image.
Config defaultConfig();

/// The vehicle of the skeleton: six thrusters, the configuration above, and the disturbance
/// amplitudes of bluerov2_std_helix.yaml (the Heavy scenario's, except 0.25 N m in the passive
/// pitch): tau_d(t) = [5 sin 0.6t, 4.5 sin 0.5t, 4 sin 0.4t, 1 sin 0.45t, 0.25 sin 0.3t,
/// 1.5 sin 0.1t].
struct Vehicle : Image {
  static constexpr Config (*defaultConfig)() = std6::defaultConfig;
  static constexpr Scalar kDisturbance[6] = {5.0f, 4.5f, 4.0f, 1.0f, 0.25f, 1.5f};
};

}  // namespace std6
}  // namespace fw
