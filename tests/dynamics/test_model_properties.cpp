// Properties of the model of eq. (5)-(6) (docs/equations.md, M-1 to M-8, A-1): M symmetric
// positive definite, damping dissipative, the Coriolis terms do no work, accelerations()
// consistent with the equation of motion, actuationInverse() inverts actuation().
#include <cmath>

#include <Eigen/Eigenvalues>
#include <catch2/catch.hpp>

#include "test_support.hpp"
#include "uuvtrack/dynamics/model.hpp"

using uuvtrack::ReactionTorque;
using uuvtrack::SwayRollCoupling;
using uuvtrack_test::Rng;
using uuvtrack_test::scaledError;
using uuvtrack_test::tol;

namespace {

constexpr int kDraws = 300;

// Table 1 with distinct inertias and gyroscopic coefficients, so no term vanishes by the
// accident Ixx = Iyy = Izz = Ip = Iq = Ir of Table 1.
template <class S>
uuvtrack::VehicleParams<S> unevenParams() {
  uuvtrack::VehicleParams<S> p;
  p.Ixx = S(4.63);
  p.Iyy = S(9.1);
  p.Izz = S(7.3);
  p.Ip = S(4.63);
  p.Iq = S(9.1);
  p.Ir = S(7.3);
  p.zG = S(0.08);
  return p;
}

template <class S>
uuvtrack::VehicleParams<S> randomParams(Rng& rng) {
  uuvtrack::VehicleParams<S> p;
  p.m0 = static_cast<S>(rng.uniform(10.0, 300.0));
  p.Ixx = static_cast<S>(rng.uniform(0.5, 20.0));
  p.Iyy = static_cast<S>(rng.uniform(0.5, 20.0));
  p.Izz = static_cast<S>(rng.uniform(0.5, 20.0));
  p.Ip = static_cast<S>(rng.uniform(0.5, 20.0));
  p.Iq = static_cast<S>(rng.uniform(0.5, 20.0));
  p.Ir = static_cast<S>(rng.uniform(0.5, 20.0));
  // |zG| small enough for m0 I > (m0 zG)^2 on both coupled pairs.
  const double zmax = 0.9 * std::sqrt(static_cast<double>(std::min(p.Ixx, p.Iyy) / p.m0));
  p.zG = static_cast<S>(rng.uniform(-zmax, zmax));
  return p;
}

}  // namespace

TEMPLATE_TEST_CASE("M is symmetric positive definite for both sway/roll coupling signs",
                   "[dynamics][property]", float, double) {
  using S = TestType;
  Rng rng(201);
  for (const SwayRollCoupling coupling :
       {SwayRollCoupling::kFossen, SwayRollCoupling::kPaperPrinted}) {
    for (int k = 0; k < 100; ++k) {
      uuvtrack::VehicleParams<S> p = (k == 0) ? uuvtrack::VehicleParams<S>() : randomParams<S>(rng);
      p.sway_roll_coupling = coupling;
      REQUIRE(uuvtrack::validate(p).ok);
      const uuvtrack::Model<S> model(p);
      const uuvtrack::Matrix6<S>& M = model.M();
      CHECK(scaledError(M, M.transpose()) == 0.0);
      const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>> eig(
          M.template cast<double>());
      CHECK(eig.eigenvalues().minCoeff() > 0.0);
      // The couplings sit where eq. (6) puts them, with the chosen sign (M-6).
      const S mz = p.m0 * p.zG;
      CHECK(M(0, 4) == mz);
      CHECK(M(1, 3) == (coupling == SwayRollCoupling::kFossen ? -mz : mz));
      CHECK(M(0, 0) == p.m0);
      CHECK(M(2, 2) == p.m0);
      CHECK(M(3, 3) == p.Ixx);
      CHECK(M(5, 5) == p.Izz);
    }
  }
}

TEMPLATE_TEST_CASE("validate() rejects a zG that makes M indefinite", "[dynamics][property]", float,
                   double) {
  using S = TestType;
  uuvtrack::VehicleParams<S> p;
  CHECK(uuvtrack::validate(p).ok);
  p.zG = S(0.2);  // m0 Ixx = 578.75 < (m0 zG)^2 = 625
  const uuvtrack::ValidationResult r = uuvtrack::validate(p);
  CHECK_FALSE(r.ok);
  CHECK(std::string(r.field) == "zG");
}

TEMPLATE_TEST_CASE("Damping is dissipative: nu^T D(nu) nu > 0 for nu != 0", "[dynamics][property]",
                   float, double) {
  using S = TestType;
  Rng rng(202);
  const uuvtrack::Model<S> model{uuvtrack::VehicleParams<S>()};
  for (int k = 0; k < kDraws; ++k) {
    uuvtrack::Vector6<S> nu = rng.vector6<S>(-3.0, 3.0);
    if (k % 7 == 0) {  // one small velocity on one axis only
      nu.setZero();
      nu(k % 6) = (k % 2) ? S(1e-3) : S(-1e-3);
    }
    CHECK(nu.dot(model.damping(nu)) > S(0));
  }
  CHECK(model.damping(uuvtrack::Vector6<S>::Zero()).isZero(S(0)));
}

TEMPLATE_TEST_CASE("Coriolis terms do no work: nu^T C(nu) nu = 0 for coriolis_factor 1, 2, 3",
                   "[dynamics][property]", float, double) {
  using S = TestType;
  // M-3: with k = coriolis_factor,
  //   - the k m0 (omega x v) terms of rows 1-3 are orthogonal to v;
  //   - the m0 zG terms cancel pairwise: u(zG r p) + v(zG r q) - w zG (p^2 + q^2)
  //     + p zG(-u r + p w) + q zG(-r v + q w) = 0;
  //   - the gyroscopic terms give p q r [(Ir - Iq) + (Ip - Ir) + (Iq - Ip)] = 0.
  // So the identity holds for every k and every Ip, Iq, Ir (random below, all different).
  Rng rng(203);
  for (const double k : {1.0, 2.0, 3.0}) {
    for (int n = 0; n < kDraws; ++n) {
      uuvtrack::VehicleParams<S> p = randomParams<S>(rng);
      p.coriolis_factor = static_cast<S>(k);
      const uuvtrack::Model<S> model(p);
      const uuvtrack::Vector6<S> nu = rng.vector6<S>(-2.0, 2.0);
      const uuvtrack::Vector6<S> c = model.coriolis(nu);
      // Scale: the sum of the magnitudes of the products, so the check is relative.
      const double scale = static_cast<double>(nu.cwiseAbs().cwiseProduct(c.cwiseAbs()).sum()) +
                           static_cast<double>(p.m0) * std::pow(static_cast<double>(nu.norm()), 3);
      INFO("k = " << k << ", nu^T C nu = " << nu.dot(c));
      CHECK(std::abs(static_cast<double>(nu.dot(c))) <= tol<S>() * scale);
    }
  }
}

TEMPLATE_TEST_CASE("coriolis_factor scales only the velocity-product terms", "[dynamics][property]",
                   float, double) {
  using S = TestType;
  // C(nu) nu = C_zG,gyro(nu) nu + k m0 (omega x v) in rows 1-3 (M-4). So the difference
  // between k = 2 and k = 1 is exactly m0 (omega x v) and nothing in rows 4-6.
  Rng rng(204);
  uuvtrack::VehicleParams<S> p1 = unevenParams<S>(), p2 = unevenParams<S>();
  p1.coriolis_factor = S(1);
  p2.coriolis_factor = S(2);
  const uuvtrack::Model<S> m1(p1), m2(p2);
  for (int n = 0; n < 50; ++n) {
    const uuvtrack::Vector6<S> nu = rng.vector6<S>(-2.0, 2.0);
    uuvtrack::Vector6<S> expected = uuvtrack::Vector6<S>::Zero();
    const uuvtrack::Vector3<S> v = nu.template head<3>(), omega = nu.template tail<3>();
    expected.template head<3>() = p1.m0 * omega.cross(v);
    CHECK(scaledError(m2.coriolis(nu) - m1.coriolis(nu), expected) <= 1000 * tol<S>());
  }
}

TEMPLATE_TEST_CASE("accelerations() satisfies M nu_dot + b(eta, nu) = A(tau) + tau_d",
                   "[dynamics][property]", float, double) {
  using S = TestType;
  Rng rng(205);
  for (const ReactionTorque rt :
       {ReactionTorque::kPaperFactor, ReactionTorque::kMainPropeller, ReactionTorque::kNone}) {
    for (const SwayRollCoupling sr : {SwayRollCoupling::kFossen, SwayRollCoupling::kPaperPrinted}) {
      for (int n = 0; n < 100; ++n) {
        uuvtrack::VehicleParams<S> p =
            (n == 0) ? uuvtrack::VehicleParams<S>() : randomParams<S>(rng);
        p.reaction_torque = rt;
        p.sway_roll_coupling = sr;
        const uuvtrack::Model<S> model(p);
        const uuvtrack::Vector6<S> eta = rng.eta<S>(1.4);
        const uuvtrack::Vector6<S> nu = rng.vector6<S>(-2.0, 2.0);
        const uuvtrack::Vector6<S> tau = rng.vector6<S>(-200.0, 200.0);
        const uuvtrack::Vector6<S> tau_d = rng.vector6<S>(-10.0, 10.0);
        const uuvtrack::Vector6<S> nu_dot = model.accelerations(eta, nu, tau, tau_d);
        const uuvtrack::Vector6<S> lhs = model.M() * nu_dot + model.bias(eta, nu);
        const uuvtrack::Vector6<S> rhs = model.actuation(tau) + tau_d;
        // Relative to the size of the forces involved (up to ~1e3 N).
        const double scale = 1.0 + static_cast<double>(rhs.cwiseAbs().maxCoeff() +
                                                       model.bias(eta, nu).cwiseAbs().maxCoeff());
        CHECK(scaledError(lhs, rhs) <= 10 * tol<S>() * scale);
        // bias() is the sum of its three parts.
        CHECK(scaledError(model.bias(eta, nu), model.coriolis(nu) + model.damping(nu) +
                                                   model.restoring(eta)) <= tol<S>());
      }
    }
  }
}

TEST_CASE("accelerations(): finite differences in tau and tau_d give M^-1 A and M^-1",
          "[dynamics][property]") {
  // nu_dot is affine in tau and tau_d: central differences reproduce the analytic
  // derivatives d nu_dot / d tau = M^-1 A and d nu_dot / d tau_d = M^-1, where A is the
  // (constant) actuation matrix of the option.
  Rng rng(206);
  for (const ReactionTorque rt :
       {ReactionTorque::kPaperFactor, ReactionTorque::kMainPropeller, ReactionTorque::kNone}) {
    uuvtrack::VehicleParams<double> p = unevenParams<double>();
    p.reaction_torque = rt;
    const uuvtrack::Model<double> model(p);
    Eigen::Matrix<double, 6, 6> A = Eigen::Matrix<double, 6, 6>::Identity();
    const double ratio = p.KQ / p.KT;
    if (rt == ReactionTorque::kPaperFactor) A(3, 3) = 1.0 + ratio;
    if (rt == ReactionTorque::kMainPropeller) A(3, 0) = ratio;
    const Eigen::Matrix<double, 6, 6> Minv = model.M().inverse();

    const uuvtrack::Vector6<double> eta = rng.eta<double>(1.0);
    const uuvtrack::Vector6<double> nu = rng.vector6<double>(-1.0, 1.0);
    const uuvtrack::Vector6<double> tau = rng.vector6<double>(-100.0, 100.0);
    const uuvtrack::Vector6<double> tau_d = rng.vector6<double>(-10.0, 10.0);
    const double h = 1e-3;
    Eigen::Matrix<double, 6, 6> d_tau, d_tau_d;
    for (int j = 0; j < 6; ++j) {
      const uuvtrack::Vector6<double> e = uuvtrack::Vector6<double>::Unit(j) * h;
      d_tau.col(j) = (model.accelerations(eta, nu, tau + e, tau_d) -
                      model.accelerations(eta, nu, tau - e, tau_d)) /
                     (2 * h);
      d_tau_d.col(j) = (model.accelerations(eta, nu, tau, tau_d + e) -
                        model.accelerations(eta, nu, tau, tau_d - e)) /
                       (2 * h);
    }
    CHECK(scaledError(d_tau, Minv * A) <= 1e-9);
    CHECK(scaledError(d_tau_d, Minv) <= 1e-9);
  }
}

TEMPLATE_TEST_CASE("Power balance: nu^T M nu_dot = nu^T (A(tau) + tau_d - D(nu) nu - g(eta))",
                   "[dynamics][property]", float, double) {
  using S = TestType;
  // The kinetic energy 0.5 nu^T M nu changes only through actuation, disturbance, damping and
  // restoring forces, because the Coriolis terms do no work (M-3). Checks accelerations()
  // end to end, C included, without knowing C.
  Rng rng(207);
  for (int n = 0; n < kDraws; ++n) {
    uuvtrack::VehicleParams<S> p = randomParams<S>(rng);
    p.coriolis_factor = S(2);
    const uuvtrack::Model<S> model(p);
    const uuvtrack::Vector6<S> eta = rng.eta<S>(1.4);
    const uuvtrack::Vector6<S> nu = rng.vector6<S>(-2.0, 2.0);
    const uuvtrack::Vector6<S> tau = rng.vector6<S>(-200.0, 200.0);
    const uuvtrack::Vector6<S> tau_d = rng.vector6<S>(-10.0, 10.0);
    const S lhs = nu.dot(model.M() * model.accelerations(eta, nu, tau, tau_d));
    const uuvtrack::Vector6<S> f =
        model.actuation(tau) + tau_d - model.damping(nu) - model.restoring(eta);
    const S rhs = nu.dot(f);
    const double scale =
        1.0 + static_cast<double>(nu.cwiseAbs().dot(f.cwiseAbs()) +
                                  nu.cwiseAbs().dot(model.coriolis(nu).cwiseAbs()));
    CHECK(std::abs(static_cast<double>(lhs - rhs)) <= 10.0 * tol<S>() * scale);
  }
}

TEMPLATE_TEST_CASE("actuationInverse(actuation(tau)) = tau for every ReactionTorque option",
                   "[dynamics][property]", float, double) {
  using S = TestType;
  Rng rng(208);
  for (const ReactionTorque rt :
       {ReactionTorque::kPaperFactor, ReactionTorque::kMainPropeller, ReactionTorque::kNone}) {
    uuvtrack::VehicleParams<S> p;
    p.reaction_torque = rt;
    const uuvtrack::Model<S> model(p);
    for (int n = 0; n < 100; ++n) {
      const uuvtrack::Vector6<S> tau = rng.vector6<S>(-200.0, 200.0);
      CHECK(scaledError(model.actuationInverse(model.actuation(tau)), tau) <= tol<S>());
      CHECK(scaledError(model.actuation(model.actuationInverse(tau)), tau) <= tol<S>());
      // Only the roll row is touched.
      const uuvtrack::Vector6<S> f = model.actuation(tau);
      for (int i : {0, 1, 2, 4, 5}) CHECK(f(i) == tau(i));
    }
  }
}
