// No heap in update(): Eigen's runtime check plus a counting global operator new.
#define EIGEN_RUNTIME_NO_MALLOC
#include <catch2/catch.hpp>

#include <atomic>
#include <cstdlib>
#include <new>

#include "uuvtrack/control/controller.hpp"

namespace {
std::atomic<long> g_allocations{0};
}

void* operator new(std::size_t n) {
  ++g_allocations;
  void* p = std::malloc(n == 0 ? 1 : n);
  if (p == nullptr) std::abort();
  return p;
}
void* operator new[](std::size_t n) {
  ++g_allocations;
  void* p = std::malloc(n == 0 ? 1 : n);
  if (p == nullptr) std::abort();
  return p;
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

using namespace uuvtrack;

TEMPLATE_TEST_CASE("no heap allocation in any update()", "[control][trigger]", float, double) {
  using S = TestType;
  for (int kind = 0; kind < 4; ++kind) {
    ControllerParams<S> p = defaultControllerParams<S>(static_cast<ControllerKind>(kind));
    p.ismc.anti_windup = AntiWindup::kConditional;  // every branch
    p.ismc.nu_d_dot = (kind % 2 == 0) ? NuDotDesiredSource::kAnalytic
                                      : NuDotDesiredSource::kBackwardDifference;
    Controller<S> c(p);
    DualLoopIsmc<S> ismc(p);
    Pid<S> pid(p);
    DualLoopPid<S> dlpid(p);
    EventTriggerGate<S, 6> gate(p.trigger.sigma, p.trigger.xi, S(0.2));
    Vector6<S> eta = Vector6<S>::Zero(), nu = Vector6<S>::Zero();
    Reference<S> ref;
    const long before = g_allocations.load();
    Eigen::internal::set_is_malloc_allowed(false);
    for (int k = 0; k < 50; ++k) {
      const S t = S(k) * p.period;
      eta(0) = S(3) - S(0.05) * S(k);
      eta(5) = S(0.01) * S(k);
      nu(0) = S(0.02) * S(k);
      ref.eta_d(2) = S(0.1) * t;
      if (k == 20) eta(1) = std::numeric_limits<S>::quiet_NaN();  // rejection path too
      if (k == 21) eta(1) = S(0);
      c.update(t, eta, nu, ref);
      ismc.update(t, eta, nu, ref);
      pid.update(t, eta, nu, ref);
      dlpid.update(t, eta, nu, ref);
      gate.update(t, c.status().tau_computed);
    }
    Eigen::internal::set_is_malloc_allowed(true);
    const long after = g_allocations.load();
    CHECK(after - before == 0);
    CHECK(c.status().rejected_samples == 1u);
  }
  // The counter works: an allocation outside the guarded region is seen.
  const long before = g_allocations.load();
  int* leak_check = new int(3);
  CHECK(g_allocations.load() - before == 1);
  delete leak_check;
}
