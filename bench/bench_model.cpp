/// \file
/// Model and plant benchmarks: Model<S>::accelerations (eq. (5)-(6)) and the simulator's
/// right-hand side CvodePlant::evalRhs (the function CVODE calls), on measured states.
#include <algorithm>
#include <vector>

#include <benchmark/benchmark.h>

#include "fixtures.hpp"
#include "op_counts.hpp"
#include "plant/erk_plant.hpp"
#include "plant/plant.hpp"
#include "shared_trig_rhs.hpp"

namespace uuvtrack::bench {
namespace {

constexpr const char* kScenario = "scenario1";

/// Model<S>::accelerations(eta, nu, tau, tau_d) with the plant's parameters.
template <class S>
void BM_ModelAccelerations(benchmark::State& state) {
  const auto& in = recordedInputs<S>(kScenario, ControllerKind::kEdlismc);
  const Model<S> model(castParams<VehicleParams, S>(scenario(kScenario).plant));
  Vector6<S> tau, tau_d;
  tau << S(20), S(-10), S(5), S(1), S(-2), S(3);
  tau_d << S(3), S(-2), S(1), S(0.5), S(-0.2), S(0.1);
  std::size_t k = 0;
  const AllocationProbe probe;
  for (auto _ : state) {
    const ControlInput<S>& c = in[k];
    benchmark::DoNotOptimize(model.accelerations(c.eta, c.nu, tau, tau_d).data());
    benchmark::ClobberMemory();
    if (++k == in.size()) k = 0;
  }
  probe.report(state);
  state.counters["flop"] = kModelAccelerations.flop;
  state.counters["trig"] = kModelAccelerations.trig;
}

/// CvodePlant::evalRhs: eta_dot = J(eta) nu, nu_dot = accelerations(..., disturbance(t)).
void BM_PlantRhs(benchmark::State& state) {
  const sim::Scenario& sc = scenario(kScenario);
  const auto& in = recordedInputs<double>(kScenario, ControllerKind::kEdlismc);
  sim::CvodePlant plant(sc.plant, sc.disturbance, sc.solver, sc.cos_theta_min, sc.thrust_limit);
  sim::Vec12 x;
  x << sc.eta0, sc.nu0;
  Vector6<double> tau;
  tau << 20, -10, 5, 1, -2, 3;
  plant.advance(0.0, 0.1, tau, x);  // sets the held thrust
  std::vector<sim::Vec12> xs;
  for (const ControlInput<double>& c : in) {
    sim::Vec12 s;
    s << c.eta, c.nu;
    xs.push_back(s);
  }
  sim::Vec12 xdot;
  std::size_t k = 0;
  const AllocationProbe probe;
  for (auto _ : state) {
    benchmark::DoNotOptimize(plant.evalRhs(in[k].t + 0.05, xs[k].data(), xdot.data()));
    benchmark::ClobberMemory();
    if (++k == in.size()) k = 0;
  }
  probe.report(state);
  state.counters["flop"] = kPlantRhs.flop;
  state.counters["trig"] = kPlantRhs.trig;
}

/// ErkPlant::evalRhs, the fast form of PlantRhs (the per-period work of beginPeriod,
/// 12 trig calls, outside the loop: advance() does it once per control period), at times
/// within one period. The set-up checks it against CvodePlant::derivative.
void BM_PlantRhsFast(benchmark::State& state) {
  const sim::Scenario& sc = scenario(kScenario);
  const auto& in = recordedInputs<double>(kScenario, ControllerKind::kEdlismc);
  sim::SolverOptions o = sim::fastSolverOptions(sc.solver);
  sim::ErkPlant plant(sc.plant, sc.disturbance, o, sc.cos_theta_min, sc.thrust_limit);
  const sim::CvodePlant exact(sc.plant, sc.disturbance, sc.solver, sc.cos_theta_min,
                              sc.thrust_limit);
  sim::Vec12 x;
  x << sc.eta0, sc.nu0;
  Vector6<double> tau;
  tau << 20, -10, 5, 1, -2, 3;
  const double t0 = 0.0, T = sc.control_period;
  plant.advance(t0, T, tau, x);  // anchors the period [0, T] with tau held
  std::vector<sim::Vec12> xs;
  for (const ControlInput<double>& c : in) {
    sim::Vec12 s;
    s << c.eta, c.nu;
    xs.push_back(s);
  }
  double worst = 0;
  sim::Vec12 xdot;
  for (std::size_t k = 0; k < xs.size(); ++k) {
    const double t = t0 + T * static_cast<double>(k % 11) / 10.0;
    plant.evalRhs(t, xs[k].data(), xdot.data());
    const sim::Vec12 b = exact.derivative(t, xs[k], tau);
    worst = std::max(worst, (xdot - b).cwiseAbs().maxCoeff() / (1.0 + b.cwiseAbs().maxCoeff()));
  }
  if (!(worst < 1e-12)) {
    state.SkipWithError("fast RHS differs from CvodePlant::derivative");
    return;
  }
  std::size_t k = 0;
  int j = 0;
  const AllocationProbe probe;
  for (auto _ : state) {
    benchmark::DoNotOptimize(plant.evalRhs(t0 + 0.01 * j, xs[k].data(), xdot.data()));
    benchmark::ClobberMemory();
    if (++k == xs.size()) k = 0;
    if (++j == 10) j = 0;
  }
  probe.report(state);
  state.counters["rel_diff"] = worst;
  state.counters["flop"] = kPlantRhsFast.flop;
  state.counters["trig"] = kPlantRhsFast.trig;
}

/// The shared-trigonometry prototype of the same right-hand side (shared_trig_rhs.hpp),
/// at the 16 RK4 stages' offsets of one period (beginPeriod, 12 trig calls per period, is
/// outside the loop). The set-up checks it against CvodePlant::derivative.
void BM_PlantRhsSharedTrig(benchmark::State& state) {
  const sim::Scenario& sc = scenario(kScenario);
  const auto& in = recordedInputs<double>(kScenario, ControllerKind::kEdlismc);
  constexpr int kSubsteps = 16;
  SharedTrigRhs f(sc, kSubsteps);
  const sim::CvodePlant plant(sc.plant, sc.disturbance, sc.solver, sc.cos_theta_min,
                              sc.thrust_limit);
  Vector6<double> tau;
  tau << 20, -10, 5, 1, -2, 3;
  std::vector<sim::Vec12> xs;
  for (const ControlInput<double>& c : in) {
    sim::Vec12 s;
    s << c.eta, c.nu;
    xs.push_back(s);
  }
  const double t0 = 37.0, h = sc.control_period / kSubsteps;
  f.beginPeriod(t0);
  double worst = 0;
  for (std::size_t k = 0; k < xs.size(); ++k) {
    const int j = static_cast<int>(k % (2 * kSubsteps + 1));
    const sim::Vec12 a = f(j, xs[k], tau);
    const sim::Vec12 b = plant.derivative(t0 + 0.5 * h * j, xs[k], tau);
    worst = std::max(worst, (a - b).cwiseAbs().maxCoeff() / (1.0 + b.cwiseAbs().maxCoeff()));
  }
  if (!(worst < 1e-12)) {
    state.SkipWithError("shared-trig RHS differs from CvodePlant::derivative");
    return;
  }
  std::size_t k = 0;
  int j = 0;
  const AllocationProbe probe;
  for (auto _ : state) {
    benchmark::DoNotOptimize(f(j, xs[k], tau).data());
    benchmark::ClobberMemory();
    if (++k == xs.size()) k = 0;
    if (++j > 2 * kSubsteps) j = 0;
  }
  probe.report(state);
  state.counters["rel_diff"] = worst;
  state.counters["flop"] = kPlantRhsSharedTrig.flop;
  state.counters["trig"] = kPlantRhsSharedTrig.trig;
}

BENCHMARK(BM_ModelAccelerations<double>);
BENCHMARK(BM_ModelAccelerations<float>);
BENCHMARK(BM_PlantRhs);
BENCHMARK(BM_PlantRhsSharedTrig);
BENCHMARK(BM_PlantRhsFast);

}  // namespace
}  // namespace uuvtrack::bench
