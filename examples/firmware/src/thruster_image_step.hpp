#pragma once
// The budgeted step of the thruster images (thruster_image.hpp). Included by the vehicles'
// step units only (heavy_step.cpp, std6_step.cpp: -O2, first on the link line so that their
// copies of the library's step code are the ones linked), which instantiate it for their N.
#include "thruster_image.hpp"

namespace fw {
namespace image {

template <int N>
const typename Thrusters<N>::VecN& controllerStep(typename Thrusters<N>::Controller& controller,
                                                  float t, const Vec6& eta, const Vec6& nu,
                                                  const uuvtrack::Reference<float>& ref) {
  return controller.update(t, eta, nu, ref);
}

}  // namespace image
}  // namespace fw
