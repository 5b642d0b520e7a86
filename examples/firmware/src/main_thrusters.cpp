// uuvtrack firmware example with thrusters: the float EDLISMC of an 8-thruster vehicle
// (ThrusterController<ThrusterIsmc<float, 8>, 8>: the dual loop on the general model, the
// allocation to the BlueROV2 Heavy's eight T200s, one trigger channel per thruster; the
// law fixed at compile time, no PID code linked) on the half-size helix of
// scenarios/bluerov2_helix.yaml. The program is thruster_run.hpp's (its header lists the
// trace lines), the vehicle heavy_controller.hpp's.
#include "heavy_controller.hpp"
#include "heavy_step.hpp"
#include "thruster_run.hpp"

int main() {
  return fw::image::runImage<fw::heavy::Vehicle>(
      "# uuvtrack firmware example: BlueROV2 Heavy, 8 thrusters, helix, T = 0.1 s, 100 s;"
      " E = EDLISMC per thruster, D = DLISMC",
      "controller_step_edlismc_thr8", "controller_step_dlismc_thr8");
}
