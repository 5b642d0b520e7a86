// Location and speed loops on their own: sat(), S(0) = 0, ideal inner loop, exact inverse
// dynamics, analytic nu_d_dot, and the Lyapunov decrease of the speed loop.
#include <catch2/catch.hpp>

#include <cmath>
#include <type_traits>

#include "rk4_plant.hpp"
#include "uuvtrack/control/controller.hpp"

using namespace uuvtrack;
using uuvtrack_test::PlantState;
using uuvtrack_test::vec6;

namespace {

template <class S>
S tol(double f, double d) {
  return std::is_same<S, float>::value ? S(f) : S(d);
}

// Scenario-1 reference of the paper (psi_d = 0.025 pi t crosses +-pi/2 at t = 20 s).
template <class S>
Reference<S> scenario1(S t) {
  using std::cos;
  using std::sin;
  const S pi = S(3.14159265358979323846);
  const S w = S(0.025) * pi;
  Reference<S> r;
  r.eta_d << S(10) * sin(w * t), S(10) * cos(w * t), S(1) + S(0.25) * t, S(0), std::atan(S(1) / pi),
      w * t;
  r.eta_d_dot << S(10) * w * cos(w * t), -S(10) * w * sin(w * t), S(0.25), S(0), S(0), w;
  r.eta_d_ddot << -S(10) * w * w * sin(w * t), -S(10) * w * w * cos(w * t), S(0), S(0), S(0), S(0);
  return r;
}

template <class S>
ControllerParams<S> testParams(ControllerKind kind) {
  // Explicit gains, not the defaults, so that these unit tests do not move when the defaults
  // are retuned (docs/lab/tuning.md).
  ControllerParams<S> p;
  p.kind = kind;
  p.ismc.location.alpha1 = vec6<S>(1, 1, 1, 5, 5, 5);
  p.ismc.location.alpha2 = vec6<S>(0.5, 0.5, 0.5, 5, 5, 5);
  p.ismc.location.eps = vec6<S>(0.5, 0.5, 0.5, 1, 1, 1);
  p.ismc.speed.alpha1 = vec6<S>(5, 5, 5, 2, 2, 2);
  p.ismc.speed.alpha2 = vec6<S>(25, 25, 25, 10, 10, 10);
  p.ismc.speed.eps = vec6<S>(5, 5, 5, 10, 10, 10);
  p.ismc.coupling = CouplingAcceleration::kMeasured;  // eq. (33)-(38) as printed
  p.trigger.policy = TriggerPolicyParams<S>::paper();
  return p;
}

}  // namespace

TEMPLATE_TEST_CASE("vector sat() is eq. (16) per channel", "[control]", float, double) {
  using S = TestType;
  const Vector6<S> s = vec6<S>(-3, -1, -0.25, 0, 0.999, 7);
  const Vector6<S> out = uuvtrack::sat(s);
  CHECK(out == vec6<S>(-1, -1, -0.25, 0, 0.999, 1));
}

TEMPLATE_TEST_CASE("both surfaces start at zero: h(0) = -alpha1 e(0)", "[control]", float, double) {
  using S = TestType;
  const ControllerParams<S> p = testParams<S>(ControllerKind::kDlismc);
  DualLoopIsmc<S> c(p);
  const Vector6<S> eta = vec6<S>(10, 5, 10, 0.1, 0.2, 0.1);
  const Vector6<S> nu = vec6<S>(0.3, -0.2, 0.1, 0.05, -0.02, 0.03);
  const Reference<S> ref = scenario1(S(0));
  c.update(S(0), eta, nu, ref);
  CHECK(c.location().surface().cwiseAbs().maxCoeff() == S(0));
  CHECK(c.speed().surface().cwiseAbs().maxCoeff() == S(0));
  // h_0 = -alpha1 e_0 exactly, then h_1 = h_0 + T alpha2 e_0.
  const Vector6<S> e0 = poseError(eta, ref.eta_d);
  const Vector6<S> h1 =
      -p.ismc.location.alpha1.cwiseProduct(e0) + p.period * p.ismc.location.alpha2.cwiseProduct(e0);
  CHECK((c.location().integral() - h1).cwiseAbs().maxCoeff() <= tol<S>(1e-4, 1e-12));
  // After reset() the next sample is a first sample again.
  c.reset();
  c.update(S(5), eta + Vector6<S>::Constant(S(0.5)), nu, scenario1(S(5)));
  CHECK(c.location().surface().cwiseAbs().maxCoeff() == S(0));
  CHECK(c.speed().surface().cwiseAbs().maxCoeff() == S(0));
}

TEMPLATE_TEST_CASE("location loop with an ideal inner loop drives e to zero through psi = pi/2",
                   "[control]", float, double) {
  using S = TestType;
  // nu = nu_d exactly; eta_dot = J(eta) nu_d integrated with explicit Euler at dt = 1 ms,
  // the loop sampled at the same dt. Scenario 1's reference (psi crosses pi/2 at 20 s and
  // 3 pi/2 at 60 s, where the paper's row-by-row eq. (18)-(23) is singular).
  // Initial error 1 m / 0.3 rad; error poles at -0.5 1/s (x y z) and -1 1/s (angles).
  const ControllerParams<S> p = testParams<S>(ControllerKind::kDlismc);
  const S dt = S(1e-3);
  LocationLoop<S> loop(p.ismc.location, dt, p.cos_theta_min);
  Vector6<S> eta = scenario1(S(0)).eta_d + vec6<S>(1, -1, 0.8, 0.2, 0.1, -0.3);
  S max_late = S(0);
  bool finite = true;
  for (int k = 0; k <= 65000; ++k) {
    const S t = S(k) * dt;
    const Vector6<S> nu_d = loop.compute(eta, Vector6<S>::Zero(), scenario1(t));
    loop.commit(false);
    finite = finite && nu_d.allFinite();
    if (t >= S(40)) max_late = std::max(max_late, loop.error().cwiseAbs().maxCoeff());
    Vector6<S> eta_dot;
    etaDot(eta, nu_d, eta_dot);
    eta += dt * eta_dot;
  }
  CHECK(finite);
  // Bound: 1e-4 (double), 2e-3 (float, the rounding of eta += dt eta_dot accumulates).
  CHECK(max_late <= tol<S>(2e-3, 1e-4));
}

TEMPLATE_TEST_CASE("speed loop on the nominal model gives back nu_dot* exactly", "[control]", float,
                   double) {
  using S = TestType;
  ControllerParams<S> p = testParams<S>(ControllerKind::kDlismc);
  p.ismc.compensate_reaction_torque = true;
  p.ismc.coupling = CouplingAcceleration::kCommanded;
  p.tau_max = S(1e6);  // no saturation
  const Model<S> model(p.model);
  const Vector6<S> eta = vec6<S>(1, 2, 3, 0.3, -0.4, 2.0);
  const Vector6<S> nu_d = vec6<S>(0.5, -0.3, 0.2, 0.1, -0.2, 0.15);
  const Vector6<S> nu_d_dot = vec6<S>(0.05, 0.1, -0.2, 0.3, -0.1, 0.2);
  SpeedLoop<S> loop(p.ismc, p.model, p.tau_max, p.period);
  // First sample (S = 0), then a second one with a velocity error (S != 0).
  const Vector6<S> nus[2] = {vec6<S>(0.7, -0.1, 0.3, -0.2, 0.1, 0.4),
                             vec6<S>(0.4, -0.5, 0.25, 0.3, -0.3, 0.0)};
  for (const Vector6<S>& nu : nus) {
    const Vector6<S> tau = loop.compute(eta, nu, nu_d, nu_d_dot);
    const Vector6<S> acc = model.accelerations(eta, nu, tau, Vector6<S>::Zero());
    CHECK((acc - loop.nuDotStar()).cwiseAbs().maxCoeff() <= tol<S>(2e-4, 1e-11));
    CHECK_FALSE(loop.anySaturated());
    loop.commit();
  }
  CHECK(loop.surface().cwiseAbs().maxCoeff() > S(0.1));  // the second sample was off the surface

  // Without the roll compensation (the paper's eq. (36)) the roll row is off by 1 + K_Q/K_T.
  p.ismc.compensate_reaction_torque = false;
  SpeedLoop<S> raw(p.ismc, p.model, p.tau_max, p.period);
  const Vector6<S> tau = raw.compute(eta, nus[0], nu_d, nu_d_dot);
  const Vector6<S> acc = model.accelerations(eta, nus[0], tau, Vector6<S>::Zero());
  CHECK(std::abs(acc(3) - raw.nuDotStar()(3)) > S(1));
}

TEMPLATE_TEST_CASE("speed loop: coupling none leaves out exactly the m0 zG terms", "[control]",
                   float, double) {
  // kNone computes diag(M) nu_dot* + b: it differs from kCommanded by M_off nu_dot* (the
  // m0 zG entries of u, v, p, q) and nowhere else, and at the first sample it equals
  // kMeasured (whose acceleration is zero there).
  using S = TestType;
  ControllerParams<S> p = testParams<S>(ControllerKind::kDlismc);
  p.ismc.compensate_reaction_torque = false;  // tau is the law itself
  p.tau_max = S(1e6);                         // no saturation
  const Model<S> model(p.model);
  Matrix6<S> m_off = model.M();
  m_off.diagonal().setZero();
  REQUIRE(m_off.cwiseAbs().maxCoeff() > S(1));  // the vehicle has an m0 zG coupling
  const Vector6<S> eta = vec6<S>(1, 2, 3, 0.3, -0.4, 2.0);
  const Vector6<S> nu_d = vec6<S>(0.5, -0.3, 0.2, 0.1, -0.2, 0.15);
  const Vector6<S> nu_d_dot = vec6<S>(0.05, 0.1, -0.2, 0.3, -0.1, 0.2);
  auto loopWith = [&](CouplingAcceleration c) {
    ControllerParams<S> q = p;
    q.ismc.coupling = c;
    return SpeedLoop<S>(q.ismc, q.model, q.tau_max, q.period);
  };
  SpeedLoop<S> none = loopWith(CouplingAcceleration::kNone);
  SpeedLoop<S> commanded = loopWith(CouplingAcceleration::kCommanded);
  SpeedLoop<S> measured = loopWith(CouplingAcceleration::kMeasured);
  const Vector6<S> nus[2] = {vec6<S>(0.7, -0.1, 0.3, -0.2, 0.1, 0.4),
                             vec6<S>(0.4, -0.5, 0.25, 0.3, -0.3, 0.0)};
  for (int k = 0; k < 2; ++k) {
    INFO("sample " << k);
    const Vector6<S> t_none = none.compute(eta, nus[k], nu_d, nu_d_dot);
    const Vector6<S> t_cmd = commanded.compute(eta, nus[k], nu_d, nu_d_dot);
    const Vector6<S> t_meas = measured.compute(eta, nus[k], nu_d, nu_d_dot);
    REQUIRE(none.nuDotStar() == commanded.nuDotStar());
    const Vector6<S> coupling = m_off * none.nuDotStar();
    CHECK(coupling.cwiseAbs().maxCoeff() > S(0.1));  // the terms matter at this state
    CHECK((t_cmd - t_none - coupling).cwiseAbs().maxCoeff() <= tol<S>(1e-3, 1e-10));
    CHECK(t_none(2) == t_cmd(2));  // heave and yaw carry no m0 zG entry
    CHECK(t_none(5) == t_cmd(5));
    if (k == 0) {
      CHECK(t_meas == t_none);
    } else {
      CHECK((t_meas - t_none).cwiseAbs().maxCoeff() > S(0.1));
    }
    none.commit();
    commanded.commit();
    measured.commit();
  }
}

TEMPLATE_TEST_CASE("speed loop clips at tau_max and flags saturation", "[control]", float, double) {
  using S = TestType;
  ControllerParams<S> p = testParams<S>(ControllerKind::kDlismc);
  SpeedLoop<S> loop(p.ismc, p.model, p.tau_max, p.period);
  const Vector6<S> nu = vec6<S>(3, 0, 0, 0, 0, 0);  // damping 148 * 9 + 300 N in surge alone
  const Vector6<S>& tau = loop.compute(Vector6<S>::Zero(), nu, nu, Vector6<S>::Zero());
  CHECK(tau(0) == p.tau_max);
  CHECK(loop.saturated()[0]);
  CHECK_FALSE(loop.saturated()[5]);
  CHECK(loop.tauUnclipped()(0) > S(1000));
}

TEST_CASE("JinvDot matches a central difference of J^-1 along the motion", "[control]") {
  using S = double;
  const Vector6<S> eta = vec6<S>(1, 2, 3, 0.4, -0.7, 1.9);
  const Vector6<S> nu = vec6<S>(0.5, -0.3, 0.2, 0.4, -0.6, 0.8);
  Vector6<S> eta_dot;
  etaDot(eta, nu, eta_dot);
  const S d = 1e-6;
  const Matrix6<S> numeric = (Jinv<S>(eta + d * eta_dot) - Jinv<S>(eta - d * eta_dot)) / (2 * d);
  const Matrix6<S> analytic = LocationLoop<S>::JinvDot(eta, nu, eta_dot);
  CHECK((numeric - analytic).cwiseAbs().maxCoeff() < 1e-8);
}

TEST_CASE("analytic nu_d_dot matches the difference of nu_d over a short period", "[control]") {
  using S = double;
  // Loop sampled at T = 1e-5 s; eta moves with a constant nu; the reference is scenario 1.
  // (nu_d,k+1 - nu_d,k) / T = nu_d_dot,k + O(T).
  ControllerParams<S> p = testParams<S>(ControllerKind::kDlismc);
  const S T = 1e-5;
  LocationLoop<S> loop(p.ismc.location, T, p.cos_theta_min);
  Vector6<S> eta = scenario1(S(3)).eta_d + vec6<S>(0.4, -0.3, 0.2, 0.05, 0.1, -0.08);
  const Vector6<S> nu = vec6<S>(0.6, -0.2, 0.3, 0.2, -0.3, 0.25);
  // Warm up so that h differs from -alpha1 e (S != 0, inside the boundary layer).
  for (int k = 0; k < 3; ++k) {
    loop.compute(eta, nu, scenario1(S(3) + S(k) * T));
    loop.commit(false);
    Vector6<S> ed;
    etaDot(eta, nu, ed);
    eta += T * ed;
  }
  const Vector6<S> nu_d0 = loop.compute(eta, nu, scenario1(S(3) + S(3) * T));
  const Vector6<S> analytic = loop.nuDDot();
  REQUIRE(loop.surface().cwiseAbs().maxCoeff() < 1.0);
  loop.commit(false);
  Vector6<S> ed;
  etaDot(eta, nu, ed);
  eta += T * ed;
  const Vector6<S> nu_d1 = loop.compute(eta, nu, scenario1(S(3) + S(4) * T));
  const Vector6<S> numeric = (nu_d1 - nu_d0) / T;
  CHECK((numeric - analytic).cwiseAbs().maxCoeff() < 1e-3 * (1.0 + analytic.cwiseAbs().maxCoeff()));
  CHECK(analytic.cwiseAbs().maxCoeff() > 0.05);  // not trivially zero
}

namespace {
// Closed loop of the speed loop alone on the nominal model (no disturbance, no
// saturation, commanded coupling, roll compensation on), nu_d stepped at k = 5 so that the
// surfaces jump outside the boundary layer. Returns the largest V_{k+1} - V_k over the
// samples where some |S_j| > 1 (channels `first`..`first + n - 1`), and how many such samples.
template <class S>
std::pair<double, int> lyapunovRun(S period, int first, int n, int samples) {
  ControllerParams<S> p = testParams<S>(ControllerKind::kDlismc);
  p.tau_max = S(1e6);
  p.period = period;
  p.ismc.coupling = CouplingAcceleration::kCommanded;
  SpeedLoop<S> loop(p.ismc, p.model, p.tau_max, p.period);
  const Model<S> plant(p.model);
  PlantState<S> x;
  Vector6<S> nu_d = Vector6<S>::Zero();
  double worst = -1e300;
  int outside = 0;
  double v_prev = 0;
  bool prev_outside = false;
  for (int k = 0; k < samples; ++k) {
    if (k == 5) nu_d = vec6<S>(0.5, -0.4, 0.3, 0.6, -0.5, 0.4);
    const Vector6<S> tau = loop.compute(x.eta, x.nu, nu_d, Vector6<S>::Zero());
    const Vector6<S> s = loop.surface();
    const double v = 0.5 * static_cast<double>(s.segment(first, n).squaredNorm());
    if (prev_outside) {
      worst = std::max(worst, v - v_prev);
      ++outside;
    }
    prev_outside = s.segment(first, n).cwiseAbs().maxCoeff() > S(1);
    v_prev = v;
    loop.commit();
    uuvtrack_test::integrate(plant, x, S(k) * period, period, tau, S(0),
                             std::min(period, S(0.01)) / S(4));
  }
  return {worst, outside};
}
}  // namespace

TEMPLATE_TEST_CASE("speed loop: V = 1/2 sum S^2 decreases outside the boundary layer", "[control]",
                   float, double) {
  using S = TestType;
  // (a) All six channels, sampled at T = 2 ms (faster than the rotational time constant
  // Ixx/d2 = 20 ms): the sampled law behaves as the continuous one, V_dot = -sum eps |S|.
  const auto all = lyapunovRun<S>(S(0.002), 0, 6, 1500);
  CHECK(all.second > 50);
  CHECK(all.first < 0.0);
  // (b) The paper's T = 0.1 s, translational channels u v w (time constant m0/dt2 = 1.25 s
  // >> T, so the zero-order hold realises nu_dot* over the period).
  const auto trans = lyapunovRun<S>(S(0.1), 0, 3, 60);
  CHECK(trans.second >= 3);
  CHECK(trans.first < 0.0);
  // (c) Documented limitation: at T = 0.1 s the rotational channels do NOT satisfy it:
  // with tau held for 5 time constants, p settles at the damping balance and realises only
  // about 1/(a T) = 1/5 of T nu_dot*, while h still integrates at full rate.
  const auto rot = lyapunovRun<S>(S(0.1), 3, 3, 60);
  CHECK(rot.first > 0.0);
}
