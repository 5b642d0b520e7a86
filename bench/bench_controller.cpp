/// \file
/// Controller benchmarks: one control period of each controller kind (Controller::update),
/// the two loops and the event-trigger gate of EDLISMC on their own, in float and double.
/// Inputs are the measured states of a closed-loop run of scenario 1, replayed in a cycle
/// (the controller is reset when the replay wraps, once per 1000 steps).
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include <benchmark/benchmark.h>

#include "fixtures.hpp"
#include "op_counts.hpp"

namespace uuvtrack::bench {
namespace {

constexpr const char* kScenario = "scenario1";

template <class S>
ControllerParams<S> paramsFor(ControllerKind kind) {
  return castParams<ControllerParams, S>(scenario(kScenario).controller(kind));
}

/// sim::KindController<S>::update, the whole control period (loops + gate + status).
template <class S>
void BM_ControllerStep(benchmark::State& state, ControllerKind kind) {
  const auto& in = recordedInputs<S>(kScenario, kind);
  sim::KindController<S> ctrl(paramsFor<S>(kind));
  std::size_t k = 0;
  const AllocationProbe probe;
  for (auto _ : state) {
    const ControlInput<S>& c = in[k];
    benchmark::DoNotOptimize(ctrl.update(c.t, c.eta, c.nu, c.ref).data());
    benchmark::ClobberMemory();
    if (++k == in.size()) {
      k = 0;
      ctrl.reset();
    }
  }
  probe.report(state);
  const OpCount ops = controllerOps(kind);
  state.counters["flop"] = ops.flop;
  state.counters["trig"] = ops.trig;
}

/// LocationLoop<S>::compute + commit (eq. (7)-(23), analytic nu_d_dot).
template <class S>
void BM_LocationLoop(benchmark::State& state) {
  const auto& in = recordedInputs<S>(kScenario, ControllerKind::kEdlismc);
  const ControllerParams<S> p = paramsFor<S>(ControllerKind::kEdlismc);
  LocationLoop<S> loop(p.ismc.location, p.period, p.cos_theta_min);
  std::size_t k = 0;
  const AllocationProbe probe;
  for (auto _ : state) {
    const ControlInput<S>& c = in[k];
    benchmark::DoNotOptimize(loop.compute(c.eta, c.nu, c.ref).data());
    loop.commit(false);
    benchmark::ClobberMemory();
    if (++k == in.size()) {
      k = 0;
      loop.reset();
    }
  }
  probe.report(state);
  state.counters["flop"] = kLocationLoop.flop;
  state.counters["trig"] = kLocationLoop.trig;
}

/// SpeedLoop<S>::compute + commit (eq. (24)-(38)) on the nu_d, nu_d_dot the location loop
/// produced for the same samples.
template <class S>
void BM_SpeedLoop(benchmark::State& state) {
  const auto& in = recordedInputs<S>(kScenario, ControllerKind::kEdlismc);
  const ControllerParams<S> p = paramsFor<S>(ControllerKind::kEdlismc);
  std::vector<Vector6<S>> nu_d, nu_d_dot;
  {
    LocationLoop<S> loop(p.ismc.location, p.period, p.cos_theta_min);
    for (const ControlInput<S>& c : in) {
      nu_d.push_back(loop.compute(c.eta, c.nu, c.ref));
      nu_d_dot.push_back(loop.nuDDot());
      loop.commit(false);
    }
  }
  SpeedLoop<S> loop(p.ismc, p.model, p.tau_max, p.period);
  std::size_t k = 0;
  const AllocationProbe probe;
  for (auto _ : state) {
    const ControlInput<S>& c = in[k];
    benchmark::DoNotOptimize(loop.compute(c.eta, c.nu, nu_d[k], nu_d_dot[k]).data());
    loop.commit();
    benchmark::ClobberMemory();
    if (++k == in.size()) {
      k = 0;
      loop.reset();
    }
  }
  probe.report(state);
  state.counters["flop"] = kSpeedLoop.flop;
  state.counters["trig"] = kSpeedLoop.trig;
}

/// EventTriggerGate<S, 6>::update (eq. (39)-(41)) on the thrust DLISMC computed.
template <class S>
void BM_EventTriggerGate(benchmark::State& state) {
  const auto& in = recordedInputs<S>(kScenario, ControllerKind::kEdlismc);
  const ControllerParams<S> p = paramsFor<S>(ControllerKind::kEdlismc);
  std::vector<Vector6<S>> tau;
  {
    DualLoopIsmc<S> ismc(p);
    for (const ControlInput<S>& c : in) tau.push_back(ismc.update(c.t, c.eta, c.nu, c.ref));
  }
  EventTriggerGate<S, 6> gate(p.trigger.sigma, p.trigger.xi, p.trigger.min_interval);
  std::size_t k = 0;
  const AllocationProbe probe;
  for (auto _ : state) {
    benchmark::DoNotOptimize(gate.update(in[k].t, tau[k]).data());
    benchmark::ClobberMemory();
    if (++k == in.size()) {
      k = 0;
      gate.reset();
    }
  }
  probe.report(state);
  state.counters["flop"] = kGate.flop;
  state.counters["trig"] = kGate.trig;
}

/// One libm sine, the unit of the trigonometric part of every count.
template <class S>
void BM_Sin(benchmark::State& state) {
  using std::sin;
  S x = S(0.3);
  for (auto _ : state) {
    benchmark::DoNotOptimize(x);
    S y = sin(x);
    benchmark::DoNotOptimize(y);
  }
}

// BENCHMARK_CAPTURE takes no template arguments: register the kind x scalar grid by hand.
const bool kRegistered = [] {
  const std::pair<const char*, ControllerKind> kinds[] = {{"edlismc", ControllerKind::kEdlismc},
                                                          {"dlismc", ControllerKind::kDlismc},
                                                          {"pid", ControllerKind::kPid},
                                                          {"dlpid", ControllerKind::kDlpid}};
  for (const auto& [name, kind] : kinds) {
    const ControllerKind k = kind;
    benchmark::RegisterBenchmark((std::string("BM_ControllerStep<double>/") + name).c_str(),
                                 [k](benchmark::State& s) { BM_ControllerStep<double>(s, k); });
    benchmark::RegisterBenchmark((std::string("BM_ControllerStep<float>/") + name).c_str(),
                                 [k](benchmark::State& s) { BM_ControllerStep<float>(s, k); });
  }
  return true;
}();
BENCHMARK(BM_LocationLoop<double>);
BENCHMARK(BM_LocationLoop<float>);
BENCHMARK(BM_SpeedLoop<double>);
BENCHMARK(BM_SpeedLoop<float>);
BENCHMARK(BM_EventTriggerGate<double>);
BENCHMARK(BM_EventTriggerGate<float>);
/// sin and cos of one angle (GCC turns the pair into one sincos call).
template <class S>
void BM_SinCos(benchmark::State& state) {
  using std::cos;
  using std::sin;
  S x = S(0.3);
  for (auto _ : state) {
    benchmark::DoNotOptimize(x);
    S s = sin(x), c = cos(x);
    benchmark::DoNotOptimize(s);
    benchmark::DoNotOptimize(c);
  }
}

BENCHMARK(BM_Sin<double>);
BENCHMARK(BM_Sin<float>);
BENCHMARK(BM_SinCos<double>);
BENCHMARK(BM_SinCos<float>);

}  // namespace
}  // namespace uuvtrack::bench
