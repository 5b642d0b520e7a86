// uuvtrack firmware example, the standard BlueROV2: the float EDLISMC of a 6-thruster vehicle
// with pitch passive (ThrusterController<ThrusterIsmc<float, 6>, 6, 14>: the dual loop on
// the general model, the allocation to the six T200s of vehicles/bluerov2.yaml on surge,
// sway, heave, roll and yaw, one trigger channel per thruster) run at 10 Hz for 100 s on the
// half-size helix of scenarios/bluerov2_std_helix.yaml against a copy of the plant
// integrated inside the program (general model, RK4, 0.01 s substeps, force B u_sent). Same
// source for the Cortex-M4F (m4/) and the host (host/); both print the same trace.
//
// Two runs, as in main_thrusters.cpp: E = EDLISMC with the per-thruster gate (counted,
// budgeted), then D = DLISMC (time-triggered), the tight host-vs-M4 cross-check.
//
//   T <E|D> <t> <x> <y> <z> <phi> <theta> <psi> <n_1> ... <n_6>  every 1 s (commands sent
//                                                                  per thruster so far)
//   S <E|D> ...  summary (errors, commands sent, thruster saturation, rejected samples)
//   I ...        instruction counts (M4 only: per controller step, per plant period)
//   M ...        stack high-water marks (M4 only)
//
// Uses only include/uuvtrack/ (and the platform layer of this folder). No heap: controller,
// plant and configuration live in static storage.
#include <cstdint>

#include "platform.h"
#include "run_report.hpp"
#include "static_instance.hpp"
#include "std6_controller.hpp"
#include "std6_helix.hpp"
#include "thruster_report.hpp"
#include "trace.h"

namespace {

using fw::std6::Controller;
using fw::std6::Scalar;
using fw::std6::Vec6;
using fw::std6::VecN;

fw::StaticInstance<fw::std6::Config> g_config;
fw::StaticInstance<Controller> g_edlismc;
fw::StaticInstance<Controller> g_dlismc;
fw::StaticInstance<fw::std6::Plant> g_plant;
fw_line g_line;  // the trace line buffer (static: off the stack)

// The configuration (the compile-time preset of std6_controller.hpp, validated in full by the
// host test tests/sim/test_bluerov2_std.cpp) and the plant.
__attribute__((noinline)) void setup() {
  const fw::std6::Config& config = g_config.emplaceFrom(fw::std6::defaultConfig);
  g_plant.emplace(config.vehicle, config.thrusters.geometry());
}

struct RunResult {
  fw::StepStats step;
  fw::StepStats plant;
  std::uint32_t step_stack = 0;
};

// 100 s of the helix with `controller`. Prints the trace and summary.
__attribute__((noinline)) void run(fw_line& line, char tag, Controller& controller,
                                   RunResult& result) {
  const fw::std6::Plant& plant = g_plant.get();

  Vec6 eta, nu;
  fw::std6::initialState(eta, nu);
  fw::ErrorStats errors;
  std::uint32_t saturated = 0, dof_saturated = 0;

  for (int k = 0; k <= fw::std6::kSteps; ++k) {
    const Scalar t = Scalar(k) * fw::std6::kPeriod;
    if (k % fw::std6::kTraceEvery == 0)
      fw::traceLine(line, tag, t, eta, controller.outputStatus().commands);
    if (k == fw::std6::kSteps) break;

    const uuvtrack::Reference<Scalar> ref = fw::std6::reference(t);
    // The pose error of every DoF, pitch too (not tracked: its error is the vehicle's).
    fw::addError(errors, uuvtrack::poseError(eta, ref.eta_d), k >= fw::std6::kSteps / 2);

    // The controller step: counted at every sample, its stack measured once (at the second
    // sample, which takes the full path).
    fw::StepMeter meter;
    meter.start(k == 1);
    const VecN u = fw::std6::controllerStep(controller, t, eta, nu, ref);
    meter.stop(result.step, result.step_stack);
    for (bool s : controller.outputStatus().saturated) saturated += s ? 1u : 0u;
    for (bool s : controller.status().saturated) dof_saturated += s ? 1u : 0u;

    // The plant over [t_k, t_k+1) with u held.
    std::uint32_t unused = 0;
    meter.start(false);
    plant.step(t, u, eta, nu);
    meter.stop(result.plant, unused);
  }

  fw::printThrusterSummary(line, tag, errors, controller, fw::std6::kSteps, saturated,
                           dof_saturated);
}

}  // namespace

int main() {
  fw_line& line = g_line;
  fw_line_clear(&line);

  fw_counter_init();
  const std::uint32_t ticks_per_1024 = fw_counter_calibrate();

  fw_line_str(&line,
              "# uuvtrack firmware example: BlueROV2, 6 thrusters, pitch passive, helix,"
              " T = 0.1 s, 100 s; E = EDLISMC per thruster, D = DLISMC");
  fw_line_flush(&line);
  setup();

  RunResult edlismc, dlismc;
  run(line, 'E', fw::std6::build(g_edlismc, g_config.get(), true), edlismc);
  run(line, 'D', fw::std6::build(g_dlismc, g_config.get(), false), dlismc);

  if (fw_counter_available()) {
    fw::printCalibration(line, ticks_per_1024);
    fw::printStats(line, "controller_step_edlismc_std6", edlismc.step);
    fw::printStats(line, "controller_step_dlismc_std6", dlismc.step);
    fw::printStats(line, "plant_period", edlismc.plant);
    fw::printStack(line, edlismc.step_stack);
  }
  fw_line_str(&line, "# done");
  fw_line_flush(&line);
  return 0;
}
