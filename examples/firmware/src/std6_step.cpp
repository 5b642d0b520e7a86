// The budgeted step of the standard BlueROV2 image (std6_controller.hpp), -O2, first on the
// link line so that its copies of the library's step code are the ones linked.
#include "std6_controller.hpp"

namespace fw {
namespace std6 {

const VecN& controllerStep(Controller& controller, float t, const uuvtrack::Vector6<float>& eta,
                           const uuvtrack::Vector6<float>& nu,
                           const uuvtrack::Reference<float>& ref) {
  return controller.update(t, eta, nu, ref);
}

}  // namespace std6
}  // namespace fw
