#pragma once
// The one-time code of the thruster images (thruster_image.hpp): tune(), build() and the
// plant. Included by the vehicles' setup units only (heavy_setup.cpp, std6_setup.cpp, -Os),
// which instantiate it for their vehicle.
#include "rk4_step.hpp"
#include "thruster_image.hpp"
#include "uuvtrack/kinematics/euler_zyx.hpp"

namespace fw {
namespace image {

// Inlined into the vehicle's defaultConfig() (as when each wrote it out: the same code).
template <int N>
__attribute__((always_inline)) inline void tune(typename Thrusters<N>::Config& c,
                                                const Tuning& tuning) {
  // One table copied into the six vectors (smaller than 36 comma-initialised elements).
  using Gains = Eigen::Map<const uuvtrack::Vector6<float>>;
  uuvtrack::DualLoopIsmcParams<float>& g = c.controller.ismc;
  g.location.alpha1 = Gains(tuning.gains[0]);
  g.location.alpha2 = Gains(tuning.gains[1]);
  g.location.eps = Gains(tuning.gains[2]);
  g.speed.alpha1 = Gains(tuning.gains[3]);
  g.speed.alpha2 = Gains(tuning.gains[4]);
  g.speed.eps = Gains(tuning.gains[5]);
  g.coupling = uuvtrack::CouplingAcceleration::kMeasured;  // the files' `coupling: measured`
  // trigger.min_interval: 0, ControllerParams' default (the files').
  c.controller.trigger.policy.kind = uuvtrack::TriggerPolicy::kFiltered;
  c.controller.trigger.policy.filter_time_constant = tuning.filter_time_constant;
  c.thrusters.allocation = uuvtrack::SaturationMethod::kScale;
  c.thrusters.trigger = uuvtrack::ThrusterTrigger::kPerThruster;
  c.thrusters.sigma = tuning.sigma;
  c.thrusters.xi = tuning.xi;
}

/// The law's parts (model, actuation with its allocator) are built in static scratch storage
/// first, so no multi-kilobyte temporary is ever on the stack, and the law itself in place
/// inside the controller (Controller builds its law from the arguments after the setup: no
/// copy).
template <int N>
typename Thrusters<N>::Controller& build(StaticInstance<typename Thrusters<N>::Controller>& slot,
                                         const typename Thrusters<N>::Config& c,
                                         bool event_triggered) {
  static StaticInstance<Model> model;  // trivial: zero-initialised, no guard, no destructor
  static StaticInstance<uuvtrack::Allocator<float, N>> allocator;
  static StaticInstance<typename Thrusters<N>::Actuation> actuation;
  model.emplace(c.vehicle);
  allocator.emplaceFrom([&] { return c.thrusters.allocator(); });
  actuation.emplace(allocator.get(), c.controller.tau_max, c.thrusters.allocation);
  return slot.emplace(c.controller, c.thrusters, event_triggered, model.get(), actuation.get());
}

template <class V>
Plant<V>::Plant(const uuvtrack::GeneralVehicleParams<Scalar>& vehicle,
                const uuvtrack::ThrusterConfig<Scalar, N>& thrusters)
    : model_(vehicle), B_(thrusters.matrix()) {}

template <class V>
void Plant<V>::step(Scalar t0, const VecU& u, Vec6& eta, Vec6& nu) const {
  using Vec12 = Eigen::Matrix<Scalar, 12, 1>;
  const Vec6 tau = B_.lazyProduct(u);
  const Scalar h = kPeriod / Scalar(kSubsteps);
  const auto f = [&](Scalar t, const Vec12& x) {
    Vec12 x_dot;
    Vec6 eta_dot, nu_dot;
    derivative(t, tau, x.template head<6>(), x.template tail<6>(), eta_dot, nu_dot);
    x_dot.template head<6>() = eta_dot;
    x_dot.template tail<6>() = nu_dot;
    return x_dot;
  };
  Vec12 x;
  x.template head<6>() = eta;
  x.template tail<6>() = nu;
  for (int i = 0; i < kSubsteps; ++i) uuvtrack_support::rk4Step(f, t0 + Scalar(i) * h, h, x);
  eta = x.template head<6>();
  nu = x.template tail<6>();
}

template <class V>
void Plant<V>::derivative(Scalar t, const Vec6& tau, const Vec6& eta, const Vec6& nu, Vec6& eta_dot,
                          Vec6& nu_dot) const {
  uuvtrack::etaDot(eta, nu, eta_dot);
  nu_dot = model_.accelerations(eta, nu, tau, disturbance<V>(t));
}

}  // namespace image
}  // namespace fw
