// uuvtrack firmware example with thrusters: the float EDLISMC of an 8-thruster vehicle
// (ThrusterController<ThrusterIsmc<float, 8>, 8>: the dual loop on the general model, the
// allocation to the BlueROV2 Heavy's eight T200s, one trigger channel per thruster; the
// law fixed at compile time, no PID code linked) run at 10 Hz for 100 s on the half-size
// helix of scenarios/bluerov2_helix.yaml against a copy of the plant integrated inside the
// program (general model, RK4, 0.01 s substeps, force B u_sent). Same source for the
// Cortex-M4F (m4/) and the host (host/); both print the same trace.
//
// Two runs, as in main.cpp: E = EDLISMC with the per-thruster gate (the firmware under test:
// counted, budgeted), then D = DLISMC (the same ThrusterController, time-triggered: every
// thruster gets its command at every sample), the tight host-vs-M4 cross-check.
//
//   T <E|D> <t> <x> <y> <z> <phi> <theta> <psi> <n_1> ... <n_8>  every 1 s (commands sent
//                                                                  per thruster so far)
//   S <E|D> ...  summary (errors, commands sent, thruster saturation, rejected samples)
//   I ...        instruction counts (M4 only: per controller step, per plant period)
//   M ...        stack high-water marks (M4 only)
//
// Uses only include/uuvtrack/ (and the platform layer of this folder). No heap: controller,
// plant and configuration live in static storage.
#include <cstdint>

#include "heavy_controller.hpp"
#include "heavy_helix.hpp"
#include "heavy_step.hpp"
#include "platform.h"
#include "run_report.hpp"
#include "static_instance.hpp"
#include "thruster_report.hpp"
#include "trace.h"

namespace {

using fw::heavy::Controller;
using fw::heavy::controllerStep;
using fw::heavy::Scalar;
using fw::heavy::Vec6;
using fw::heavy::VecN;

fw::StaticInstance<fw::heavy::Config> g_config;
fw::StaticInstance<Controller> g_edlismc;
fw::StaticInstance<Controller> g_dlismc;
fw::StaticInstance<fw::heavy::Plant> g_plant;
fw_line g_line;  // the trace line buffer (static: 260 bytes off the stack)

// The configuration and the plant. The configuration is the compile-time preset of
// heavy_controller.hpp, checked in full by the host test (tests/control/
// test_firmware_thrusters.cpp); validating it again here would cost this image 1.5 KB of
// text it does not have (the C facade, whose caller passes parameters, validates them).
__attribute__((noinline)) void setup() {
  const fw::heavy::Config& config = g_config.emplaceFrom(fw::heavy::defaultConfig);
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
  const fw::heavy::Plant& plant = g_plant.get();

  Vec6 eta, nu;
  fw::heavy::initialState(eta, nu);
  fw::ErrorStats errors;
  std::uint32_t saturated = 0, dof_saturated = 0;

  for (int k = 0; k <= fw::heavy::kSteps; ++k) {
    const Scalar t = Scalar(k) * fw::heavy::kPeriod;
    if (k % fw::heavy::kTraceEvery == 0)
      fw::traceLine(line, tag, t, eta, controller.outputStatus().commands);
    if (k == fw::heavy::kSteps) break;

    const uuvtrack::Reference<Scalar> ref = fw::heavy::reference(t);
    fw::addError(errors, uuvtrack::poseError(eta, ref.eta_d), k >= fw::heavy::kSteps / 2);

    // The controller step: counted at every sample, its stack measured once (at the second
    // sample, which takes the full path).
    fw::StepMeter meter;
    meter.start(k == 1);
    const VecN u = controllerStep(controller, t, eta, nu, ref);
    meter.stop(result.step, result.step_stack);
    for (bool s : controller.outputStatus().saturated) saturated += s ? 1u : 0u;
    for (bool s : controller.status().saturated) dof_saturated += s ? 1u : 0u;

    // The plant over [t_k, t_k+1) with u held.
    std::uint32_t unused = 0;
    meter.start(false);
    plant.step(t, u, eta, nu);
    meter.stop(result.plant, unused);
  }

  fw::printThrusterSummary(line, tag, errors, controller, fw::heavy::kSteps, saturated,
                           dof_saturated);
}

}  // namespace

int main() {
  fw_line& line = g_line;
  fw_line_clear(&line);

  fw_counter_init();
  const std::uint32_t ticks_per_1024 = fw_counter_calibrate();

  fw_line_str(&line,
              "# uuvtrack firmware example: BlueROV2 Heavy, 8 thrusters, helix, T = 0.1 s, 100 s;"
              " E = EDLISMC per thruster, D = DLISMC");
  fw_line_flush(&line);
  setup();

  RunResult edlismc, dlismc;
  run(line, 'E', fw::heavy::build(g_edlismc, g_config.get(), true), edlismc);
  run(line, 'D', fw::heavy::build(g_dlismc, g_config.get(), false), dlismc);

  if (fw_counter_available()) {
    fw::printCalibration(line, ticks_per_1024);
    fw::printStats(line, "controller_step_edlismc_thr8", edlismc.step);
    fw::printStats(line, "controller_step_dlismc_thr8", dlismc.step);
    fw::printStats(line, "plant_period", edlismc.plant);
    fw::printStack(line, edlismc.step_stack);
  }
  fw_line_str(&line, "# done");
  fw_line_flush(&line);
  return 0;
}
