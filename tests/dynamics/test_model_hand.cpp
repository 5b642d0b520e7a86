// accelerations() against a case worked by hand, eq. (5)-(6) as restored (docs/equations.md).
//
// Parameters: Table 1 (m0 = 125 kg, zG = 0.05 m, g = 9.81 m/s^2, Ixx = Iyy = Izz = Ip = Iq =
// Ir = 4.63 kg m^2, KQ/KT = 0.027/0.063 = 3/7, dt1 = 148, dt2 = 100, d1 = 280, d2 = 230),
// coriolis_factor k = 2.  Derived: m0 zG = 6.25 kg m, zG m0 g = 61.3125 N m.
//
// State: eta = (0, 0, 0, phi = 0.2, 0, 0), nu = (u = 0.5, 0, 0, 0, q = 0.1, 0),
//        tau = (tau_u = 100, 0, 0, tau_p = 7, 0, 0), tau_d = (0, 0, 0, 0, 0, 2.315).
//
// b = C(nu) nu + D(nu) nu + g(eta), row by row (only u and q are non-zero):
//   surge  C: m0 zG r p + k m0 (w q - v r) = 0;            D: (148*0.5 + 100)*0.5 = 87
//   sway   C: m0 zG r q + k m0 (u r - w p) = 0;            D: 0
//   heave  C: -m0 zG (p^2 + q^2) + k m0 (v p - u q)
//             = -6.25*0.01 + 2*125*(-0.05) = -0.0625 - 12.5 = -12.5625;  D: 0
//   roll   C: m0 zG (-u r + p w) + (Ir - Iq) q r = 0;      D: 0
//          g: zG m0 g cos(theta) sin(phi) = 61.3125 * 0.198669330795061 = 12.180913344372192
//   pitch  C: m0 zG (-r v + q w) + (Ip - Ir) r p = 0;      D: (280*0.1 + 230)*0.1 = 25.8
//          g: zG m0 g sin(theta) = 0
//   yaw    C: (Iq - Ip) p q = 0;                           D: 0
//
// A(tau), reaction torque option kPaperFactor: roll = (1 + 3/7)*7 = 10; others = tau.
//
// Right-hand side A(tau) + tau_d - b:
//   (100 - 87, 0, 12.5625, 10 - 12.180913344372192, -25.8, 2.315)
//   = (13, 0, 12.5625, -2.180913344372192, -25.8, 2.315)
//
// M nu_dot = rhs splits into two 2x2 blocks and two scalars:
//   heave: w_dot = 12.5625 / 125 = 0.1005
//   yaw:   r_dot = 2.315 / 4.63  = 0.5
//   (u, q): [125 6.25; 6.25 4.63] (u_dot, q_dot) = (13, -25.8), det = 578.75 - 39.0625 = 539.6875
//          u_dot = (4.63*13 - 6.25*(-25.8)) / det = (60.19 + 161.25) / 539.6875 =
//          0.41031152287203243 q_dot = (125*(-25.8) - 6.25*13) / det = -3306.25 / 539.6875      =
//          -6.1262304574406485
//   (v, p): [125 s; s 4.63] (v_dot, p_dot) = (0, R3), s = -6.25 (kFossen) or +6.25 (kPaperPrinted)
//          v_dot = -s R3 / det,  p_dot = 125 R3 / det
//          kPaperFactor, R3 = -2.180913344372192: v_dot = -/+0.02525666872463453 (Fossen/printed),
//                                                 p_dot = -0.5051333744926906
//
// The other reaction-torque options change only the roll input, hence only R3, v_dot, p_dot:
//   kMainPropeller: roll = tau_p + (3/7) tau_u = 7 + 300/7 = 49.857142857142854,
//                   R3 = 37.67622951277066, v_dot = 0.4363199711959544 (Fossen),
//                   p_dot = 8.726399423919087
//   kNone:          roll = 7, R3 = -5.1809133443721915, v_dot = -0.05999899646059284 (Fossen),
//                   p_dot = -1.1999799292118567
#include <catch2/catch.hpp>

#include "test_support.hpp"
#include "uuvtrack/dynamics/model.hpp"

using uuvtrack::ReactionTorque;
using uuvtrack::SwayRollCoupling;
using uuvtrack_test::scaledError;

namespace {

template <class S>
struct HandCase {
  uuvtrack::Vector6<S> eta, nu, tau, tau_d;
  HandCase() {
    eta << S(0), S(0), S(0), S(0.2), S(0), S(0);
    nu << S(0.5), S(0), S(0), S(0), S(0.1), S(0);
    tau << S(100), S(0), S(0), S(7), S(0), S(0);
    tau_d << S(0), S(0), S(0), S(0), S(0), S(2.315);
  }
};

// The hand-computed nu_dot (see the header comment), in double.
Eigen::Matrix<double, 6, 1> expectedNuDot(double v_dot, double p_dot) {
  Eigen::Matrix<double, 6, 1> a;
  a << 0.41031152287203243, v_dot, 0.1005, p_dot, -6.1262304574406485, 0.5;
  return a;
}

// 1e-12 for double; 1e-5 relative (to max(1, |value|)) for float.
template <class S>
double handTol() {
  return uuvtrack_test::tol<S>();
}

}  // namespace

TEMPLATE_TEST_CASE("Hand case: the intermediate terms b, A(tau) and the right-hand side",
                   "[dynamics]", float, double) {
  using S = TestType;
  const HandCase<S> hc;
  const uuvtrack::Model<S> model{uuvtrack::VehicleParams<S>()};
  Eigen::Matrix<double, 6, 1> c, d, g, f;
  c << 0, 0, -12.5625, 0, 0, 0;
  d << 87, 0, 0, 0, 25.8, 0;
  g << 0, 0, 0, 12.180913344372192, 0, 0;
  f << 100, 0, 0, 10, 0, 0;
  CHECK(scaledError(model.coriolis(hc.nu), c) <= handTol<S>());
  CHECK(scaledError(model.damping(hc.nu), d) <= handTol<S>());
  CHECK(scaledError(model.restoring(hc.eta), g) <= handTol<S>());
  CHECK(scaledError(model.actuation(hc.tau), f) <= handTol<S>());
}

TEMPLATE_TEST_CASE("Hand case: accelerations() with the paper's (1 + KQ/KT) roll factor",
                   "[dynamics]", float, double) {
  using S = TestType;
  const HandCase<S> hc;
  uuvtrack::VehicleParams<S> p;  // Table 1, kPaperFactor, kFossen, coriolis_factor 2
  REQUIRE(p.reaction_torque == ReactionTorque::kPaperFactor);
  REQUIRE(p.sway_roll_coupling == SwayRollCoupling::kFossen);
  const uuvtrack::Model<S> model(p);
  const uuvtrack::Vector6<S> nu_dot = model.accelerations(hc.eta, hc.nu, hc.tau, hc.tau_d);
  CHECK(scaledError(nu_dot, expectedNuDot(-0.02525666872463453, -0.5051333744926906)) <=
        handTol<S>());
}

TEMPLATE_TEST_CASE("Hand case: the sway/roll coupling sign flips only v_dot", "[dynamics]", float,
                   double) {
  using S = TestType;
  const HandCase<S> hc;
  uuvtrack::VehicleParams<S> p;
  p.sway_roll_coupling = SwayRollCoupling::kPaperPrinted;
  const uuvtrack::Model<S> model(p);
  const uuvtrack::Vector6<S> nu_dot = model.accelerations(hc.eta, hc.nu, hc.tau, hc.tau_d);
  CHECK(scaledError(nu_dot, expectedNuDot(+0.02525666872463453, -0.5051333744926906)) <=
        handTol<S>());
}

TEMPLATE_TEST_CASE("Hand case: accelerations() for each ReactionTorque option", "[dynamics]", float,
                   double) {
  using S = TestType;
  const HandCase<S> hc;
  struct Expected {
    ReactionTorque option;
    double roll_input, v_dot, p_dot;
  };
  const Expected cases[] = {
      {ReactionTorque::kPaperFactor, 10.0, -0.02525666872463453, -0.5051333744926906},
      {ReactionTorque::kMainPropeller, 49.857142857142854, 0.4363199711959544, 8.726399423919087},
      {ReactionTorque::kNone, 7.0, -0.05999899646059284, -1.1999799292118567},
  };
  for (const Expected& e : cases) {
    INFO("reaction torque option " << static_cast<int>(e.option));
    uuvtrack::VehicleParams<S> p;
    p.reaction_torque = e.option;
    const uuvtrack::Model<S> model(p);
    const uuvtrack::Vector6<S> f = model.actuation(hc.tau);
    CHECK(static_cast<double>(f(3)) == Approx(e.roll_input).epsilon(handTol<S>()));
    const uuvtrack::Vector6<S> nu_dot = model.accelerations(hc.eta, hc.nu, hc.tau, hc.tau_d);
    CHECK(scaledError(nu_dot, expectedNuDot(e.v_dot, e.p_dot)) <= handTol<S>());
  }
}
