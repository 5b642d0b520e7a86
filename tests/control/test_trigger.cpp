// Event-trigger gate, eq. (39)-(41): edge of the threshold, hold, counts, intervals.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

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

TEMPLATE_TEST_CASE("gate: xi alone is a dead band; sigma = xi = 0 is time-triggered", "[trigger]",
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
