// Explicit instantiation of every class and function template of core/, kinematics/ and
// dynamics/ for float and double: every member is compiled, with the
// project's warnings as errors, even if no test calls it.
#include <catch2/catch.hpp>

#include "uuvtrack/allocation/allocator.hpp"
#include "uuvtrack/allocation/thruster_config.hpp"
#include "uuvtrack/allocation/thruster_model.hpp"
#include "uuvtrack/core/linalg.hpp"
#include "uuvtrack/core/math.hpp"
#include "uuvtrack/dynamics/general_model.hpp"
#include "uuvtrack/dynamics/general_params.hpp"
#include "uuvtrack/dynamics/model.hpp"
#include "uuvtrack/dynamics/presets/bluerov2_heavy.hpp"
#include "uuvtrack/dynamics/presets/paper_table1.hpp"
#include "uuvtrack/dynamics/vehicle_params.hpp"
#include "uuvtrack/kinematics/euler_zyx.hpp"

#define UUVTRACK_INSTANTIATE(S)                                                                 \
  template struct uuvtrack::VehicleParams<S>;                                                   \
  template class uuvtrack::Model<S>;                                                            \
  template struct uuvtrack::Matrix6Rows<S>;                                                     \
  template struct uuvtrack::GeneralVehicleParams<S>;                                            \
  template class uuvtrack::GeneralModel<S>;                                                     \
  template uuvtrack::ValidationResult uuvtrack::validate<S>(                                    \
      const uuvtrack::GeneralVehicleParams<S>&);                                                \
  template uuvtrack::Matrix6<S> uuvtrack::rigidBodyMass<S>(                                     \
      const uuvtrack::GeneralVehicleParams<S>&);                                                \
  template uuvtrack::GeneralVehicleParams<S> uuvtrack::generalFromPaper<S>(                     \
      const uuvtrack::VehicleParams<S>&);                                                       \
  template uuvtrack::GeneralVehicleParams<S> uuvtrack::paperTable1General<S>();                 \
  template bool uuvtrack::choleskyFactor<S, 6>(const uuvtrack::Matrix6<S>&,                     \
                                               uuvtrack::Matrix6<S>&);                          \
  template uuvtrack::Vector6<S> uuvtrack::choleskySolve<S, 6>(const uuvtrack::Matrix6<S>&,      \
                                                              const uuvtrack::Vector6<S>&);     \
  template bool uuvtrack::spdInverse<S, 6>(const uuvtrack::Matrix6<S>&, uuvtrack::Matrix6<S>&); \
  template uuvtrack::ValidationResult uuvtrack::validate<S>(const uuvtrack::VehicleParams<S>&); \
  template S uuvtrack::sat<S>(S);                                                               \
  template uuvtrack::Vector6<S> uuvtrack::sat<uuvtrack::Vector6<S>>(                            \
      const Eigen::MatrixBase<uuvtrack::Vector6<S>>&);                                          \
  template S uuvtrack::clampSymmetric<S>(S, S);                                                 \
  template uuvtrack::Matrix3<S> uuvtrack::Smtrx<uuvtrack::Vector3<S>>(                          \
      const Eigen::MatrixBase<uuvtrack::Vector3<S>>&);                                          \
  template S uuvtrack::wrapToPi<S>(S);                                                          \
  template uuvtrack::Vector6<S> uuvtrack::poseError<S>(const uuvtrack::Vector6<S>&,             \
                                                       const uuvtrack::Vector6<S>&);            \
  template bool uuvtrack::allFinite<uuvtrack::Vector6<S>>(                                      \
      const Eigen::MatrixBase<uuvtrack::Vector6<S>>&);                                          \
  template bool uuvtrack::isFiniteScalar<S>(S);                                                 \
  template uuvtrack::Matrix3<S> uuvtrack::Rzyx<S>(S, S, S);                                     \
  template uuvtrack::AttitudeStatus uuvtrack::Tzyx<S>(S, S, uuvtrack::Matrix3<S>&, S);          \
  template uuvtrack::Matrix3<S> uuvtrack::TzyxInv<S>(S, S);                                     \
  template uuvtrack::AttitudeStatus uuvtrack::J<S>(const uuvtrack::Vector6<S>&,                 \
                                                   uuvtrack::Matrix6<S>&, S);                   \
  template uuvtrack::Matrix6<S> uuvtrack::Jinv<S>(const uuvtrack::Vector6<S>&);                 \
  template uuvtrack::AttitudeStatus uuvtrack::etaDot<S>(                                        \
      const uuvtrack::Vector6<S>&, const uuvtrack::Vector6<S>&, uuvtrack::Vector6<S>&, S);

UUVTRACK_INSTANTIATE(float)
UUVTRACK_INSTANTIATE(double)

// Allocation, thrusters and the BlueROV2 Heavy preset (N = 8 thrusters, K = 14 curve points).
#define UUVTRACK_INSTANTIATE_ALLOCATION(S)                                       \
  template struct uuvtrack::ThrusterGeometry<S>;                                 \
  template struct uuvtrack::ThrusterConfig<S, 8>;                                \
  template uuvtrack::ValidationResult uuvtrack::validate<S, 8>(                  \
      const uuvtrack::ThrusterConfig<S, 8>&);                                    \
  template struct uuvtrack::AllocationResult<S, 8>;                              \
  template class uuvtrack::Allocator<S, 8>;                                      \
  template struct uuvtrack::ThrustCurvePoint<S>;                                 \
  template struct uuvtrack::ThrusterModelParams<S, 14>;                          \
  template uuvtrack::ValidationResult uuvtrack::validate<S, 14>(                 \
      const uuvtrack::ThrusterModelParams<S, 14>&);                              \
  template class uuvtrack::ThrusterModel<S, 14>;                                 \
  template uuvtrack::GeneralVehicleParams<S> uuvtrack::bluerov2HeavyWu2018<S>(); \
  template Eigen::Matrix<S, 6, 8> uuvtrack::bluerov2HeavyPublishedTcm<S>();      \
  template uuvtrack::ThrusterConfig<S, 8> uuvtrack::bluerov2HeavyThrusters<S>(); \
  template uuvtrack::ThrusterModelParams<S, 14> uuvtrack::t200At16V<S>();

UUVTRACK_INSTANTIATE_ALLOCATION(float)
UUVTRACK_INSTANTIATE_ALLOCATION(double)

TEMPLATE_TEST_CASE("The instantiated Model runs with default parameters", "[dynamics]", float,
                   double) {
  using S = TestType;
  const uuvtrack::Model<S> model{uuvtrack::VehicleParams<S>()};
  CHECK(uuvtrack::validate(model.params()).ok);
  // At rest, level, unforced: no acceleration at all.
  const uuvtrack::Vector6<S> zero = uuvtrack::Vector6<S>::Zero();
  CHECK(model.accelerations(zero, zero, zero, zero).isZero(S(0)));
  // K_Q / K_T = 0.027 / 0.063 = 3/7.
  CHECK(static_cast<double>(model.params().torqueRatio()) == Approx(3.0 / 7.0).epsilon(1e-6));
}
