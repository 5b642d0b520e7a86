#pragma once
/// \file
/// Hand counts of the floating-point operations and trigonometric calls per call of each
/// benchmarked function, read from the code (docs/performance.md shows the count per
/// function). flop: one +, -, * or / of floating-point values as written in the source
/// (Eigen's fixed-size products counted in full, zeros included, as Eigen computes them);
/// negation, abs, floor, comparisons and copies are not counted.
/// trig: calls of sin, cos, tan (a sin and a cos of one angle are two calls).

#include "uuvtrack/control/controller_params.hpp"

namespace uuvtrack::bench {

struct OpCount {
  double flop;
  double trig;
};

// Building blocks (docs/performance.md, "Operation counts"):
//   Rzyx 20 flop 6 trig; Tzyx 5 flop 4 trig; TzyxInv 2 flop 4 trig; J 25/10; Jinv 22/10;
//   etaDot 55/10; JinvDot 78/10; poseError 18/0; 6x6 mat-vec 66; Model::bias 81/3;
//   Cholesky solve with M 72.
inline constexpr OpCount kLocationLoop{527, 30};        // compute + commit
inline constexpr OpCount kSpeedLoop{252, 3};            // compute + commit
inline constexpr OpCount kGate{48, 0};                  // update, 6 channels
inline constexpr OpCount kModelAccelerations{168, 3};
inline constexpr OpCount kPlantRhs{241, 19};            // CvodePlant::evalRhs
inline constexpr OpCount kPlantRhsSharedTrig{235, 6};   // + 12 trig per control period

inline OpCount controllerOps(ControllerKind kind) {
  switch (kind) {
    case ControllerKind::kEdlismc:
    case ControllerKind::kDlismc:
      // + cos(theta) of the gimbal-lock check in Controller::update
      return {kLocationLoop.flop + kSpeedLoop.flop + kGate.flop, kLocationLoop.trig + kSpeedLoop.trig + 1};
    case ControllerKind::kPid:
      return {311 + kGate.flop, 20 + 1};
    case ControllerKind::kDlpid:
      return {178 + kGate.flop, 10 + 1};
  }
  return {0, 0};
}

}  // namespace uuvtrack::bench
