// uuvtrack firmware example, the standard BlueROV2: the float EDLISMC of a 6-thruster vehicle
// with pitch passive (ThrusterController<ThrusterIsmc<float, 6>, 6, 14>: the dual loop on
// the general model, the allocation to the six T200s of vehicles/bluerov2.yaml on surge,
// sway, heave, roll and yaw, one trigger channel per thruster) on the half-size helix of
// scenarios/bluerov2_std_helix.yaml. The program is thruster_run.hpp's (its header lists the
// trace lines), the vehicle std6_controller.hpp's.
#include "std6_controller.hpp"
#include "thruster_run.hpp"

int main() {
  return fw::image::runImage<fw::std6::Vehicle>(
      "# uuvtrack firmware example: BlueROV2, 6 thrusters, pitch passive, helix,"
      " T = 0.1 s, 100 s; E = EDLISMC per thruster, D = DLISMC",
      "controller_step_edlismc_std6", "controller_step_dlismc_std6");
}
