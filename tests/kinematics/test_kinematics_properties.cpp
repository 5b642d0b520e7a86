// Properties of the ZYX kinematics (docs/equations.md, K-1 to K-3): R is a rotation,
// J^-1 inverts J, and the gimbal-lock guard keeps Tzyx/J finite and bounded.
#include <cmath>

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <catch2/catch.hpp>

#include "test_support.hpp"
#include "uuvtrack/kinematics/euler_zyx.hpp"

using uuvtrack::AttitudeStatus;
using uuvtrack_test::Rng;
using uuvtrack_test::scaledError;
using uuvtrack_test::tol;

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr int kDraws = 500;
}  // namespace

TEMPLATE_TEST_CASE("Rzyx is orthonormal with determinant 1", "[kinematics][property]", float,
                   double) {
  using S = TestType;
  using M3 = uuvtrack::Matrix3<S>;
  Rng rng(101);
  for (int k = 0; k < kDraws; ++k) {
    const uuvtrack::Vector6<S> eta = rng.eta<S>(kPi);  // any attitude, pitch included
    const M3 R = uuvtrack::Rzyx(eta(3), eta(4), eta(5));
    CHECK(scaledError(R.transpose() * R, M3::Identity()) <= tol<S>());
    CHECK(scaledError(R * R.transpose(), M3::Identity()) <= tol<S>());
    CHECK(std::abs(static_cast<double>(R.determinant()) - 1.0) <= tol<S>());
  }
}

TEMPLATE_TEST_CASE("Rzyx is Rz(psi) Ry(theta) Rx(phi)", "[kinematics][property]", float, double) {
  using S = TestType;
  Rng rng(102);
  for (int k = 0; k < 50; ++k) {
    const uuvtrack::Vector6<S> eta = rng.eta<S>(kPi);
    using AA = Eigen::AngleAxis<S>;
    const uuvtrack::Matrix3<S> expected =
        (AA(eta(5), uuvtrack::Vector3<S>::UnitZ()) * AA(eta(4), uuvtrack::Vector3<S>::UnitY()) *
         AA(eta(3), uuvtrack::Vector3<S>::UnitX()))
            .toRotationMatrix();
    CHECK(scaledError(uuvtrack::Rzyx(eta(3), eta(4), eta(5)), expected) <= tol<S>());
  }
}

TEMPLATE_TEST_CASE("J Jinv = Jinv J = I away from gimbal lock", "[kinematics][property]", float,
                   double) {
  using S = TestType;
  using M6 = uuvtrack::Matrix6<S>;
  Rng rng(103);
  for (int k = 0; k < kDraws; ++k) {
    const uuvtrack::Vector6<S> eta = rng.eta<S>(1.4);  // |theta| <= 80 deg, 1/cos <= 5.8
    M6 Jm;
    REQUIRE(uuvtrack::J(eta, Jm) == AttitudeStatus::kOk);
    const M6 Ji = uuvtrack::Jinv(eta);
    CHECK(scaledError(Jm * Ji, M6::Identity()) <= 10 * tol<S>());
    CHECK(scaledError(Ji * Jm, M6::Identity()) <= 10 * tol<S>());
    uuvtrack::Matrix3<S> T;
    REQUIRE(uuvtrack::Tzyx(eta(3), eta(4), T) == AttitudeStatus::kOk);
    CHECK(scaledError(T * uuvtrack::TzyxInv(eta(3), eta(4)), uuvtrack::Matrix3<S>::Identity()) <=
          10 * tol<S>());
  }
}

TEMPLATE_TEST_CASE("etaDot equals J nu", "[kinematics][property]", float, double) {
  using S = TestType;
  Rng rng(104);
  for (int k = 0; k < 100; ++k) {
    const uuvtrack::Vector6<S> eta = rng.eta<S>(1.4);
    const uuvtrack::Vector6<S> nu = rng.vector6<S>(-2.0, 2.0);
    uuvtrack::Matrix6<S> Jm;
    uuvtrack::Vector6<S> eta_dot;
    REQUIRE(uuvtrack::J(eta, Jm) == AttitudeStatus::kOk);
    REQUIRE(uuvtrack::etaDot(eta, nu, eta_dot) == AttitudeStatus::kOk);
    CHECK(scaledError(eta_dot, Jm * nu) <= tol<S>());
  }
}

TEMPLATE_TEST_CASE("Near theta = +-pi/2 Tzyx and J report kNearGimbalLock and stay bounded",
                   "[kinematics][property]", float, double) {
  using S = TestType;
  const S cmin = uuvtrack::kDefaultCosThetaMin<S>;
  // Every entry of the guarded T is bounded by 1/cmin (|tan| and 1/|cos| with |cos| = cmin).
  const double bound = 1.0 / static_cast<double>(cmin) * (1.0 + 1e-6);
  const double offsets[] = {0.0, 1e-7, 1e-6, 1e-5, 5e-5, 1e-4, -1e-7, -1e-5, -1e-4};
  const double phis[] = {0.0, 0.3, -2.0, kPi};
  for (const double sign : {1.0, -1.0}) {
    for (const double off : offsets) {
      for (const double phi_d : phis) {
        const S theta = static_cast<S>(sign * (kPi / 2 + off));
        const S phi = static_cast<S>(phi_d);
        INFO("theta = " << theta << ", phi = " << phi);
        uuvtrack::Matrix3<S> T;
        CHECK(uuvtrack::Tzyx(phi, theta, T) == AttitudeStatus::kNearGimbalLock);
        CHECK(T.allFinite());
        CHECK(static_cast<double>(T.cwiseAbs().maxCoeff()) <= bound);
        // The guard evaluates T at |cos theta| = cmin with the sign of cos theta kept.
        using std::cos;
        using std::sin;
        const S c = (cos(theta) < S(0)) ? -cmin : cmin;
        CHECK(static_cast<double>(T(2, 2)) ==
              Approx(static_cast<double>(cos(phi) / c)).epsilon(1e-6));
        CHECK(static_cast<double>(T(0, 1)) ==
              Approx(static_cast<double>(sin(phi) * sin(theta) / c)).epsilon(1e-6).margin(1e-6));

        uuvtrack::Vector6<S> eta;
        eta << S(1), S(2), S(3), phi, theta, S(0.7);
        uuvtrack::Matrix6<S> Jm;
        CHECK(uuvtrack::J(eta, Jm) == AttitudeStatus::kNearGimbalLock);
        CHECK(Jm.allFinite());
        CHECK(static_cast<double>(Jm.cwiseAbs().maxCoeff()) <= bound);
        CHECK(scaledError(Jm.template bottomRightCorner<3, 3>(), T) == 0.0);

        uuvtrack::Vector6<S> eta_dot;
        const uuvtrack::Vector6<S> nu = uuvtrack::Vector6<S>::Constant(S(0.5));
        CHECK(uuvtrack::etaDot(eta, nu, eta_dot) == AttitudeStatus::kNearGimbalLock);
        CHECK(eta_dot.allFinite());
        CHECK(uuvtrack::Jinv(eta).allFinite());
      }
    }
  }
}

TEMPLATE_TEST_CASE("Just outside the guard Tzyx is exact and reports kOk", "[kinematics][property]",
                   float, double) {
  using S = TestType;
  // |cos theta| = 2e-3 > 1e-3: no clamping, T(2,2) = cos(phi)/cos(theta) = 500 cos(phi).
  using std::acos;
  const S theta = acos(S(2e-3));
  uuvtrack::Matrix3<S> T;
  CHECK(uuvtrack::Tzyx(S(0.25), theta, T) == AttitudeStatus::kOk);
  CHECK(static_cast<double>(T(2, 2)) == Approx(500.0 * std::cos(0.25)).epsilon(1e-4));
  // A tighter guard given by the caller moves the threshold.
  CHECK(uuvtrack::Tzyx(S(0.25), theta, T, S(3e-3)) == AttitudeStatus::kNearGimbalLock);
  CHECK(static_cast<double>(T(2, 2)) == Approx(std::cos(0.25) / 3e-3).epsilon(1e-4));
}
