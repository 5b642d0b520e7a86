// The controller skeleton (ControllerBase): the sample guard of every controller type, the
// status every controller reports, and the compile-time StaticController against the
// run-time Controller facade.
#include <catch2/catch.hpp>

#include <cstddef>
#include <limits>
#include <string>
#include <type_traits>

#include "rk4_plant.hpp"
#include "run/kind_controller.hpp"
#include "uuvtrack/control/controller.hpp"
#include "uuvtrack/control/static_controller.hpp"

using namespace uuvtrack;
using namespace uuvtrack_test;

namespace {

constexpr ControllerKind kKinds[] = {ControllerKind::kEdlismc, ControllerKind::kDlismc,
                                     ControllerKind::kPid, ControllerKind::kDlpid};

template <class S>
ControllerParams<S> params(ControllerKind kind) {
  ControllerParams<S> p = defaultControllerParams<S>(kind);
  p.tau_max = S(1e4);  // unsaturated: every sample matters
  return p;
}

// Every field but the rejection counter, bit for bit.
template <class S>
bool sameStatus(const ControllerStatus<S>& a, const ControllerStatus<S>& b) {
  return a.tau_computed == b.tau_computed && a.tau_sent == b.tau_sent && a.nu_d == b.nu_d &&
         a.s_location == b.s_location && a.s_speed == b.s_speed && a.triggered == b.triggered &&
         a.saturated == b.saturated && a.attitude == b.attitude &&
         a.input_rejected == b.input_rejected;
}

// Kinds of bad sample: NaN eta, inf nu, NaN reference, t not after the previous one, and
// a finite sample whose candidate overflows (|nu| near the largest finite value).
constexpr int kBadKinds = 5;

template <class S>
void spoil(int bad, S& t, Vector6<S>& eta, Vector6<S>& nu, Reference<S>& ref, S period) {
  const S nan = std::numeric_limits<S>::quiet_NaN();
  if (bad == 0) eta(4) = nan;
  if (bad == 1) nu(0) = std::numeric_limits<S>::infinity();
  if (bad == 2) ref.eta_d_dot(2) = nan;
  if (bad == 3) t = S(1) * period;  // before the previous accepted sample (t = 0.2)
  if (bad == 4) nu(0) = std::numeric_limits<S>::max() / S(4);
}

// Controller `a` is offered a bad sample at k = 3, `b` never is: a holds its command and
// status, counts the rejection, and then goes on bit for bit like b. Works for every type
// with update(t, eta, nu, ref) and status().
template <class C, class Make>
void checkGuard(Make make, typename C::Scalar period) {
  using S = typename C::Scalar;
  for (int bad = 0; bad < kBadKinds; ++bad) {
    INFO("bad sample " << bad);
    C a = make(), b = make();
    Vector6<S> eta, nu;
    Reference<S> ref;
    Vector6<S> out_a = Vector6<S>::Zero();
    for (int k = 0; k < 8; ++k) {
      sample(k, eta, nu, ref);
      S t = S(k) * period;
      if (k == 3) {
        const ControllerStatus<S> before = a.status();
        spoil(bad, t, eta, nu, ref, period);
        const Vector6<S> out = a.update(t, eta, nu, ref);
        CHECK(a.status().input_rejected);
        CHECK(a.status().rejected_samples == 1u);
        CHECK(out == before.tau_sent);
        CHECK(a.status().tau_sent == before.tau_sent);
        CHECK(a.status().tau_computed == before.tau_computed);
        CHECK(a.status().nu_d == before.nu_d);
        CHECK(a.status().s_location == before.s_location);
        CHECK(a.status().s_speed == before.s_speed);
        CHECK(a.status().saturated == before.saturated);
        for (bool trig : a.status().triggered) CHECK_FALSE(trig);
        continue;
      }
      out_a = a.update(t, eta, nu, ref);
      const Vector6<S> out_b = b.update(t, eta, nu, ref);
      CHECK_FALSE(a.status().input_rejected);
      CHECK(out_a == out_b);
      CHECK(sameStatus(a.status(), b.status()));
    }
    CHECK(a.status().rejected_samples == 1u);
    CHECK(b.status().rejected_samples == 0u);
    CHECK(out_a.cwiseAbs().maxCoeff() > S(1));  // the law did produce something
    // reset(): back to a first sample, counters cleared, the same as a fresh controller.
    a.reset();
    C fresh = make();
    sample(0, eta, nu, ref);
    CHECK(a.status().rejected_samples == 0u);
    CHECK(a.update(S(0), eta, nu, ref) == fresh.update(S(0), eta, nu, ref));
    CHECK(sameStatus(a.status(), fresh.status()));
  }
}

// A rejected first sample returns zeros and leaves the next valid sample a first sample.
template <class C, class Make>
void checkRejectedFirst(Make make) {
  using S = typename C::Scalar;
  C a = make(), b = make();
  Vector6<S> eta, nu;
  Reference<S> ref;
  sample(0, eta, nu, ref);
  Vector6<S> bad_eta = eta;
  bad_eta(0) = std::numeric_limits<S>::quiet_NaN();
  CHECK(a.update(S(0), bad_eta, nu, ref) == Vector6<S>::Zero());
  CHECK(a.status().input_rejected);
  CHECK(a.status().tau_computed == Vector6<S>::Zero());
  CHECK(a.update(S(0.1), eta, nu, ref) == b.update(S(0.1), eta, nu, ref));
  CHECK(sameStatus(a.status(), b.status()));
}

template <class S, ControllerKind K>
void checkStaticGuard() {
  const ControllerParams<S> p = params<S>(K);
  auto make = [&p] { return StaticController<S, K>(p); };
  checkGuard<StaticController<S, K>>(make, p.period);
  checkRejectedFirst<StaticController<S, K>>(make);
}

// The status every controller reports: one type, and for PID / DLPID zero surfaces.
template <class C>
constexpr bool kReportsControllerStatus =
    std::is_same<decltype(std::declval<const C&>().status()),
                 const ControllerStatus<typename C::Scalar>&>::value;

// Runs the facade of kind K and StaticController<S, K> side by side on the closed loop of
// plant.hpp (each with its own plant copy): every output, status and trigger counter must
// be the same to the last bit, and so must the plant states.
template <class S, ControllerKind K>
void checkSameAsFacade() {
  ControllerParams<S> p = defaultControllerParams<S>(K);
  p.ismc.anti_windup = AntiWindup::kConditional;
  p.tau_max = S(100);  // clips at the start
  sim::KindController<S> facade(p);
  StaticController<S, K> fixed(p);
  const Model<S> plant(p.model);
  PlantState<S> xa, xb;
  xa.eta = vec6<S>(4.0, -3.0, 2.0, 0.3, 0.1, 0.5);
  xb = xa;
  bool same = true;
  int saturated = 0;
  for (int k = 0; k < 300; ++k) {
    const S t = S(k) * p.period;
    const Reference<S> r = slowTrajectory(t);
    const Vector6<S> tau_a = facade.update(t, xa.eta, xa.nu, r);
    const Vector6<S> tau_b = fixed.update(t, xb.eta, xb.nu, r);
    same = same && tau_a == tau_b && sameStatus(facade.status(), fixed.status()) &&
           facade.outputStatus().count == fixed.outputStatus().count &&
           facade.outputStatus().triggered == fixed.outputStatus().triggered;
    for (bool s : fixed.status().saturated) saturated += s ? 1 : 0;
    integrate(plant, xa, t, p.period, tau_a, S(0.5));
    integrate(plant, xb, t, p.period, tau_b, S(0.5));
  }
  CHECK(same);
  CHECK(xa.eta == xb.eta);
  CHECK(xa.nu == xb.nu);
  CHECK(facade.outputStatus().min_interval == fixed.outputStatus().min_interval);
  CHECK(facade.outputStatus().max_interval == fixed.outputStatus().max_interval);
  CHECK(saturated > 0);  // the clipping path was exercised
  std::uint32_t events = 0;
  for (std::uint32_t c : fixed.outputStatus().count) events += c;
  if (K == ControllerKind::kEdlismc)
    CHECK(events < 6u * 300u);  // the gate held some samples
  else
    CHECK(events == 6u * 300u);  // time-triggered: every sample counted
}

}  // namespace

static_assert(kReportsControllerStatus<DualLoopIsmc<float>>, "status() shape");
static_assert(kReportsControllerStatus<Pid<double>>, "status() shape");
static_assert(kReportsControllerStatus<DualLoopPid<float>>, "status() shape");
static_assert(kReportsControllerStatus<sim::KindController<double>>, "status() shape");
static_assert(kReportsControllerStatus<Controller<Pid<float>, ForceOutput<float>>>,
              "status() shape");
static_assert(kReportsControllerStatus<StaticController<float, ControllerKind::kEdlismc>>,
              "status() shape");
static_assert(kReportsControllerStatus<StaticController<double, ControllerKind::kDlpid>>,
              "status() shape");
// The compile-time controller holds only its law: no PID inside an EDLISMC one.
static_assert(std::is_same<StaticController<float, ControllerKind::kEdlismc>::Law,
                           DualLoopIsmc<float>>::value,
              "EDLISMC law");
static_assert(std::is_same<StaticController<float, ControllerKind::kPid>::Law, Pid<float>>::value,
              "PID law");
static_assert(
    std::is_same<StaticController<double, ControllerKind::kDlpid>::Law, DualLoopPid<double>>::value,
    "DLPID law");
static_assert(sizeof(StaticController<float, ControllerKind::kEdlismc>) <
                  sizeof(sim::KindController<float>) - sizeof(Pid<float>) -
                      sizeof(DualLoopPid<float>),
              "StaticController<kEdlismc> holds no PID");
static_assert(std::is_base_of<Controller<DualLoopIsmc<float>, ForceOutput<float>>,
                              StaticController<float, ControllerKind::kDlismc>>::value,
              "EDLISMC and DLISMC share their base");

TEMPLATE_TEST_CASE("guard: a rejected sample holds the last command, resume is bit-identical",
                   "[control][guard]", float, double) {
  using S = TestType;
  SECTION("DualLoopIsmc") {
    const ControllerParams<S> p = params<S>(ControllerKind::kDlismc);
    auto make = [&p] { return DualLoopIsmc<S>(p); };
    checkGuard<DualLoopIsmc<S>>(make, p.period);
    checkRejectedFirst<DualLoopIsmc<S>>(make);
  }
  SECTION("DualLoopIsmc with backward-difference nu_d_dot") {
    ControllerParams<S> p = params<S>(ControllerKind::kDlismc);
    p.ismc.nu_d_dot = NuDotDesiredSource::kBackwardDifference;
    auto make = [&p] { return DualLoopIsmc<S>(p); };
    checkGuard<DualLoopIsmc<S>>(make, p.period);
  }
  SECTION("Pid") {
    const ControllerParams<S> p = params<S>(ControllerKind::kPid);
    auto make = [&p] { return Pid<S>(p); };
    checkGuard<Pid<S>>(make, p.period);
    checkRejectedFirst<Pid<S>>(make);
  }
  SECTION("DualLoopPid") {
    const ControllerParams<S> p = params<S>(ControllerKind::kDlpid);
    auto make = [&p] { return DualLoopPid<S>(p); };
    checkGuard<DualLoopPid<S>>(make, p.period);
    checkRejectedFirst<DualLoopPid<S>>(make);
  }
  SECTION("Controller<DualLoopIsmc, ForceOutput>, event-triggered") {
    const ControllerParams<S> p = params<S>(ControllerKind::kEdlismc);
    auto make = [&p] { return Controller<DualLoopIsmc<S>, ForceOutput<S>>(p, {}, true); };
    checkGuard<Controller<DualLoopIsmc<S>, ForceOutput<S>>>(make, p.period);
  }
  SECTION("StaticController, every kind") {
    checkStaticGuard<S, ControllerKind::kEdlismc>();
    checkStaticGuard<S, ControllerKind::kDlismc>();
    checkStaticGuard<S, ControllerKind::kPid>();
    checkStaticGuard<S, ControllerKind::kDlpid>();
  }
  SECTION("Controller facade, every kind") {
    for (ControllerKind kind : kKinds) {
      INFO("kind " << controllerKindName(kind));
      const ControllerParams<S> p = params<S>(kind);
      auto make = [&p] { return sim::KindController<S>(p); };
      checkGuard<sim::KindController<S>>(make, p.period);
      checkRejectedFirst<sim::KindController<S>>(make);
    }
  }
}

TEMPLATE_TEST_CASE("status: the same shape for every controller", "[control][status]", float,
                   double) {
  using S = TestType;
  Vector6<S> eta, nu;
  Reference<S> ref;
  sample(2, eta, nu, ref);
  const S t = S(0);

  // Bare laws: time-triggered, tau_sent is tau_computed, every channel transmitted.
  DualLoopIsmc<S> ismc(params<S>(ControllerKind::kDlismc));
  Pid<S> pid(params<S>(ControllerKind::kPid));
  DualLoopPid<S> dlpid(params<S>(ControllerKind::kDlpid));
  const ControllerStatus<S>* laws[] = {&ismc.status(), &pid.status(), &dlpid.status()};
  for (const ControllerStatus<S>* s : laws) {  // zeros before the first sample
    CHECK(s->tau_computed == Vector6<S>::Zero());
    CHECK(s->tau_sent == Vector6<S>::Zero());
    CHECK(s->nu_d == Vector6<S>::Zero());
    CHECK(s->rejected_samples == 0u);
    CHECK_FALSE(s->input_rejected);
    for (bool b : s->triggered) CHECK_FALSE(b);
    CHECK(s->attitude == AttitudeStatus::kOk);
  }
  ismc.update(t, eta, nu, ref);
  pid.update(t, eta, nu, ref);
  dlpid.update(t, eta, nu, ref);
  for (const ControllerStatus<S>* s : laws) {
    CHECK(s->tau_sent == s->tau_computed);
    CHECK(s->tau_computed.cwiseAbs().maxCoeff() > S(0));
    for (bool b : s->triggered) CHECK(b);
    CHECK_FALSE(s->input_rejected);
  }
  CHECK(ismc.status().tau_computed == ismc.tau());
  CHECK(ismc.status().nu_d == ismc.location().nuD());
  CHECK(ismc.status().s_location == ismc.location().surface());
  CHECK(ismc.status().s_speed == ismc.speed().surface());
  CHECK(ismc.status().saturated == ismc.speed().saturated());
  CHECK(pid.status().s_location == Vector6<S>::Zero());
  CHECK(pid.status().s_speed == Vector6<S>::Zero());
  CHECK(pid.status().nu_d == Jinv(eta) * ref.eta_d_dot);
  CHECK(dlpid.status().s_location == Vector6<S>::Zero());
  CHECK(dlpid.status().s_speed == Vector6<S>::Zero());
  CHECK(dlpid.status().nu_d == dlpid.nuD());
  CHECK(dlpid.status().nu_d.cwiseAbs().maxCoeff() > S(0));

  // The attitude flag is the guard's, the same for every law.
  ControllerParams<S> pg = params<S>(ControllerKind::kDlismc);
  pg.cos_theta_min = S(0.1);
  Vector6<S> eta_pitch = eta;
  eta_pitch(4) = S(1.5);  // cos 1.5 = 0.07 < 0.1
  DualLoopIsmc<S> ismc_g(pg);
  Pid<S> pid_g(pg);
  DualLoopPid<S> dlpid_g(pg);
  ismc_g.update(t, eta_pitch, nu, ref);
  pid_g.update(t, eta_pitch, nu, ref);
  dlpid_g.update(t, eta_pitch, nu, ref);
  CHECK(ismc_g.status().attitude == AttitudeStatus::kNearGimbalLock);
  CHECK(pid_g.status().attitude == AttitudeStatus::kNearGimbalLock);
  CHECK(dlpid_g.status().attitude == AttitudeStatus::kNearGimbalLock);

  // Facade and static controller: status() forwards the law's (the same object).
  for (ControllerKind kind : kKinds) {
    INFO("kind " << controllerKindName(kind));
    const ControllerParams<S> p = params<S>(kind);
    sim::KindController<S> c(p);
    c.update(t, eta, nu, ref);
    const ControllerStatus<S>* law = nullptr;
    if (kind == ControllerKind::kPid)
      law = &c.pid().status();
    else if (kind == ControllerKind::kDlpid)
      law = &c.dualLoopPid().status();
    else
      law = &c.dualLoopIsmc().status();
    CHECK(&c.status() == law);
    CHECK(c.status().triggered == c.outputStatus().triggered);
    for (std::size_t i = 0; i < 6; ++i) CHECK(c.outputStatus().count[i] == 1u);
    CHECK(c.status().s_location == Vector6<S>::Zero());  // S_0 = 0 for the ISMC too
    sample(3, eta, nu, ref);
    c.update(p.period, eta, nu, ref);
    sample(2, eta, nu, ref);
    const bool ismc_kind = kind == ControllerKind::kEdlismc || kind == ControllerKind::kDlismc;
    CHECK((c.status().s_location.cwiseAbs().maxCoeff() > S(0)) == ismc_kind);
    CHECK((c.status().s_speed.cwiseAbs().maxCoeff() > S(0)) == ismc_kind);
  }
  StaticController<S, ControllerKind::kEdlismc> e(params<S>(ControllerKind::kEdlismc));
  e.update(t, eta, nu, ref);
  CHECK(&e.status() == &e.law().status());
  CHECK(e.status().tau_sent == e.status().tau_computed);  // first sample: all transmitted
  CHECK(StaticController<S, ControllerKind::kEdlismc>::kind() == ControllerKind::kEdlismc);
}

TEMPLATE_TEST_CASE("StaticController<K> gives the facade's tau sequence, to the last bit",
                   "[control][static]", float, double) {
  using S = TestType;
  SECTION("kEdlismc") { checkSameAsFacade<S, ControllerKind::kEdlismc>(); }
  SECTION("kDlismc") { checkSameAsFacade<S, ControllerKind::kDlismc>(); }
  SECTION("kPid") { checkSameAsFacade<S, ControllerKind::kPid>(); }
  SECTION("kDlpid") { checkSameAsFacade<S, ControllerKind::kDlpid>(); }
}

TEMPLATE_TEST_CASE("rule sets: Controller::validate refuses a rule the gates do not compile",
                   "[control][trigger]", float, double) {
  using S = TestType;
  using Filtered =
      StaticController<S, ControllerKind::kEdlismc, kTriggerRules<TriggerPolicy::kFiltered>>;
  ControllerParams<S> p = defaultControllerParams<S>(ControllerKind::kEdlismc);
  p.trigger.policy.kind = TriggerPolicy::kFiltered;
  CHECK(Filtered::validate(p).ok);
  p.trigger.policy.kind = TriggerPolicy::kStatic;
  CHECK(Filtered::validate(p).ok);
  p.trigger.policy.kind = TriggerPolicy::kConfirmed;
  const ValidationResult r = Filtered::validate(p);
  CHECK_FALSE(r.ok);
  CHECK(std::string(r.field) == "trigger.policy.kind");
  // The gate with every rule takes it; a time-triggered controller does not read it.
  CHECK(StaticController<S, ControllerKind::kEdlismc>::validate(p).ok);
  CHECK(StaticController<S, ControllerKind::kDlismc, kTriggerRules<>>::validate(p).ok);
  // The rest of validate(params) still applies.
  p.trigger.policy.kind = TriggerPolicy::kFiltered;
  p.period = S(-1);
  CHECK_FALSE(Filtered::validate(p).ok);
}
