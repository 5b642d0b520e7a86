// The one-time code of the standard BlueROV2 image: its configuration (std6_controller.hpp)
// and the instantiations of the skeleton's one-time code (thruster_image_setup.hpp: build(),
// the plant). Compiled with -Os (CMakeLists.txt): it runs once or is not budgeted; the
// budgeted step is in std6_step.cpp.
#include "std6_controller.hpp"
#include "thruster_image_setup.hpp"

namespace fw {
namespace std6 {

/// The configuration of scenarios/bluerov2_std_helix.yaml over ControllerParams' defaults,
/// as the simulator's reader builds it: the vehicle file's `controllers.edlismc` section and
/// its `thrusters` (six T200s, pitch passive, scaling, per-thruster gate, sigma, xi).
Config defaultConfig() {
  // vehicles/bluerov2.yaml `controllers.edlismc` (searched for this vehicle,
  // docs/lab/bluerov2-gains.md).
  static constexpr image::Tuning kTuning = {
      {{1.9f, 1.9f, 1.9f, 13.0f, 13.0f, 13.0f},            // location alpha1
       {0.456f, 0.456f, 0.456f, 10.3f, 3.904f, 4.647f},    // location alpha2
       {1.5f, 1.5f, 1.5f, 1.973f, 2.225f, 1.108f},         // location eps
       {1.0f, 1.0f, 1.0f, 1.0f, 1.0f, 1.0f},               // speed alpha1
       {2.7f, 2.856f, 3.248f, 3.947f, 2.318f, 2.533f},     // speed alpha2
       {1.088f, 1.398f, 1.331f, 6.349f, 6.519f, 5.967f}},  // speed eps
      0.02355f,  // trigger.policy.filter_time_constant [s]
      0.01f,     // thrusters.sigma
      0.911f};   // thrusters.xi [N]
  // The presets built in place (no copies of the parameter sets on the stack).
  Config c{uuvtrack::ControllerParams<float>{}, uuvtrack::bluerov2Std<float>(),
           uuvtrack::makeThrusterSetup(uuvtrack::bluerov2StdThrusters<float>(),
                                       uuvtrack::t200At16V<float>())};
  image::tune<kThrusters>(c, kTuning);
  c.thrusters.actuated = uuvtrack::bluerov2StdActuated();  // `actuated: {theta: false}`
  return c;
}

}  // namespace std6

// The skeleton's one-time code for this vehicle, here at -Os.
namespace image {
template Thrusters<6>::Controller& build<6>(StaticInstance<Thrusters<6>::Controller>& slot,
                                            const Thrusters<6>::Config& c, bool event_triggered);
template class Plant<std6::Vehicle>;
}  // namespace image
}  // namespace fw
