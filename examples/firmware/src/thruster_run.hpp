#pragma once
// The program of a thruster image (main_thrusters.cpp, main_std6.cpp), written once over the
// vehicle V (a traits struct of thruster_image.hpp): the float EDLISMC of V run at 10 Hz for
// 100 s on the half-size helix against a copy of the plant integrated inside the program
// (general model, RK4, 0.01 s substeps, force B u_sent). Same source for the Cortex-M4F (m4/)
// and the host (host/); both print the same trace.
//
// Two runs, as in main.cpp: E = EDLISMC with the per-thruster gate (the firmware under test:
// counted, budgeted), then D = DLISMC (the same ThrusterController, time-triggered: every
// thruster gets its command at every sample), the tight host-vs-M4 cross-check.
//
//   T <E|D> <t> <x> <y> <z> <phi> <theta> <psi> <n_1> ... <n_N>  every 1 s (commands sent
//                                                                  per thruster so far)
//   S <E|D> ...  summary (errors, commands sent, thruster saturation, rejected samples)
//   I ...        instruction counts (M4 only: per controller step, per plant period)
//   M ...        stack high-water marks (M4 only)
//
// Uses only include/uuvtrack/ (and the platform layer of this folder). No heap: controller,
// plant and configuration live in static storage. Compiled in the image's -Os main.
#include <cstdint>

#include "platform.h"
#include "run_report.hpp"
#include "static_instance.hpp"
#include "thruster_image.hpp"
#include "thruster_report.hpp"
#include "trace.h"

namespace fw {
namespace image {

/// The static storage of V's image (trivial: zero-initialised .bss, no guard).
template <class V>
struct ImageStorage {
  using Controller = typename V::Controller;
  static inline StaticInstance<typename V::Config> config;
  static inline StaticInstance<Controller> edlismc;
  static inline StaticInstance<Controller> dlismc;
  static inline StaticInstance<Plant<V>> plant;
  static inline fw_line line;  // the trace line buffer (static: off the stack)
};

// The configuration and the plant. The configuration is V's compile-time preset, checked in
// full by the host tests (tests/control/test_firmware_thrusters.cpp,
// tests/sim/test_bluerov2_std.cpp); validating it again here would cost the image text it
// does not have (the C facade, whose caller passes parameters, validates them).
template <class V>
__attribute__((noinline)) void setup() {
  const typename V::Config& config = ImageStorage<V>::config.emplaceFrom(V::defaultConfig);
  ImageStorage<V>::plant.emplace(config.vehicle, config.thrusters.geometry());
}

struct RunResult {
  StepStats step;
  StepStats plant;
  std::uint32_t step_stack = 0;
};

/// After a controller step: adds the thrusters and the DoFs that saturated.
template <class Controller>
__attribute__((always_inline)) inline void countSaturated(const Controller& controller,
                                                          std::uint32_t& saturated,
                                                          std::uint32_t& dof_saturated) {
  for (bool s : controller.outputStatus().saturated) saturated += s ? 1u : 0u;
  for (bool s : controller.status().saturated) dof_saturated += s ? 1u : 0u;
}

/// The plant over [t_k, t_k+1) with u held, its instructions counted in `stats`.
template <class V, class VecU>
__attribute__((always_inline)) inline void plantPeriod(StepMeter& meter, const Plant<V>& plant,
                                                       Scalar t, const VecU& u, Vec6& eta, Vec6& nu,
                                                       StepStats& stats) {
  std::uint32_t unused = 0;
  meter.start(false);
  plant.step(t, u, eta, nu);
  meter.stop(stats, unused);
}

// 100 s of the helix with `controller`. Prints the trace and summary.
template <class V>
__attribute__((noinline)) void run(fw_line& line, char tag, typename V::Controller& controller,
                                   RunResult& result) {
  const Plant<V>& plant = ImageStorage<V>::plant.get();

  Vec6 eta, nu;
  initialState(eta, nu);
  ErrorStats errors;
  std::uint32_t saturated = 0, dof_saturated = 0;

  for (int k = 0; k <= kSteps; ++k) {
    const Scalar t = Scalar(k) * kPeriod;
    if (k % kTraceEvery == 0) traceLine(line, tag, t, eta, controller.outputStatus().commands);
    if (k == kSteps) break;

    const uuvtrack::Reference<Scalar> ref = reference(t);
    // The pose error of every DoF (a passive DoF too: its error is the vehicle's).
    addError(errors, uuvtrack::poseError(eta, ref.eta_d), k >= kSteps / 2);

    // The controller step: counted at every sample, its stack measured once (at the second
    // sample, which takes the full path).
    StepMeter meter;
    meter.start(k == 1);
    const typename V::VecN u = controllerStep<V::kThrusters>(controller, t, eta, nu, ref);
    meter.stop(result.step, result.step_stack);
    countSaturated(controller, saturated, dof_saturated);
    plantPeriod(meter, plant, t, u, eta, nu, result.plant);
  }

  printThrusterSummary(line, tag, errors, controller, kSteps, saturated, dof_saturated);
}

/// The image's main(): the banner, the two runs, the M4's counts under the names
/// step_edlismc and step_dlismc.
template <class V>
__attribute__((always_inline)) inline int runImage(const char* banner, const char* step_edlismc,
                                                   const char* step_dlismc) {
  using S = ImageStorage<V>;
  fw_line& line = S::line;
  fw_line_clear(&line);

  fw_counter_init();
  const std::uint32_t ticks_per_1024 = fw_counter_calibrate();

  fw_line_str(&line, banner);
  fw_line_flush(&line);
  setup<V>();

  RunResult edlismc, dlismc;
  run<V>(line, 'E', build<V::kThrusters>(S::edlismc, S::config.get(), true), edlismc);
  run<V>(line, 'D', build<V::kThrusters>(S::dlismc, S::config.get(), false), dlismc);

  if (fw_counter_available()) {
    printCalibration(line, ticks_per_1024);
    printStats(line, step_edlismc, edlismc.step);
    printStats(line, step_dlismc, dlismc.step);
    printStats(line, "plant_period", edlismc.plant);
    printStack(line, edlismc.step_stack);
  }
  fw_line_str(&line, "# done");
  fw_line_flush(&line);
  return 0;
}

}  // namespace image
}  // namespace fw
