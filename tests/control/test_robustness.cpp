// Bad inputs (NaN, inf, time going backwards), validate() and the kind names.
#include <catch2/catch.hpp>

#include <cstring>
#include <limits>

#include "run/kind_controller.hpp"
#include "uuvtrack/control/controller.hpp"

#include "rk4_plant.hpp"

using namespace uuvtrack;
using namespace uuvtrack_test;

namespace {

template <class S>
ControllerParams<S> robustnessParams(ControllerKind kind) {
  ControllerParams<S> p = defaultControllerParams<S>(kind);
  p.tau_max = S(1e4);  // keep the law unsaturated so every sample matters
  return p;
}

}  // namespace

TEMPLATE_TEST_CASE("NaN / inf inputs: output held, reported, integrators untouched", "[control]",
                   float, double) {
  using S = TestType;
  const S nan = std::numeric_limits<S>::quiet_NaN();
  const S inf = std::numeric_limits<S>::infinity();
  for (int kind = 0; kind < 4; ++kind) {
    for (int bad = 0; bad < 4; ++bad) {  // NaN in eta, inf in nu, NaN in eta_d_dot, t backwards
      INFO("kind " << kind << " bad " << bad);
      const ControllerParams<S> p = robustnessParams<S>(static_cast<ControllerKind>(kind));
      sim::KindController<S> a(p), b(p);  // a sees the bad sample at k = 3, b never does
      Vector6<S> eta, nu, tau_a, tau_b;
      Reference<S> ref;
      for (int k = 0; k < 6; ++k) {
        sample(k, eta, nu, ref);
        const S t = S(k) * p.period;
        if (k == 3) {
          const Vector6<S> held = a.status().tau_sent;
          Vector6<S> eta_bad = eta, nu_bad = nu;
          Reference<S> ref_bad = ref;
          S t_bad = t;
          if (bad == 0) eta_bad(4) = nan;
          if (bad == 1) nu_bad(0) = inf;
          if (bad == 2) ref_bad.eta_d_dot(2) = nan;
          if (bad == 3) t_bad = S(1) * p.period;  // before the previous sample (t = 0.2)
          const Vector6<S> out = a.update(t_bad, eta_bad, nu_bad, ref_bad);
          CHECK(a.status().input_rejected);
          CHECK(a.status().rejected_samples == 1u);
          CHECK(out.allFinite());
          CHECK(out == held);
          CHECK(a.status().tau_sent == held);
          for (bool trig : a.status().triggered) CHECK_FALSE(trig);
          continue;  // b skips this sample
        }
        tau_a = a.update(t, eta, nu, ref);
        tau_b = b.update(t, eta, nu, ref);
        CHECK_FALSE(a.status().input_rejected);
        // Same command as the run that never saw the bad sample, to the last bit.
        CHECK(tau_a == tau_b);
      }
      CHECK(a.status().rejected_samples == 1u);
      CHECK(a.outputStatus().count == b.outputStatus().count);
      CHECK(tau_a.cwiseAbs().maxCoeff() > S(1));  // the law did produce something
    }
  }
}

TEMPLATE_TEST_CASE("a rejected first sample outputs zeros", "[control]", float, double) {
  using S = TestType;
  sim::KindController<S> c(defaultControllerParams<S>(ControllerKind::kEdlismc));
  Vector6<S> eta = Vector6<S>::Zero(), nu = Vector6<S>::Zero();
  eta(0) = std::numeric_limits<S>::quiet_NaN();
  const Vector6<S> out = c.update(S(0), eta, nu, Reference<S>());
  CHECK(out == Vector6<S>::Zero());
  CHECK(c.status().input_rejected);
  CHECK(c.outputStatus().count[0] == 0u);
  eta(0) = S(2);  // the next valid sample is a first sample: transmits, S = 0
  c.update(S(0.1), eta, nu, Reference<S>());
  CHECK_FALSE(c.status().input_rejected);
  CHECK(c.outputStatus().count[0] == 1u);
  CHECK(c.status().s_location.cwiseAbs().maxCoeff() == S(0));
  CHECK(c.status().tau_sent(0) < S(0));  // pushes back towards x = 0
}

TEMPLATE_TEST_CASE("status: gimbal-lock flag and saturation flags", "[control]", float, double) {
  using S = TestType;
  ControllerParams<S> p = defaultControllerParams<S>(ControllerKind::kPid);
  p.cos_theta_min = S(0.1);
  sim::KindController<S> c(p);
  Vector6<S> eta = Vector6<S>::Zero();
  eta(0) = S(5);    // 5 m off in x: 7500 N from Kp, clipped
  eta(4) = S(1.5);  // cos 1.5 = 0.07 < 0.1
  c.update(S(0), eta, Vector6<S>::Zero(), Reference<S>());
  CHECK(c.status().attitude == AttitudeStatus::kNearGimbalLock);
  CHECK(c.status().saturated[0]);
  CHECK(std::abs(c.status().tau_computed(0)) == p.tau_max);
  CHECK(c.status().triggered[0]);
  eta(4) = S(0.2);
  c.update(S(0.1), eta, Vector6<S>::Zero(), Reference<S>());
  CHECK(c.status().attitude == AttitudeStatus::kOk);
}

namespace {
template <class S>
void expectFailure(const ControllerParams<S>& p, const char* field, int index) {
  const ValidationResult r = validate(p);
  INFO("expected field " << field << "[" << index << "], got " << r.field << "[" << r.index << "] "
                         << (r.message ? r.message : ""));
  CHECK_FALSE(r.ok);
  CHECK(std::strcmp(r.field, field) == 0);
  CHECK(r.index == index);
  CHECK(r.message != nullptr);
}
}  // namespace

TEMPLATE_TEST_CASE("validate() names every bad value", "[control]", float, double) {
  using S = TestType;
  const S nan = std::numeric_limits<S>::quiet_NaN();
  const S inf = std::numeric_limits<S>::infinity();
  const ControllerParams<S> good = defaultControllerParams<S>(ControllerKind::kEdlismc);
  REQUIRE(validate(good).ok);
  REQUIRE(validate(table2ControllerParams<S>()).ok);
  for (int k = 0; k < 4; ++k)
    CHECK(validate(defaultControllerParams<S>(static_cast<ControllerKind>(k))).ok);

  auto p = good;
  p.ismc.location.alpha1(2) = S(0);
  expectFailure(p, "ismc.location.alpha1", 2);
  p = good;
  p.ismc.speed.alpha1(5) = S(-1);
  expectFailure(p, "ismc.speed.alpha1", 5);
  p = good;
  p.ismc.location.alpha2(1) = S(-0.1);
  expectFailure(p, "ismc.location.alpha2", 1);
  p = good;
  p.ismc.speed.alpha2(0) = S(-2);
  expectFailure(p, "ismc.speed.alpha2", 0);
  p = good;
  p.ismc.location.eps(4) = S(-1e-3);
  expectFailure(p, "ismc.location.eps", 4);
  p = good;
  p.ismc.speed.eps(3) = S(-1);
  expectFailure(p, "ismc.speed.eps", 3);
  p = good;
  p.trigger.sigma(1) = S(1);
  expectFailure(p, "trigger.sigma", 1);
  p = good;
  p.trigger.sigma(0) = S(-0.01);
  expectFailure(p, "trigger.sigma", 0);
  p = good;
  p.trigger.xi(5) = S(-1);
  expectFailure(p, "trigger.xi", 5);
  p = good;
  p.tau_max = S(0);
  expectFailure(p, "tau_max", -1);
  p = good;
  p.period = S(0);
  expectFailure(p, "period", -1);
  p = good;
  p.period = S(-0.1);
  expectFailure(p, "period", -1);
  p = good;
  p.trigger.min_interval = S(-0.1);
  expectFailure(p, "trigger.min_interval", -1);
  p = good;
  p.cos_theta_min = S(0);
  expectFailure(p, "cos_theta_min", -1);
  p = good;
  p.cos_theta_min = S(1);
  expectFailure(p, "cos_theta_min", -1);
  // Non-finite values.
  p = good;
  p.ismc.speed.eps(2) = nan;
  expectFailure(p, "ismc.speed.eps", 2);
  p = good;
  p.ismc.location.alpha1(0) = inf;
  expectFailure(p, "ismc.location.alpha1", 0);
  p = good;
  p.trigger.xi(3) = inf;
  expectFailure(p, "trigger.xi", 3);
  p = good;
  p.period = nan;
  expectFailure(p, "period", -1);
  p = good;
  p.tau_max = inf;
  expectFailure(p, "tau_max", -1);
  p = good;
  p.trigger.min_interval = nan;
  expectFailure(p, "trigger.min_interval", -1);
  p = good;
  p.pid.kd(1) = S(-1);
  expectFailure(p, "pid.kd", 1);
  p = good;
  p.dlpid.ki_speed(4) = nan;
  expectFailure(p, "dlpid.ki_speed", 4);
  // The model, with a dotted path.
  p = good;
  p.model.m0 = S(0);
  expectFailure(p, "model.m0", -1);
  p = good;
  p.model.d2 = S(-1);
  expectFailure(p, "model.d2", -1);
  p = good;
  p.model.zG = S(1);  // M no longer positive definite
  expectFailure(p, "model.zG", -1);
}

TEST_CASE("controller kind names round-trip", "[control]") {
  const ControllerKind kinds[] = {ControllerKind::kEdlismc, ControllerKind::kDlismc,
                                  ControllerKind::kPid, ControllerKind::kDlpid};
  const char* names[] = {"edlismc", "dlismc", "pid", "dlpid"};
  for (int i = 0; i < 4; ++i) {
    CHECK(std::strcmp(controllerKindName(kinds[i]), names[i]) == 0);
    ControllerKind k = ControllerKind::kPid;
    CHECK(controllerKindFromName(names[i], k));
    CHECK(k == kinds[i]);
  }
  ControllerKind k = ControllerKind::kDlpid;
  CHECK_FALSE(controllerKindFromName("EDLISMC", k));
  CHECK_FALSE(controllerKindFromName("edlism", k));
  CHECK_FALSE(controllerKindFromName("edlismcx", k));
  CHECK_FALSE(controllerKindFromName(nullptr, k));
  CHECK(k == ControllerKind::kDlpid);
}

TEST_CASE("table2ControllerParams(): Table 2 as printed, eps from eq. (50)", "[control]") {
  const auto p = table2ControllerParams<double>();
  CHECK(p.kind == ControllerKind::kEdlismc);
  CHECK(p.ismc.location.alpha1(2) == Approx(1e-4));
  CHECK(p.ismc.location.alpha2(2) == Approx(9e5));
  CHECK(p.ismc.speed.alpha2(0) == Approx(100));
  CHECK(p.ismc.speed.alpha1(4) == Approx(1));
  CHECK(p.ismc.location.eps(5) == Approx(1.0));  // 0.1 alpha1_psi = 0.1 * 10
  // Pitch: 2 * 1 * (0.01 * 200 + 10 + 2) / 4.63.
  CHECK(p.ismc.speed.eps(4) == Approx(2.0 * 14.0 / 4.63));
  // Roll includes the residual reaction torque (K_Q/K_T) 200.
  CHECK(p.ismc.speed.eps(3) ==
        Approx(2.0 * 0.01 * (2.0 + 10.0 + 4.0 + 200.0 * 0.027 / 0.063) / 4.63));
  CHECK(p.trigger.xi(3) == Approx(10));
  // The paper's coupling reading (eq. (33)-(38) as printed), where the default preset
  // leaves the m0 zG terms out (docs/equations.md D-6).
  CHECK(p.ismc.coupling == CouplingAcceleration::kMeasured);
  CHECK(defaultControllerParams<double>(ControllerKind::kEdlismc).ismc.coupling ==
        CouplingAcceleration::kNone);
}
