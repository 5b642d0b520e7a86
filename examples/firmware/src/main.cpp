// uuvtrack firmware example: the EDLISMC controller (StaticController<float, kEdlismc>: the
// kind fixed at compile time, no PID code linked) run at 10 Hz for 100 s of scenario 1 against a
// copy of the plant integrated inside the program (RK4, 0.01 s substeps). The same source builds
// for the Cortex-M4F (QEMU mps2-an386, m4/) and for the host (host/), and both print the same
// trace.
//
// Two runs: E = EDLISMC (the firmware under test: counted, budgeted), then D = DLISMC (the
// same dual loop, time-triggered). D has no trigger decisions, so host and M4 stay within
// float rounding of each other for the whole run; it is the tight numerical cross-check
// of the port. E's gate turns a last-bit difference into a different event sequence
// (docs/firmware.md), so E is compared with a looser tolerance.
//
//   T <E|D> <t> <x> <y> <z> <phi> <theta> <psi> <n_X> <n_Y> <n_Z> <n_K> <n_M> <n_N>  every 1 s
//   S <E|D> ...  summary (errors, events, saturation, rejected samples)
//   I ...        instruction counts (M4 only: per controller step, per plant period)
//   M ...        stack high-water marks (M4 only)
//
// Uses only include/uuvtrack/ (and the small platform layer of this folder). No heap: the
// controller and the plant live in static storage; everything else is on the stack.
#include <cstdint>
#include <type_traits>

#include "platform.h"
#include "run_report.hpp"
#include "scenario1.hpp"
#include "static_instance.hpp"
#include "trace.h"
#include "uuvtrack/control/controller_presets.hpp"
#include "uuvtrack/control/controller_validation.hpp"
#include "uuvtrack/control/static_controller.hpp"

#ifdef UUVTRACK_FW_NEGATIVE_HEAP
// Negative tests of scripts/firmware-ci.sh (UUVTRACK_FW_NEGATIVE=heap|double): a dynamic-size
// Eigen vector, or double arithmetic, on the step path. These builds must fail (link error
// or symbol check), never pass.
#include <Eigen/Core>
#endif

namespace {

using fw::Scalar;
using fw::Vec6;

// E and D are both DualLoopIsmc behind the six-channel output (D time-triggered): one Controller
// type underneath, so run() and the step path are compiled once for both.
// The gates compile the default's trigger rule (confirmed) and no other.
constexpr uuvtrack::TriggerRuleSet kRules =
    uuvtrack::kTriggerRules<uuvtrack::TriggerPolicy::kConfirmed>;
using Edlismc = uuvtrack::StaticController<Scalar, uuvtrack::ControllerKind::kEdlismc, kRules>;
using Dlismc = uuvtrack::StaticController<Scalar, uuvtrack::ControllerKind::kDlismc, kRules>;
using DualLoop = Edlismc::Base;
static_assert(std::is_same<DualLoop, Dlismc::Base>::value, "E and D share the step path");

fw::StaticInstance<Edlismc> g_edlismc;
fw::StaticInstance<Dlismc> g_dlismc;
fw::StaticInstance<fw::Plant> g_plant;
fw_line g_line;  // the trace line buffer (static: 260 bytes off the stack)

#if defined(UUVTRACK_FW_NEGATIVE_HEAP) || defined(UUVTRACK_FW_NEGATIVE_DOUBLE)
volatile float g_sink;
#endif
#ifdef UUVTRACK_FW_NEGATIVE_DOUBLE
volatile double g_gain = 1.5;
#endif

// One control period on the step path, kept out of line so that its stack use is its own.
__attribute__((noinline)) const Vec6& controllerStep(DualLoop& controller, Scalar t,
                                                     const Vec6& eta, const Vec6& nu,
                                                     const uuvtrack::Reference<Scalar>& ref) {
  const Vec6& tau = controller.update(t, eta, nu, ref);
#ifdef UUVTRACK_FW_NEGATIVE_HEAP
  Eigen::VectorXf copy = tau;  // heap allocation: must be caught
  g_sink = copy.sum();
#endif
#ifdef UUVTRACK_FW_NEGATIVE_DOUBLE
  g_sink = static_cast<float>(g_gain * static_cast<double>(tau(0)));  // software double: caught
#endif
  return tau;
}

// Builds the controller C (its kind is C::kKind) in `slot` and the plant; returns it, or
// nullptr on invalid parameters. The parameters only live on the stack here.
template <class C>
__attribute__((noinline)) C* setup(fw_line& line, fw::StaticInstance<C>& slot) {
  const uuvtrack::ControllerParams<Scalar> params =
      uuvtrack::defaultControllerParams<Scalar>(C::kKind);
  const uuvtrack::ValidationResult valid = C::validate(params);
  if (!valid.ok) {
    fw_line_str(&line, "E invalid parameter ");
    fw_line_str(&line, valid.field);
    fw_line_str(&line, ": ");
    fw_line_str(&line, valid.message ? valid.message : "?");
    fw_line_flush(&line);
    return nullptr;
  }
  g_plant.emplace(uuvtrack::VehicleParams<Scalar>{});
  return &slot.emplace(params);
}

struct RunResult {
  fw::StepStats step;
  fw::StepStats plant;
  std::uint32_t step_stack = 0;
};

// 100 s of scenario 1 with `controller`. Prints the trace and summary.
__attribute__((noinline)) void run(fw_line& line, char tag, DualLoop& controller,
                                   RunResult& result) {
  const fw::Plant& plant = g_plant.get();

  Vec6 eta, nu;
  fw::initialState(eta, nu);
  fw::ErrorStats errors;
  std::uint32_t saturated_samples = 0;

  for (int k = 0; k <= fw::kSteps; ++k) {
    const Scalar t = Scalar(k) * fw::kPeriod;
    if (k % fw::kTraceEvery == 0) fw::traceLine(line, tag, t, eta, controller.outputStatus().count);
    if (k == fw::kSteps) break;

    const uuvtrack::Reference<Scalar> ref = fw::reference(t);

    // Errors of the state the controller sees at t_k (for the summary).
    fw::addError(errors, uuvtrack::poseError(eta, ref.eta_d), k >= fw::kSteps / 2);

    // The controller step (location loop, speed loop, gate): counted at every sample, its
    // stack measured once (at the second sample, which takes the full path).
    fw::StepMeter meter;
    meter.start(k == 1);
    const Vec6 tau = controllerStep(controller, t, eta, nu, ref);
    meter.stop(result.step, result.step_stack);
    for (bool s : controller.status().saturated) saturated_samples += s ? 1u : 0u;

    // The plant over [t_k, t_k+1) with tau held.
    std::uint32_t unused = 0;
    meter.start(false);
    plant.step(t, tau, eta, nu);
    meter.stop(result.plant, unused);
  }

  const auto& trig = controller.outputStatus();
  std::uint32_t events = 0;
  for (std::uint32_t c : trig.count) events += c;
  fw_line_str(&line, "S ");
  fw_line_char(&line, tag);
  fw::printErrors(line, errors);
  fw_line_str(&line, " events=");
  fw_line_u32(&line, events);
  fw_line_str(&line, " samples=");
  fw_line_u32(&line, static_cast<std::uint32_t>(6 * fw::kSteps));
  fw_line_str(&line, " saturated=");
  fw_line_u32(&line, saturated_samples);
  fw_line_str(&line, " rejected=");
  fw_line_u32(&line, controller.status().rejected_samples);
  fw_line_flush(&line);
}

}  // namespace

int main() {
  fw_line& line = g_line;
  fw_line_clear(&line);

  fw_counter_init();
  const std::uint32_t ticks_per_1024 = fw_counter_calibrate();

  fw_line_str(&line,
              "# uuvtrack firmware example: scenario 1, T = 0.1 s, 100 s; E = EDLISMC, D = DLISMC");
  fw_line_flush(&line);

  RunResult edlismc, dlismc;
  Edlismc* e = setup(line, g_edlismc);
  if (e == nullptr) return 1;
  run(line, 'E', *e, edlismc);
  Dlismc* d = setup(line, g_dlismc);
  if (d == nullptr) return 1;
  run(line, 'D', *d, dlismc);

  if (fw_counter_available()) {
    fw::printCalibration(line, ticks_per_1024);
    fw::printStats(line, "controller_step_edlismc", edlismc.step);
    fw::printStats(line, "controller_step_dlismc", dlismc.step);
    fw::printStats(line, "plant_period", edlismc.plant);
    fw::printStack(line, edlismc.step_stack);
  }
  fw_line_str(&line, "# done");
  fw_line_flush(&line);
  return 0;
}
