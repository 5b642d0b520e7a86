// The budgeted steps of the 8-thruster examples (heavy_step.hpp), -O2: the controller step
// (thruster_image_step.hpp for eight thrusters) and the navigation filter step.
#include "heavy_step.hpp"
#include "thruster_image_step.hpp"

namespace fw {
namespace image {

template const Thrusters<8>::VecN& controllerStep<8>(Thrusters<8>::Controller& controller, float t,
                                                     const Vec6& eta, const Vec6& nu,
                                                     const uuvtrack::Reference<float>& ref);

}  // namespace image

namespace heavy {

const Observer::Vec12& filterStep(Observer& observer, const uuvtrack::Vector6<float>& tau,
                                  const uuvtrack::NavMeasurement<float>& z, float dt) {
  return observer.update(tau, z, dt);
}

}  // namespace heavy
}  // namespace fw
