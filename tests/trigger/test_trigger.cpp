// Event-trigger gate, eq. (39)-(41): edge of the threshold, hold, counts, intervals.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <string>

#include "uuvtrack/control/controller_presets.hpp"
#include "uuvtrack/control/controller_validation.hpp"
#include "uuvtrack/trigger/event_trigger_gate.hpp"

using uuvtrack::EventTriggerGate;

namespace {
template <class S, int N>
Eigen::Matrix<S, N, 1> constant(double v) {
  return Eigen::Matrix<S, N, 1>::Constant(S(v));
}
}  // namespace

TEMPLATE_TEST_CASE("gate: the first sample transmits every channel", "[trigger]", float, double) {
  using S = TestType;
  EventTriggerGate<S, 3> gate(constant<S, 3>(0.5), constant<S, 3>(100.0));
  Eigen::Matrix<S, 3, 1> tau(S(1), S(-2), S(0));  // far below the 100 dead band
  const auto& held = gate.update(S(0), tau);
  CHECK(held == tau);
  for (std::size_t i = 0; i < 3; ++i) {
    CHECK(gate.status().triggered[i]);
    CHECK(gate.status().count[i] == 1u);
    CHECK(gate.status().first_event_time[i] == S(0));
    CHECK(gate.status().min_interval[i] == S(0));
    CHECK(gate.status().max_interval[i] == S(0));
  }
}

TEMPLATE_TEST_CASE("gate: >= at the threshold's edge transmits, just below holds", "[trigger]",
                   float, double) {
  using S = TestType;
  // sigma = 0.5, xi = 1, held 4: tau = 10 gives |4 - 10| = 6 = 0.5 * 10 + 1 exactly.
  EventTriggerGate<S, 1> gate(constant<S, 1>(0.5), constant<S, 1>(1.0));
  Eigen::Matrix<S, 1, 1> tau;
  tau << S(4);
  gate.update(S(0), tau);
  tau << S(9.99);  // |4 - 9.99| = 5.99 < 5.995
  CHECK(gate.update(S(0.1), tau)(0) == S(4));
  CHECK_FALSE(gate.status().triggered[0]);
  tau << S(10);  // exactly on the edge
  CHECK(gate.update(S(0.2), tau)(0) == S(10));
  CHECK(gate.status().triggered[0]);
  // The relative term uses the new value: from 10, tau = 6 is exactly on the edge
  // (|10 - 6| = 4 = 0.5 * 6 + 1) and tau = 6.01 just inside (3.99 < 4.005).
  tau << S(6.01);
  CHECK(gate.update(S(0.3), tau)(0) == S(10));
  tau << S(6);  // |10 - 6| = 4 = 0.5 * 6 + 1 exactly
  CHECK(gate.update(S(0.4), tau)(0) == S(6));
  CHECK(gate.status().count[0] == 3u);
}

TEMPLATE_TEST_CASE("gate: xi alone is a dead band, sigma = xi = 0 is time-triggered", "[trigger]",
                   float, double) {
  using S = TestType;
  EventTriggerGate<S, 1> band(constant<S, 1>(0.0), constant<S, 1>(2.0));
  Eigen::Matrix<S, 1, 1> tau;
  tau << S(0);
  band.update(S(0), tau);
  tau << S(1.999);
  band.update(S(0.1), tau);
  CHECK_FALSE(band.status().triggered[0]);
  tau << S(-2);
  band.update(S(0.2), tau);
  CHECK(band.status().triggered[0]);
  CHECK(band.held()(0) == S(-2));

  EventTriggerGate<S, 1> every(constant<S, 1>(0.0), constant<S, 1>(0.0));
  tau << S(3);
  for (int k = 0; k < 10; ++k) every.update(S(k) * S(0.1), tau);  // value never changes
  CHECK(every.status().count[0] == 10u);
}

TEMPLATE_TEST_CASE("gate: holds between events, counts and intervals", "[trigger]", float, double) {
  using S = TestType;
  EventTriggerGate<S, 1> gate(constant<S, 1>(0.0), constant<S, 1>(1.0));
  Eigen::Matrix<S, 1, 1> tau;
  // Changes of 5 at samples 0, 3, 4, 9 (t = 0, 0.3, 0.4, 0.9); small drift in between.
  const double values[10] = {0, 0.1, 0.2, 5, 10, 10.5, 10.2, 9.9, 10.3, 15};
  const double expected_held[10] = {0, 0, 0, 5, 10, 10, 10, 10, 10, 15};
  for (int k = 0; k < 10; ++k) {
    tau << S(values[k]);
    const auto& held = gate.update(S(k) * S(0.1), tau);
    CHECK(held(0) == S(expected_held[k]));
  }
  const auto& st = gate.status();
  CHECK(st.count[0] == 4u);
  CHECK(st.first_event_time[0] == S(0));
  CHECK(st.last_event_time[0] == Approx(0.9).margin(1e-6));
  CHECK(st.min_interval[0] == Approx(0.1).margin(1e-6));
  CHECK(st.max_interval[0] == Approx(0.5).margin(1e-6));
}

TEMPLATE_TEST_CASE("gate: minimum inter-event time", "[trigger]", float, double) {
  using S = TestType;
  EventTriggerGate<S, 1> gate(constant<S, 1>(0.0), constant<S, 1>(1.0), S(0.3));
  Eigen::Matrix<S, 1, 1> tau;
  unsigned events = 0;
  for (int k = 0; k < 31; ++k) {  // t = 0 .. 3.0, alternating +-100: every sample wants to fire
    tau << ((k % 2 == 0) ? S(100) : S(-100));
    gate.update(S(k) * S(0.1), tau);
    if (gate.status().triggered[0]) {
      ++events;
      CHECK(k % 3 == 0);  // events exactly at 0, 0.3, 0.6, ...
    }
  }
  CHECK(events == 11u);
  CHECK(gate.status().min_interval[0] == Approx(0.3).margin(1e-5));
  CHECK(gate.status().max_interval[0] == Approx(0.3).margin(1e-5));
}

TEMPLATE_TEST_CASE("gate: per-channel thresholds", "[trigger]", float, double) {
  using S = TestType;
  Eigen::Matrix<S, 3, 1> sigma(S(0), S(0), S(0.5));
  Eigen::Matrix<S, 3, 1> xi(S(1), S(10), S(1));
  EventTriggerGate<S, 3> gate(sigma, xi);
  gate.update(S(0), Eigen::Matrix<S, 3, 1>::Zero());
  // The same step of 5 on every channel: channel 0 (xi 1) fires, channel 1 (xi 10) holds,
  // channel 2 (0.5 * 5 + 1 = 3.5 <= 5) fires.
  const auto& held = gate.update(S(0.1), Eigen::Matrix<S, 3, 1>::Constant(S(5)));
  CHECK(gate.status().triggered[0]);
  CHECK_FALSE(gate.status().triggered[1]);
  CHECK(gate.status().triggered[2]);
  CHECK(held(0) == S(5));
  CHECK(held(1) == S(0));
  CHECK(held(2) == S(5));
  // A step of 8 from 5 on channel 2: 3 < 0.5 * 8 + 1 = 5, holds.
  gate.update(S(0.2), Eigen::Matrix<S, 3, 1>(S(5), S(5), S(8)));
  CHECK_FALSE(gate.status().triggered[2]);
  CHECK(gate.status().count[0] == 2u);
  CHECK(gate.status().count[1] == 1u);
  CHECK(gate.status().count[2] == 2u);
}

TEMPLATE_TEST_CASE("gate: non-finite tau or non-increasing time changes nothing", "[trigger]",
                   float, double) {
  using S = TestType;
  EventTriggerGate<S, 1> gate(constant<S, 1>(0.0), constant<S, 1>(1.0));
  Eigen::Matrix<S, 1, 1> tau;
  tau << S(1);
  gate.update(S(0), tau);
  tau << std::numeric_limits<S>::quiet_NaN();
  CHECK(gate.update(S(0.1), tau)(0) == S(1));
  CHECK_FALSE(gate.status().triggered[0]);
  tau << S(50);
  CHECK(gate.update(S(0), tau)(0) == S(1));  // t not after the previous sample
  CHECK(gate.status().count[0] == 1u);
  CHECK(gate.update(S(0.2), tau)(0) == S(50));
  gate.reset();
  CHECK(gate.held()(0) == S(0));
  CHECK(gate.status().count[0] == 0u);
  tau << S(0.5);
  gate.update(S(0), tau);  // first sample after reset transmits, whatever the threshold
  CHECK(gate.status().triggered[0]);
}

// ------------------------------------------------------------------ trigger policies

namespace {

using uuvtrack::TriggerPolicy;
using uuvtrack::TriggerPolicyParams;

template <class S>
TriggerPolicyParams<S> policyOf(TriggerPolicy kind, double theta = 1, double lambda = 1,
                                double tc = 0.3) {
  TriggerPolicyParams<S> p;
  p.kind = kind;
  p.theta = S(theta);
  p.lambda = S(lambda);
  p.filter_time_constant = S(tc);
  return p;
}

/// A command of 50 with a +-`noise` alternating disturbance, and a step to 80 at k = 60.
template <class S>
S noisyCommand(int k, double noise) {
  const double base = k < 60 ? 50.0 : 80.0;
  return S(base + ((k % 2) != 0 ? noise : -noise));
}

/// Events of a one-channel gate over 100 samples of noisyCommand.
template <class S, uuvtrack::TriggerRuleSet R>
int eventsOn(EventTriggerGate<S, 1, R>& gate, double noise, int* first_after_step = nullptr) {
  Eigen::Matrix<S, 1, 1> tau;
  int events = 0;
  if (first_after_step) *first_after_step = -1;
  for (int k = 0; k < 100; ++k) {
    tau << noisyCommand<S>(k, noise);
    gate.update(S(k) * S(0.1), tau);
    if (gate.status().triggered[0]) {
      ++events;
      if (first_after_step && k >= 60 && *first_after_step < 0) *first_after_step = k;
    }
  }
  return events;
}

}  // namespace

TEMPLATE_TEST_CASE("policies: static fires on noise above xi, filtered and dynamic do not",
                   "[trigger]", float, double) {
  using S = TestType;
  const auto xi = constant<S, 1>(2.0), sigma = constant<S, 1>(0.0);
  EventTriggerGate<S, 1> fixed(sigma, xi, S(0), policyOf<S>(TriggerPolicy::kStatic));
  EventTriggerGate<S, 1> filtered(sigma, xi, S(0), policyOf<S>(TriggerPolicy::kFiltered));
  EventTriggerGate<S, 1> dynamic(sigma, xi, S(0), policyOf<S>(TriggerPolicy::kDynamic, 1.0, 0.2));
  int step_static = 0, step_filtered = 0, step_dynamic = 0;
  // Noise of +-1.5: the sample-to-sample change is 3 > xi, so the static rule fires often.
  const int n_static = eventsOn(fixed, 1.5, &step_static);
  const int n_filtered = eventsOn(filtered, 1.5, &step_filtered);
  const int n_dynamic = eventsOn(dynamic, 1.5, &step_dynamic);
  CHECK(n_static >= 90);
  CHECK(n_filtered <= 12);
  CHECK(n_dynamic <= 15);
  // The step of 30 still gets through promptly.
  CHECK(step_static == 60);
  CHECK(step_filtered >= 60);
  CHECK(step_filtered <= 62);
  CHECK(step_dynamic >= 60);
  CHECK(step_dynamic <= 61);
  // The filtered value that is held tracks the new level to within xi plus the noise left.
  CHECK(std::abs(double(filtered.held()(0)) - 80.0) < 2.0 + 1.5);
}

TEMPLATE_TEST_CASE("policies: dynamic with a large theta is the static rule", "[trigger]", float,
                   double) {
  using S = TestType;
  const auto xi = constant<S, 1>(1.0), sigma = constant<S, 1>(0.1);
  EventTriggerGate<S, 1> fixed(sigma, xi);
  EventTriggerGate<S, 1> dynamic(sigma, xi, S(0), policyOf<S>(TriggerPolicy::kDynamic, 1e6, 1.0));
  Eigen::Matrix<S, 1, 1> tau;
  for (int k = 0; k < 200; ++k) {
    tau << S(10.0 * std::sin(0.13 * k) + 3.0 * std::cos(0.71 * k));
    fixed.update(S(k) * S(0.1), tau);
    dynamic.update(S(k) * S(0.1), tau);
    INFO("sample " << k);
    REQUIRE(fixed.status().triggered[0] == dynamic.status().triggered[0]);
  }
  CHECK(fixed.status().count[0] > 20u);
}

TEMPLATE_TEST_CASE("policies: dynamic variable stays >= 0 and is spent by an excursion",
                   "[trigger]", float, double) {
  using S = TestType;
  EventTriggerGate<S, 1> gate(constant<S, 1>(0.0), constant<S, 1>(1.0), S(0),
                              policyOf<S>(TriggerPolicy::kDynamic, 1.0, 1.0));
  Eigen::Matrix<S, 1, 1> tau;
  tau << S(0);
  for (int k = 0; k < 50; ++k) gate.update(S(k) * S(0.1), tau);  // margin 1 saved for 5 s
  const S saved = gate.dynamicVariable()(0);
  CHECK(double(saved) == Approx(1.0 - std::pow(1.1, -49.0)).epsilon(1e-4));  // implicit Euler
  // An excursion of 1.5 (margin -0.5) once: eta + theta g = 0.99 - 0.5 > 0, no event.
  tau << S(1.5);
  gate.update(S(5.0), tau);
  CHECK_FALSE(gate.status().triggered[0]);
  tau << S(0);
  gate.update(S(5.1), tau);
  // Held the excursion out: a sustained error of 3 (margin -2) fires at once.
  tau << S(3);
  gate.update(S(5.2), tau);
  CHECK(gate.status().triggered[0]);
  for (int k = 0; k < 100; ++k) {
    tau << S(((k * 7) % 11) - 5);
    gate.update(S(5.3) + S(k) * S(0.1), tau);
    REQUIRE(gate.dynamicVariable()(0) >= S(0));
  }
}

TEMPLATE_TEST_CASE("policies: at most one event per sample, minimum dwell kept by every rule",
                   "[trigger]", float, double) {
  using S = TestType;
  for (const TriggerPolicy kind : {TriggerPolicy::kStatic, TriggerPolicy::kDynamic,
                                   TriggerPolicy::kFiltered, TriggerPolicy::kConfirmed}) {
    // Zero thresholds: every rule wants an event at every sample that moves the command.
    EventTriggerGate<S, 2> free_gate(constant<S, 2>(0.0), constant<S, 2>(0.0), S(0),
                                     policyOf<S>(kind, 1.0, 1.0, 0.05));
    EventTriggerGate<S, 2> dwell(constant<S, 2>(0.0), constant<S, 2>(0.0), S(0.35),
                                 policyOf<S>(kind, 1.0, 1.0, 0.05));
    Eigen::Matrix<S, 2, 1> tau;
    const int samples = 300;
    for (int k = 0; k < samples; ++k) {
      tau << S(100.0 * std::sin(1.3 * k)), S(k % 3 == 0 ? 10.0 : -10.0);
      free_gate.update(S(k) * S(0.1), tau);
      dwell.update(S(k) * S(0.1), tau);
    }
    INFO("policy " << static_cast<int>(kind));
    for (std::size_t i = 0; i < 2; ++i) {
      CHECK(free_gate.status().count[i] <= static_cast<unsigned>(samples));
      CHECK(double(free_gate.status().min_interval[i]) >= 0.1 - 1e-5);
      CHECK(double(dwell.status().min_interval[i]) >= 0.4 - 1e-5);  // 0.35 s -> every 4th
      CHECK(dwell.status().count[i] <= static_cast<unsigned>(samples / 4 + 1));
      // The rules that fire whenever the dwell lets them reach the bound; confirmed needs
      // two samples in a row with one sign, which this sequence does not always give.
      if (kind != TriggerPolicy::kConfirmed)
        CHECK(dwell.status().count[i] >= static_cast<unsigned>(samples / 4 - 1));
    }
  }
}

TEMPLATE_TEST_CASE("policies: filtered with time constant 0 is the static rule", "[trigger]", float,
                   double) {
  using S = TestType;
  const auto xi = constant<S, 1>(0.5), sigma = constant<S, 1>(0.05);
  EventTriggerGate<S, 1> fixed(sigma, xi);
  EventTriggerGate<S, 1> filtered(sigma, xi, S(0),
                                  policyOf<S>(TriggerPolicy::kFiltered, 1, 1, 0.0));
  Eigen::Matrix<S, 1, 1> tau;
  for (int k = 0; k < 200; ++k) {
    tau << S(5.0 * std::sin(0.3 * k));
    fixed.update(S(k) * S(0.1), tau);
    filtered.update(S(k) * S(0.1), tau);
    REQUIRE(fixed.status().triggered[0] == filtered.status().triggered[0]);
    REQUIRE(fixed.held()(0) == filtered.held()(0));
  }
}

TEMPLATE_TEST_CASE("policies: event_at_limit sends the saturated candidate the threshold holds",
                   "[trigger]", float, double) {
  using S = TestType;
  using V1 = Eigen::Matrix<S, 1, 1>;
  uuvtrack::TriggerPolicyParams<S> policy = uuvtrack::TriggerPolicyParams<S>::paper();
  policy.event_at_limit = true;  // the static rule with limit events
  // sigma = 0.06, xi = 4, limit 200: held 190, candidate 200 is 10 away, inside the
  // threshold 0.06 * 200 + 4 = 16, so only the limit rule fires.
  EventTriggerGate<S, 1> with(constant<S, 1>(0.06), constant<S, 1>(4.0), S(0), policy, S(200));
  EventTriggerGate<S, 1> without(constant<S, 1>(0.06), constant<S, 1>(4.0), S(0),
                                 uuvtrack::TriggerPolicyParams<S>::paper(), S(200));
  CHECK(with.limit() == S(200));
  CHECK(without.limit() == S(0));  // the flag is off: no limit events
  for (auto* g : {&with, &without}) g->update(S(0), V1(S(190)));
  CHECK(with.update(S(0.1), V1(S(200)))(0) == S(200));
  CHECK(with.status().triggered[0]);
  CHECK(without.update(S(0.1), V1(S(200)))(0) == S(190));
  CHECK_FALSE(without.status().triggered[0]);
  // Held at the limit: no further event while the candidate stays there.
  CHECK(with.update(S(0.2), V1(S(200)))(0) == S(200));
  CHECK_FALSE(with.status().triggered[0]);
  // Just inside the limit the ordinary rule decides again (|200 - 199.9| < 16: hold).
  CHECK(with.update(S(0.3), V1(S(199.9)))(0) == S(200));
  CHECK_FALSE(with.status().triggered[0]);
  // The negative limit, and the minimum dwell still applies to limit events.
  uuvtrack::TriggerPolicyParams<S> dwell = policy;
  EventTriggerGate<S, 1> spaced(constant<S, 1>(0.06), constant<S, 1>(4.0), S(0.25), dwell, S(200));
  spaced.update(S(0), V1(S(-190)));
  CHECK(spaced.update(S(0.1), V1(S(-200)))(0) == S(-190));  // 0.1 s < 0.25 s: held
  CHECK(spaced.update(S(0.3), V1(S(-200)))(0) == S(-200));
  CHECK(spaced.status().count[0] == 2u);
}

TEMPLATE_TEST_CASE("policies: event_at_limit with the dynamic and filtered rules", "[trigger]",
                   float, double) {
  using S = TestType;
  using V1 = Eigen::Matrix<S, 1, 1>;
  for (auto kind : {uuvtrack::TriggerPolicy::kDynamic, uuvtrack::TriggerPolicy::kFiltered}) {
    uuvtrack::TriggerPolicyParams<S> policy;
    policy.kind = kind;
    policy.event_at_limit = true;
    policy.filter_time_constant = S(1);
    EventTriggerGate<S, 1> gate(constant<S, 1>(0.06), constant<S, 1>(4.0), S(0), policy, S(50));
    gate.update(S(0), V1(S(45)));
    // The filtered value moves only a little towards 50; the limit event sends 50 itself.
    CHECK(gate.update(S(0.1), V1(S(50)))(0) == S(50));
    CHECK(gate.status().triggered[0]);
    CHECK(gate.status().count[0] == 2u);
  }
}

TEMPLATE_TEST_CASE("policies: confirmed fires at the n-th sample in a row with one sign",
                   "[trigger]", float, double) {
  using S = TestType;
  using V1 = Eigen::Matrix<S, 1, 1>;
  auto confirmed = [](double n) {
    TriggerPolicyParams<S> p = policyOf<S>(TriggerPolicy::kConfirmed);
    p.confirm_samples = S(n);
    return p;
  };
  // xi = 2, sigma = 0, held 50.
  EventTriggerGate<S, 1> gate(constant<S, 1>(0.0), constant<S, 1>(2.0), S(0), confirmed(2));
  gate.update(S(0), V1(S(50)));
  // One sample beyond the threshold: no event; the next one inside restarts the count.
  gate.update(S(0.1), V1(S(53)));
  CHECK_FALSE(gate.status().triggered[0]);
  gate.update(S(0.2), V1(S(51)));
  CHECK_FALSE(gate.status().triggered[0]);
  // Beyond it on both sides in turn (noise): never confirmed.
  gate.update(S(0.3), V1(S(53)));
  gate.update(S(0.4), V1(S(47)));
  gate.update(S(0.5), V1(S(53)));
  CHECK_FALSE(gate.status().triggered[0]);
  CHECK(gate.held()(0) == S(50));
  // The second sample in a row on the same side: an event that sends the latest value.
  CHECK(gate.update(S(0.6), V1(S(54)))(0) == S(54));
  CHECK(gate.status().triggered[0]);
  CHECK(gate.status().count[0] == 2u);
  // After an event the count starts again from zero.
  gate.update(S(0.7), V1(S(60)));
  CHECK_FALSE(gate.status().triggered[0]);
  CHECK(gate.update(S(0.8), V1(S(60)))(0) == S(60));
  // A fraction rounds up: 2.5 needs three samples.
  EventTriggerGate<S, 1> three(constant<S, 1>(0.0), constant<S, 1>(2.0), S(0), confirmed(2.5));
  three.update(S(0), V1(S(0)));
  three.update(S(0.1), V1(S(-5)));
  three.update(S(0.2), V1(S(-5)));
  CHECK(three.status().count[0] == 1u);
  three.update(S(0.3), V1(S(-5)));
  CHECK(three.status().count[0] == 2u);
  CHECK(three.held()(0) == S(-5));
}

TEMPLATE_TEST_CASE("policies: confirmed with one sample is the static rule, it rejects noise",
                   "[trigger]", float, double) {
  using S = TestType;
  const auto xi = constant<S, 1>(0.5), sigma = constant<S, 1>(0.05);
  TriggerPolicyParams<S> one = policyOf<S>(TriggerPolicy::kConfirmed);
  one.confirm_samples = S(1);
  EventTriggerGate<S, 1> fixed(sigma, xi);
  EventTriggerGate<S, 1> confirmed(sigma, xi, S(0), one);
  Eigen::Matrix<S, 1, 1> tau;
  for (int k = 0; k < 200; ++k) {
    tau << S(5.0 * std::sin(0.3 * k));
    fixed.update(S(k) * S(0.1), tau);
    confirmed.update(S(k) * S(0.1), tau);
    REQUIRE(fixed.status().triggered[0] == confirmed.status().triggered[0]);
    REQUIRE(fixed.held()(0) == confirmed.held()(0));
  }
  // The +-1.5 alternating noise of the other policy tests with xi = 2: static fires at
  // nearly every sample, confirmed only at the step (and once more as the noise settles).
  EventTriggerGate<S, 1> noisy(constant<S, 1>(0.0), constant<S, 1>(2.0), S(0),
                               policyOf<S>(TriggerPolicy::kConfirmed));
  int step = 0;
  const int n = eventsOn(noisy, 1.5, &step);
  CHECK(n >= 2);
  CHECK(n <= 3);
  // Confirmed at the first or second sample after the step to 80 (the first when the
  // sample before it already lay beyond the threshold on the same side).
  CHECK(step >= 60);
  CHECK(step <= 61);
  CHECK(std::abs(double(noisy.held()(0)) - 80.0) <= 1.5);
}

TEMPLATE_TEST_CASE("policies: max_hold refreshes a steady command at H", "[trigger]", float,
                   double) {
  using S = TestType;
  using V1 = Eigen::Matrix<S, 1, 1>;
  for (const TriggerPolicy kind : {TriggerPolicy::kStatic, TriggerPolicy::kDynamic,
                                   TriggerPolicy::kFiltered, TriggerPolicy::kConfirmed}) {
    TriggerPolicyParams<S> p = policyOf<S>(kind);
    p.max_hold = S(0.5);
    EventTriggerGate<S, 1> gate(constant<S, 1>(0.0), constant<S, 1>(2.0), S(0), p);
    TriggerPolicyParams<S> off = p;
    off.max_hold = S(0);
    EventTriggerGate<S, 1> plain(constant<S, 1>(0.0), constant<S, 1>(2.0), S(0), off);
    // A steady command of 10 for 3 s at T = 0.1: the rule alone sends it once; the refresh
    // every 0.5 s (samples 5, 10, ..., 30), 7 events with the first.
    for (int k = 0; k <= 30; ++k) {
      gate.update(S(k) * S(0.1), V1(S(10)));
      plain.update(S(k) * S(0.1), V1(S(10)));
      REQUIRE(gate.status().triggered[0] == (k % 5 == 0));
    }
    CHECK(gate.status().count[0] == 7u);
    CHECK(plain.status().count[0] == 1u);
    CHECK(gate.status().max_interval[0] == Approx(0.5).epsilon(1e-4));
    // A change within the dead band is refreshed at the next refresh, and the refresh sends
    // the compared value (the filter's, for the filtered rule).
    for (int k = 31; k <= 35; ++k) gate.update(S(k) * S(0.1), V1(S(11)));
    CHECK(gate.status().triggered[0]);
    if (kind == TriggerPolicy::kFiltered)
      CHECK(gate.held()(0) < S(11));
    else
      CHECK(gate.held()(0) == S(11));
  }
}

TEMPLATE_TEST_CASE("policies: max_hold below min_interval is refused", "[trigger]", float, double) {
  using S = TestType;
  uuvtrack::ControllerParams<S> p =
      uuvtrack::defaultControllerParams<S>(uuvtrack::ControllerKind::kEdlismc);
  p.trigger.min_interval = S(0.5);
  p.trigger.policy.max_hold = S(0.3);
  const uuvtrack::ValidationResult r = uuvtrack::validate(p);
  CHECK_FALSE(r.ok);
  CHECK(std::string(r.field) == "trigger.policy.max_hold");
  p.trigger.policy.max_hold = S(0.5);
  CHECK(uuvtrack::validate(p).ok);
  p.trigger.policy.max_hold = S(0);
  CHECK(uuvtrack::validate(p).ok);
  p.trigger.policy.max_hold = S(-1);
  CHECK(std::string(uuvtrack::validate(p).field) == "trigger.policy.max_hold");
}

TEMPLATE_TEST_CASE("rule sets: a gate compiled with one rule applies it as the full gate does",
                   "[trigger]", float, double) {
  // kTriggerRules<kFiltered> carries the filtered and the static rule. On the same noisy
  // command it fires where the gate with every rule fires, sample by sample, for both; a
  // policy it does not carry (dynamic) is applied as the static rule.
  using S = TestType;
  using uuvtrack::kTriggerRules;
  using Filtered = EventTriggerGate<S, 1, kTriggerRules<TriggerPolicy::kFiltered>>;
  STATIC_REQUIRE(Filtered::carries(TriggerPolicy::kFiltered));
  STATIC_REQUIRE(Filtered::carries(TriggerPolicy::kStatic));
  STATIC_REQUIRE_FALSE(Filtered::carries(TriggerPolicy::kDynamic));
  STATIC_REQUIRE_FALSE(Filtered::carries(TriggerPolicy::kConfirmed));
  STATIC_REQUIRE(EventTriggerGate<S, 1>::carries(TriggerPolicy::kConfirmed));
  const auto sigma = constant<S, 1>(0.02);
  const auto xi = constant<S, 1>(1.0);
  for (const TriggerPolicy kind : {TriggerPolicy::kFiltered, TriggerPolicy::kStatic}) {
    Filtered one(sigma, xi, S(0), policyOf<S>(kind));
    EventTriggerGate<S, 1> all(sigma, xi, S(0), policyOf<S>(kind));
    for (int k = 0; k < 100; ++k) {
      const Eigen::Matrix<S, 1, 1> tau = constant<S, 1>(double(noisyCommand<S>(k, 1.5)));
      const S t = S(0.1) * S(k);
      CHECK(one.update(t, tau)(0) == all.update(t, tau)(0));
      CHECK(one.status().triggered[0] == all.status().triggered[0]);
    }
    CHECK(one.status().count[0] == all.status().count[0]);
  }
  Filtered dynamic(sigma, xi, S(0), policyOf<S>(TriggerPolicy::kDynamic, 1.0, 0.2));
  EventTriggerGate<S, 1> fixed(sigma, xi, S(0), policyOf<S>(TriggerPolicy::kStatic));
  CHECK(eventsOn(dynamic, 1.5) == eventsOn(fixed, 1.5));
}
