// The budgeted step of the standard BlueROV2 image (thruster_image_step.hpp for six
// thrusters), -O2, first on the link line so that its copies of the library's step code are
// the ones linked.
#include "std6_controller.hpp"
#include "thruster_image_step.hpp"

namespace fw {
namespace image {

template const Thrusters<6>::VecN& controllerStep<6>(Thrusters<6>::Controller& controller, float t,
                                                     const Vec6& eta, const Vec6& nu,
                                                     const uuvtrack::Reference<float>& ref);

}  // namespace image
}  // namespace fw
