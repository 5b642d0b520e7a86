// Kinematics, restoring forces, Smtrx and Coriolis terms against independent reference values:
// tests/data/fossen_vectors.json, computed with Fossen's PythonVehicleSimulator and
// cross-checked with the MSS toolbox (see tests/data/README.md).
#include <fstream>
#include <string>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "reference_data.hpp"
#include "test_support.hpp"
#include "uuvtrack/core/math.hpp"
#include "uuvtrack/dynamics/model.hpp"
#include "uuvtrack/kinematics/euler_zyx.hpp"

using nlohmann::json;
using uuvtrack_test::matrixFrom;
using uuvtrack_test::scaledError;
using uuvtrack_test::tol;
using uuvtrack_test::vectorFrom;

namespace {

const json& restoringSet(const json& ref, const std::string& name) {
  for (const json& set : ref.at("restoring_parameter_sets"))
    if (set.at("name").get<std::string>() == name) return set;
  FAIL("no restoring parameter set named " << name);
  static const json none;
  return none;
}

// Fossen's m2c (6 DoF), written here independently of uuvtrack::Model: M is symmetrised,
// C(nu) = [ 0, -S(M11 nu1 + M12 nu2); -S(M11 nu1 + M12 nu2), -S(M21 nu1 + M22 nu2) ].
Eigen::Matrix<double, 6, 6> m2c(const Eigen::Matrix<double, 6, 6>& M_in,
                                const Eigen::Matrix<double, 6, 1>& nu) {
  const Eigen::Matrix<double, 6, 6> M = 0.5 * (M_in + M_in.transpose());
  const Eigen::Vector3d nu1 = nu.head<3>(), nu2 = nu.tail<3>();
  const Eigen::Vector3d a = M.topLeftCorner<3, 3>() * nu1 + M.topRightCorner<3, 3>() * nu2;
  const Eigen::Vector3d b = M.bottomLeftCorner<3, 3>() * nu1 + M.bottomRightCorner<3, 3>() * nu2;
  Eigen::Matrix<double, 6, 6> C = Eigen::Matrix<double, 6, 6>::Zero();
  C.topRightCorner<3, 3>() = -uuvtrack::Smtrx(a);
  C.bottomLeftCorner<3, 3>() = -uuvtrack::Smtrx(a);
  C.bottomRightCorner<3, 3>() = -uuvtrack::Smtrx(b);
  return C;
}

}  // namespace

TEMPLATE_TEST_CASE("Rzyx, Tzyx, J, J nu and Jinv match the reference cases",
                   "[kinematics][reference]", float, double) {
  using S = TestType;
  LOAD_REFERENCE(ref);
  const json& cases = ref.at("kinematics_cases");
  REQUIRE(cases.size() >= 20u);
  for (const json& c : cases) {
    INFO("case " << c.at("name").get<std::string>());
    const uuvtrack::Vector6<S> eta = vectorFrom<S, 6>(c.at("eta"));
    const uuvtrack::Vector6<S> nu = vectorFrom<S, 6>(c.at("nu"));

    const uuvtrack::Matrix3<S> R = uuvtrack::Rzyx(eta(3), eta(4), eta(5));
    CHECK(scaledError(R, matrixFrom<double, 3, 3>(c.at("Rzyx"))) <= tol<S>());

    uuvtrack::Matrix3<S> T;
    CHECK(uuvtrack::Tzyx(eta(3), eta(4), T) == uuvtrack::AttitudeStatus::kOk);
    CHECK(scaledError(T, matrixFrom<double, 3, 3>(c.at("Tzyx"))) <= tol<S>());

    uuvtrack::Matrix6<S> Jm;
    CHECK(uuvtrack::J(eta, Jm) == uuvtrack::AttitudeStatus::kOk);
    CHECK(scaledError(Jm, matrixFrom<double, 6, 6>(c.at("J"))) <= tol<S>());

    const auto J_nu_ref = vectorFrom<double, 6>(c.at("J_nu"));
    CHECK(scaledError(Jm * nu, J_nu_ref) <= tol<S>());
    uuvtrack::Vector6<S> eta_dot;
    CHECK(uuvtrack::etaDot(eta, nu, eta_dot) == uuvtrack::AttitudeStatus::kOk);
    CHECK(scaledError(eta_dot, J_nu_ref) <= tol<S>());

    // Jinv maps the reference eta_dot back to nu (J^-1 = blockdiag(R^T, T^-1), no division).
    CHECK(scaledError(uuvtrack::Jinv(eta) * J_nu_ref.template cast<S>(), nu) <= 10 * tol<S>());
  }
}

TEMPLATE_TEST_CASE("g(eta) matches Fossen's gvect for the neutrally buoyant set",
                   "[dynamics][reference]", float, double) {
  using S = TestType;
  LOAD_REFERENCE(ref);
  // "remus100_pvs": W = B, r_bb = 0, r_bg = (0, 0, zG): exactly the paper's case, modelled as
  // m0 = W / g and zG = r_bg[2]. (Only m0 zG g enters g(eta), so the split of W is immaterial.)
  //
  // "general" (W != B, CG with x and y offsets, CB away from the CO) cannot be expressed by
  // this model: its g(eta) has surge/sway/heave forces and a yaw moment, which eq. (6) does
  // not have. It is deliberately not compared here.
  const json& set = restoringSet(ref, "remus100_pvs");
  REQUIRE(set.at("W").get<double>() == set.at("B").get<double>());
  const auto r_bb = vectorFrom<double, 3>(set.at("r_bb"));
  const auto r_bg = vectorFrom<double, 3>(set.at("r_bg"));
  REQUIRE(r_bb.isZero(0.0));
  REQUIRE(r_bg(0) == 0.0);
  REQUIRE(r_bg(1) == 0.0);

  uuvtrack::VehicleParams<S> p;
  p.m0 = static_cast<S>(set.at("W").get<double>() / static_cast<double>(p.g));
  p.zG = static_cast<S>(r_bg(2));
  REQUIRE(uuvtrack::validate(p).ok);
  const uuvtrack::Model<S> model(p);

  const json& cases = ref.at("kinematics_cases");
  REQUIRE(cases.size() >= 20u);
  for (const json& c : cases) {
    INFO("case " << c.at("name").get<std::string>());
    const uuvtrack::Vector6<S> eta = vectorFrom<S, 6>(c.at("eta"));
    const auto g_ref = vectorFrom<double, 6>(c.at("g").at("remus100_pvs"));
    CHECK(scaledError(model.restoring(eta), g_ref) <= tol<S>());
  }
}

TEMPLATE_TEST_CASE("Smtrx matches the reference skew matrices", "[core][reference]", float,
                   double) {
  using S = TestType;
  LOAD_REFERENCE(ref);
  const json& cases = ref.at("smtrx_cases");
  REQUIRE(cases.size() >= 5u);
  for (const json& c : cases) {
    const uuvtrack::Vector3<S> a = vectorFrom<S, 3>(c.at("a"));
    const uuvtrack::Vector3<S> b = vectorFrom<S, 3>(c.at("b"));
    const uuvtrack::Matrix3<S> Sa = uuvtrack::Smtrx(a);
    CHECK(scaledError(Sa, matrixFrom<double, 3, 3>(c.at("S"))) <= tol<S>());
    CHECK(scaledError(Sa * b, vectorFrom<double, 3>(c.at("S_b"))) <= tol<S>());
    CHECK(scaledError(Sa * b, vectorFrom<double, 3>(c.at("cross_a_b"))) <= tol<S>());
    CHECK(scaledError(Sa + Sa.transpose(), uuvtrack::Matrix3<S>::Zero()) == 0.0);
  }
}

// C(nu) nu and the m2c reference sets.
//
// Neither reference mass matrix has this model's structure, so Model::coriolis() cannot be
// compared with them directly:
//  - "remus100_pvs_M" has the rigid-body couplings M[u,q] = -M[v,p] = m zG of our M, but its
//    translational diagonal is (31.87, 60.47, 60.47): a different added mass per axis. Eq. (6)
//    has one m0 for surge, sway and heave, so with any m0 the velocity-product terms
//    (Munk moments such as (m22 - m11) u v) differ.
//  - "general_nonsym" is a full, non-symmetric matrix.
// The test decides this from the numbers (hasModelStructure) rather than by name, and compares
// any set that does fit. The coverage then comes in two steps: (1) an m2c written in this file
// from Fossen's formula reproduces every reference C(nu) and C(nu) nu; (2) Model::coriolis()
// with coriolis_factor = 1 equals that m2c applied to Model::M() for the reference nu vectors
// and for random inertias (gyroscopic terms included).
namespace {

bool hasModelStructure(const Eigen::Matrix<double, 6, 6>& M) {
  Eigen::Matrix<double, 6, 6> expected = Eigen::Matrix<double, 6, 6>::Zero();
  const double m = M(0, 0), mz = M(0, 4);
  expected.diagonal() << m, m, m, M(3, 3), M(4, 4), M(5, 5);
  expected(0, 4) = expected(4, 0) = mz;
  expected(1, 3) = expected(3, 1) = -mz;
  return (M - expected).cwiseAbs().maxCoeff() <= 1e-12 * M.cwiseAbs().maxCoeff();
}

uuvtrack::VehicleParams<double> paramsFromMassMatrix(const Eigen::Matrix<double, 6, 6>& M) {
  uuvtrack::VehicleParams<double> p;
  p.m0 = M(0, 0);
  p.zG = M(0, 4) / M(0, 0);
  p.Ixx = p.Ip = M(3, 3);
  p.Iyy = p.Iq = M(4, 4);
  p.Izz = p.Ir = M(5, 5);
  p.coriolis_factor = 1.0;
  p.sway_roll_coupling = uuvtrack::SwayRollCoupling::kFossen;
  return p;
}

}  // namespace

TEST_CASE("The test's own m2c reproduces every reference C(nu)", "[dynamics][reference]") {
  LOAD_REFERENCE(ref);
  const json& sets = ref.at("m2c_sets");
  REQUIRE(sets.size() >= 2u);
  int compared = 0;
  for (const json& set : sets) {
    INFO("set " << set.at("name").get<std::string>());
    const auto M = matrixFrom<double, 6, 6>(set.at("M"));
    for (const json& c : set.at("cases_6dof")) {
      const auto nu = vectorFrom<double, 6>(c.at("nu"));
      const Eigen::Matrix<double, 6, 6> C = m2c(M, nu);
      CHECK(scaledError(C, matrixFrom<double, 6, 6>(c.at("C"))) <= 1e-12);
      CHECK(scaledError(C * nu, vectorFrom<double, 6>(c.at("C_nu"))) <= 1e-12);
      ++compared;
    }
  }
  CHECK(compared >= 8);
}

TEST_CASE("Model C(nu) nu with coriolis_factor 1 is Fossen's m2c of its M",
          "[dynamics][reference]") {
  LOAD_REFERENCE(ref);
  // (a) Any reference set with this model's structure is compared directly.
  int direct = 0;
  for (const json& set : ref.at("m2c_sets")) {
    const auto M = matrixFrom<double, 6, 6>(set.at("M"));
    if (!hasModelStructure(M)) continue;  // see the comment above: true of both current sets
    const uuvtrack::Model<double> model(paramsFromMassMatrix(M));
    for (const json& c : set.at("cases_6dof")) {
      const auto nu = vectorFrom<double, 6>(c.at("nu"));
      CHECK(scaledError(model.coriolis(nu), vectorFrom<double, 6>(c.at("C_nu"))) <= 1e-12);
    }
    ++direct;
  }
  // Neither current set fits (different translational added mass; full matrix). If the data
  // file gains one that does, it is compared above and this count says so.
  CHECK(direct == 0);

  // (b) Model vs the (reference-validated) m2c, on the reference velocities, with the
  // reference set's rotational inertias and coupling, and with Ip, Iq, Ir all different so
  // the gyroscopic terms are exercised.
  const auto M_remus = matrixFrom<double, 6, 6>(ref.at("m2c_sets").at(0).at("M"));
  uuvtrack::VehicleParams<double> p = paramsFromMassMatrix(M_remus);
  p.m0 = 45.0;  // one translational mass; zG keeps the reference set's m zG coupling
  p.zG = M_remus(0, 4) / p.m0;
  p.Ixx = p.Ip = 0.9;
  p.Iyy = p.Iq = 7.5;
  p.Izz = p.Ir = 4.1;
  REQUIRE(uuvtrack::validate(p).ok);
  const uuvtrack::Model<double> model(p);
  REQUIRE(hasModelStructure(model.M()));
  int compared = 0;
  for (const json& set : ref.at("m2c_sets")) {
    for (const json& c : set.at("cases_6dof")) {
      const auto nu = vectorFrom<double, 6>(c.at("nu"));
      CHECK(scaledError(model.coriolis(nu), m2c(model.M(), nu) * nu) <= 1e-12);
      ++compared;
    }
  }
  CHECK(compared >= 8);

  // Model::M() itself has the rigid-body layout m2c assumes: M12 = -m S(r_g), r_g = (0, 0, zG).
  const Eigen::Vector3d r_g(0.0, 0.0, p.zG);
  CHECK(scaledError(model.M().topRightCorner<3, 3>(), -p.m0 * uuvtrack::Smtrx(r_g)) <= 1e-15);
}
