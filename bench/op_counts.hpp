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
//   eulerTrig 0 flop 6 trig (3 sin/cos pairs); from it Rzyx 20, Tzyx 5, TzyxInv 2, J 25,
//   Jinv 22, etaDot 55, JinvDot 78, Model::restoring 5 flop and no trig; the angle forms
//   add the 6 trig of eulerTrig (Tzyx, TzyxInv, restoring: 4, 4, 3). poseError 18/0;
//   6x6 mat-vec 66; 3x3 mat-vec 15; Model::bias 81/3; solveM = M^-1 x, one 6x6 mat-vec 66.
inline constexpr OpCount kLocationLoop{292, 6};  // compute + commit
inline constexpr OpCount kSpeedLoop{252, 3};     // compute + commit
inline constexpr OpCount kGate{48, 0};           // update, 6 channels
inline constexpr OpCount kModelAccelerations{162, 3};
inline constexpr OpCount kPlantRhs{235, 12};           // CvodePlant::evalRhs
inline constexpr OpCount kPlantRhsSharedTrig{235, 6};  // + 12 trig per control period
// ErkPlant::evalRhs = PlantRhs::fast: the finiteness check 23 (x_j * 0 12, their sum 11),
// fastEulerTrig 129 (per angle: k 3 (x 2/pi, + and - the rounding constant), reduction 6,
// r^2 1, the sin and cos series as one Horner recurrence on pairs 28, sr 3, cr 2), etaDot
// 55, Model::bias from EulerTrig 81, the force sum 12, the disturbance's degree-8 Taylor
// polynomial in Horner form 97 (t - t0 1; 8 multiply-adds of the six channels 96), M^-1 by
// its blocks 14; no trig call (+ 12 trig, the polynomial's coefficients and A(tau) once per
// control period, beginPeriod).
inline constexpr OpCount kPlantRhsFast{411, 0};

inline OpCount controllerOps(ControllerKind kind) {
  switch (kind) {
    case ControllerKind::kEdlismc:
    case ControllerKind::kDlismc:
      // + cos(theta) of the gimbal-lock check in Controller::update
      return {kLocationLoop.flop + kSpeedLoop.flop + kGate.flop,
              kLocationLoop.trig + kSpeedLoop.trig + 1};
    case ControllerKind::kPid:
      return {311 + kGate.flop, 12 + 1};  // J and Jinv: eulerTrig each
    case ControllerKind::kDlpid:
      return {178 + kGate.flop, 6 + 1};
  }
  return {0, 0};
}

}  // namespace uuvtrack::bench
