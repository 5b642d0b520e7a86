#pragma once
// The budgeted step of the 8-thruster examples, in its own translation unit (heavy_step.cpp,
// -O2, first on the link line so that its copies of the library's step code are the ones
// linked) while the programs around it are built for size.
#include "heavy_controller.hpp"
#include "uuvtrack/estimation/navigation_observer.hpp"
#include "uuvtrack/guidance/reference.hpp"

namespace fw {
namespace heavy {

/// One control period (law, allocation, per-thruster gate): image::controllerStep() for
/// eight thrusters (heavy_step.cpp). Out of line, so that its instructions and its stack use
/// are its own.
inline const VecN& controllerStep(Controller& controller, float t, const Vec6& eta, const Vec6& nu,
                                  const uuvtrack::Reference<float>& ref) {
  return image::controllerStep<kThrusters>(controller, t, eta, nu, ref);
}

/// The navigation filter of the nav image (main_nav.cpp): the constant-gain observer on the
/// controller's model.
using Observer = uuvtrack::NavigationObserver<Model>;

/// One filter step: observer.update(tau, z, dt), out of line like controllerStep.
const Observer::Vec12& filterStep(Observer& observer, const uuvtrack::Vector6<float>& tau,
                                  const uuvtrack::NavMeasurement<float>& z, float dt);

}  // namespace heavy
}  // namespace fw
