// uuvtrack firmware example with navigation: the 8-thruster image of main_thrusters.cpp with
// the navigation filter in the loop. At every control sample the constant-gain observer
// (uuvtrack/estimation/navigation_observer.hpp, the gain of presets/bluerov2_nav_gain.hpp)
// predicts with the thrust the thrusters held (B u_sent) and corrects with the sensors that
// arrived: depth, attitude and angular rate every sample, body velocity every other sample
// (the bluerov2_nav suite: 10 Hz and the DVL at 5 Hz, no horizontal position fix), each the
// plant's true value plus seeded uniform noise of the suite's standard deviation; the
// controller is fed the estimate, not the truth. Same source for the Cortex-M4F and the host.
//
// Two runs, as main_thrusters.cpp: E = EDLISMC with the per-thruster gate (counted,
// budgeted), then D = DLISMC (time-triggered, the tight host-vs-M4 cross-check).
//
//   T <E|D> <t> <x> <y> <z> <phi> <theta> <psi> <n_1> ... <n_8>  every 1 s (true pose)
//   S <E|D> ...  summary (tracking errors of the true pose, commands, saturation, rejected)
//   N <E|D> ...  estimate errors (rms of estimate - truth: position, angles, velocity, rate)
//   I ...        instruction counts (M4 only): filter + controller per sample (the budget),
//                filter alone, controller alone
//   M ...        stack high-water marks (M4 only)
//
// Uses only include/uuvtrack/ (and the platform layer of this folder). No heap.
#include <cstdint>

#include <cmath>

#include "heavy_controller.hpp"
#include "heavy_step.hpp"
#include "platform.h"
#include "run_report.hpp"
#include "static_instance.hpp"
#include "thruster_report.hpp"
#include "thruster_run.hpp"
#include "trace.h"
#include "uuvtrack/estimation/presets/bluerov2_nav.hpp"
#include "uuvtrack/estimation/presets/bluerov2_nav_gain.hpp"

namespace {

using fw::heavy::Controller;
using fw::heavy::controllerStep;
using fw::heavy::filterStep;
using fw::heavy::Observer;
using fw::heavy::Scalar;
using fw::heavy::Vec6;
using fw::heavy::VecN;

fw::StaticInstance<fw::heavy::Config> g_config;
fw::StaticInstance<Controller> g_edlismc;
fw::StaticInstance<Controller> g_dlismc;
fw::StaticInstance<fw::image::Plant<fw::heavy::Vehicle>> g_plant;
fw::StaticInstance<fw::heavy::Model> g_model;  // the observer's model (the controller's copy)
fw::StaticInstance<Observer> g_observer;
uuvtrack::NavMeasurement<fw::heavy::Scalar> g_z;  // the sensors' values of one sample
fw_line g_line;  // the trace line buffer (static: 260 bytes off the stack)

// The configuration and the plant. The configuration is the compile-time preset of
// heavy_controller.hpp, checked in full by the host test (tests/control/
// test_firmware_thrusters.cpp); validating it again here would cost this image 1.5 KB of
// text it does not have (the C facade, whose caller passes parameters, validates them).
__attribute__((noinline)) void setup() {
  const fw::heavy::Config& config = g_config.emplaceFrom(fw::heavy::defaultConfig);
  g_plant.emplace(config.vehicle, config.thrusters.geometry());
  g_model.emplace(config.vehicle);
  static fw::StaticInstance<Observer::Gain> gain;  // filled in place: 1 KiB off the stack
  uuvtrack::bluerov2NavObserverGain(gain.emplace());
  g_observer.emplace(g_model.get(), gain.get());
}

// Seeded uniform noise of standard deviation sigma (a 32-bit LCG: the same draws on both
// builds).
struct Noise {
  std::uint32_t s = 12345u;
  Scalar operator()(Scalar sigma) {
    s = s * 1664525u + 1013904223u;
    const Scalar u = Scalar(s >> 8) * Scalar(1.0 / 16777216.0);  // [0, 1)
    return sigma * Scalar(1.7320508) * (Scalar(2) * u - Scalar(1));
  }
};

// The suite's measurements of the true state at sample k (bluerov2NavSuite's sigmas). Out
// of line: its 300-byte parameter struct stays out of run()'s frame.
__attribute__((noinline)) void measure(Noise& noise, int k, const Vec6& eta, const Vec6& nu,
                                       uuvtrack::NavMeasurement<Scalar>& z) {
  const uuvtrack::NavigationFilterParams<Scalar> p = uuvtrack::bluerov2NavSuite<Scalar>();
  z.eta(2) = eta(2) + noise(p.depth.sigma);
  for (int i = 3; i < 6; ++i) z.eta(i) = eta(i) + noise(p.attitude.sigmaOf(i));
  for (int i = 0; i < 3; ++i) z.nu(i) = nu(i) + noise(p.velocity.sigma);
  for (int i = 3; i < 6; ++i) z.nu(i) = nu(i) + noise(p.angular_rate.sigma);
  z.arrivedOf(uuvtrack::NavSensor::kDepth) = true;
  z.arrivedOf(uuvtrack::NavSensor::kAttitude) = true;
  z.arrivedOf(uuvtrack::NavSensor::kAngularRate) = true;
  z.arrivedOf(uuvtrack::NavSensor::kVelocity) = k % 2 == 0;
}

// rms of estimate - truth over the second half of the run.
struct NavErrors {
  Scalar pos = 0, ang = 0, vel = 0, rate = 0;
  std::uint32_t n = 0;
  void add(const Observer::Vec12& x, const Vec6& eta, const Vec6& nu) {
    for (int i = 0; i < 3; ++i) {
      const Scalar ep = x(i) - eta(i), ea = Observer::wrapAngle(x(3 + i) - eta(3 + i));
      const Scalar ev = x(6 + i) - nu(i), er = x(9 + i) - nu(3 + i);
      pos += ep * ep;
      ang += ea * ea;
      vel += ev * ev;
      rate += er * er;
    }
    ++n;
  }
};

struct RunResult {
  fw::StepStats nav_step;  // filter + controller
  fw::StepStats filter;
  fw::StepStats step;
  fw::StepStats plant;
  std::uint32_t step_stack = 0;
  std::uint32_t filter_stack = 0;
};

// 100 s of the helix with `controller`. Prints the trace and summary.
__attribute__((noinline)) void run(fw_line& line, char tag, Controller& controller,
                                   RunResult& result) {
  const fw::image::Plant<fw::heavy::Vehicle>& plant = g_plant.get();

  Vec6 eta, nu;
  fw::image::initialState(eta, nu);
  Observer& observer = g_observer.get();
  observer.reset(eta, nu);  // the start is known (as in the nav scenarios, to 0.1 m)
  Noise noise;
  NavErrors nav;
  Vec6 tau_held = Vec6::Zero();
  fw::ErrorStats errors;
  std::uint32_t saturated = 0, dof_saturated = 0;

  for (int k = 0; k <= fw::image::kSteps; ++k) {
    const Scalar t = Scalar(k) * fw::image::kPeriod;
    if (k % fw::image::kTraceEvery == 0)
      fw::traceLine(line, tag, t, eta, controller.outputStatus().commands);
    if (k == fw::image::kSteps) break;

    const uuvtrack::Reference<Scalar> ref = fw::image::reference(t);
    fw::addError(errors, uuvtrack::poseError(eta, ref.eta_d), k >= fw::image::kSteps / 2);

    // The filter, then the controller on the estimate: each counted at every sample, the
    // stack of each measured once (at the second sample, which takes the full path).
    uuvtrack::NavMeasurement<Scalar>& z = g_z;
    measure(noise, k, eta, nu, z);
    fw::StepMeter meter;
    meter.start(k == 1);
    const Observer::Vec12& x =
        filterStep(observer, tau_held, z, k == 0 ? Scalar(0) : fw::image::kPeriod);
    meter.stop(result.filter, result.filter_stack);
    const Vec6 eta_hat = x.head<6>(), nu_hat = x.segment<6>(6);
    if (k >= fw::image::kSteps / 2) nav.add(x, eta, nu);
    meter.start(k == 1);
    const VecN u = controllerStep(controller, t, eta_hat, nu_hat, ref);
    meter.stop(result.step, result.step_stack);
    result.nav_step.add(result.filter.last + result.step.last);
    tau_held = controller.outputStatus().tau_sent;
    fw::image::countSaturated(controller, saturated, dof_saturated);
    fw::image::plantPeriod(meter, plant, t, u, eta, nu, result.plant);
  }

  fw::printThrusterSummary(line, tag, errors, controller, fw::image::kSteps, saturated,
                           dof_saturated);
  using std::sqrt;
  const Scalar n3 = Scalar(3 * (nav.n > 0 ? nav.n : 1));
  fw_line_str(&line, "N ");
  fw_line_char(&line, tag);
  fw_line_str(&line, " est_pos_rms=");
  fw_line_fixed(&line, sqrt(nav.pos / n3), 4);
  fw_line_str(&line, " est_ang_rms=");
  fw_line_fixed(&line, sqrt(nav.ang / n3), 4);
  fw_line_str(&line, " est_vel_rms=");
  fw_line_fixed(&line, sqrt(nav.vel / n3), 4);
  fw_line_str(&line, " est_rate_rms=");
  fw_line_fixed(&line, sqrt(nav.rate / n3), 4);
  fw_line_str(&line, " rejected_steps=");
  fw_line_u32(&line, observer.status().rejected_steps);
  fw_line_flush(&line);
}

}  // namespace

int main() {
  fw_line& line = g_line;
  fw_line_clear(&line);

  fw_counter_init();
  const std::uint32_t ticks_per_1024 = fw_counter_calibrate();

  fw_line_str(&line,
              "# uuvtrack firmware example: BlueROV2 Heavy, 8 thrusters, helix, T = 0.1 s, 100 s,"
              " navigation observer in the loop; E = EDLISMC per thruster, D = DLISMC");
  fw_line_flush(&line);
  setup();

  RunResult edlismc, dlismc;
  run(line, 'E', fw::heavy::build(g_edlismc, g_config.get(), true), edlismc);
  run(line, 'D', fw::heavy::build(g_dlismc, g_config.get(), false), dlismc);

  if (fw_counter_available()) {
    fw::printCalibration(line, ticks_per_1024);
    fw::printStats(line, "nav_step_edlismc_thr8", edlismc.nav_step);
    fw::printStats(line, "filter_step_thr8", edlismc.filter);
    fw::printStats(line, "controller_step_edlismc_thr8", edlismc.step);
    fw::printStats(line, "controller_step_dlismc_thr8", dlismc.step);
    fw::printStats(line, "plant_period", edlismc.plant);
    fw::printStack(line, edlismc.step_stack);
    fw_line_str(&line, "M filter_step_stack_bytes=");
    fw_line_u32(&line, edlismc.filter_stack);
    fw_line_flush(&line);
  }
  fw_line_str(&line, "# done");
  fw_line_flush(&line);
  return 0;
}
