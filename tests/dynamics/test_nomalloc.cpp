// No heap on the model path: Model construction, accelerations() and its
// parts, J, Jinv, Tzyx, etaDot are run with Eigen's run-time malloc check switched off and
// with every global operator new counted.
//
// Two detectors, because each sees a different allocator:
//  - Eigen's own heap (dynamic-size matrices, aligned_malloc -> std::malloc) is checked by
//    EIGEN_RUNTIME_NO_MALLOC + set_is_malloc_allowed(false). Eigen reports a forbidden
//    allocation through eigen_assert, which is compiled out in Release (NDEBUG); this TU
//    therefore defines eigen_assert itself, so that a failed Eigen assertion is counted
//    rather than ignored (or aborting the run).
//  - operator new / new[] (std::vector, std::function, new, ...) are counted by the
//    replacement below.
// Checked once by hand: an Eigen::VectorXd created inside the guarded region made
// eigen_assert_failures go to 1 and this test fail (not left in, by design).
//
// EIGEN_RUNTIME_NO_MALLOC and eigen_assert must be defined before any Eigen header; this file is
// its own test executable, so no other TU sees Eigen with different settings.
#define EIGEN_RUNTIME_NO_MALLOC
#include <atomic>
#include <cstddef>
#include <cstdlib>
#include <new>

namespace nomalloc_test {
// Counted, not thrown: an assertion failing inside Eigen must not abort the test run.
inline std::atomic<long> eigen_assert_failures{0};
inline std::atomic<long> new_calls{0};
}  // namespace nomalloc_test

#define eigen_assert(x)                                                \
  do {                                                                 \
    if (!static_cast<bool>(x)) ++nomalloc_test::eigen_assert_failures; \
  } while (false)

#include <catch2/catch.hpp>

#include "uuvtrack/allocation/allocator.hpp"
#include "uuvtrack/allocation/thruster_model.hpp"
#include "uuvtrack/dynamics/general_model.hpp"
#include "uuvtrack/dynamics/model.hpp"
#include "uuvtrack/dynamics/presets/bluerov2_heavy.hpp"
#include "uuvtrack/dynamics/presets/paper_table1.hpp"
#include "uuvtrack/kinematics/euler_zyx.hpp"

// ---- counting replacements of the global allocation functions (this executable only) ----
namespace {
void* countedAlloc(std::size_t n) {
  ++nomalloc_test::new_calls;
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
void* countedAlignedAlloc(std::size_t n, std::align_val_t al) {
  ++nomalloc_test::new_calls;
  const std::size_t a = static_cast<std::size_t>(al);
  const std::size_t size = ((n == 0 ? 1 : n) + a - 1) / a * a;  // aligned_alloc: multiple of a
  if (void* p = std::aligned_alloc(a, size)) return p;
  throw std::bad_alloc();
}
}  // namespace

void* operator new(std::size_t n) { return countedAlloc(n); }
void* operator new[](std::size_t n) { return countedAlloc(n); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  ++nomalloc_test::new_calls;
  return std::malloc(n == 0 ? 1 : n);
}
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept {
  ++nomalloc_test::new_calls;
  return std::malloc(n == 0 ? 1 : n);
}
void* operator new(std::size_t n, std::align_val_t al) { return countedAlignedAlloc(n, al); }
void* operator new[](std::size_t n, std::align_val_t al) { return countedAlignedAlloc(n, al); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }

namespace {

// Counts allocations and Eigen assertion failures between construction and stop().
class HeapGuard {
 public:
  HeapGuard()
      : new_before_(nomalloc_test::new_calls.load()),
        eigen_before_(nomalloc_test::eigen_assert_failures.load()) {
    Eigen::internal::set_is_malloc_allowed(false);
  }
  void stop() {
    Eigen::internal::set_is_malloc_allowed(true);
    new_calls_ = nomalloc_test::new_calls.load() - new_before_;
    eigen_failures_ = nomalloc_test::eigen_assert_failures.load() - eigen_before_;
  }
  long newCalls() const { return new_calls_; }
  long eigenFailures() const { return eigen_failures_; }

 private:
  long new_before_, eigen_before_;
  long new_calls_ = -1, eigen_failures_ = -1;
};

// Results leave the guarded region through here, so the optimiser cannot drop the calls.
template <class S>
volatile S sink = S(0);

}  // namespace

TEST_CASE("The allocation counter sees operator new (the detector works)", "[dynamics][nomalloc]") {
  const long before = nomalloc_test::new_calls.load();
  int* volatile p = new int(42);  // volatile pointer: the allocation cannot be elided
  const int value = *p;
  delete p;
  CHECK(value == 42);
  CHECK(nomalloc_test::new_calls.load() - before == 1);
}

TEMPLATE_TEST_CASE("Model, J, Jinv and accelerations() do not touch the heap",
                   "[dynamics][nomalloc]", float, double) {
  using S = TestType;
  using V6 = uuvtrack::Vector6<S>;
  V6 eta, nu, tau, tau_d;
  eta << S(1), S(-2), S(3), S(0.2), S(-0.3), S(1.1);
  nu << S(0.5), S(-0.1), S(0.2), S(0.05), S(0.1), S(-0.2);
  tau << S(100), S(-50), S(20), S(7), S(-3), S(4);
  tau_d << S(1), S(2), S(3), S(0.4), S(0.5), S(0.6);
  uuvtrack::VehicleParams<S> params;

  HeapGuard guard;
  // ---- guarded region: no Catch2 macros in here (they allocate) ----
  S acc = S(0);
  for (const uuvtrack::ReactionTorque rt :
       {uuvtrack::ReactionTorque::kPaperFactor, uuvtrack::ReactionTorque::kMainPropeller,
        uuvtrack::ReactionTorque::kNone}) {
    params.reaction_torque = rt;
    const bool valid = uuvtrack::validate(params).ok;
    const uuvtrack::Model<S> model(params);
    const V6 nu_dot = model.accelerations(eta, nu, tau, tau_d);
    const V6 b = model.bias(eta, nu);
    const V6 tau_back = model.actuationInverse(model.actuation(tau));
    const V6 x = model.solveM(b);
    uuvtrack::Matrix6<S> Jm;
    const uuvtrack::AttitudeStatus st = uuvtrack::J(eta, Jm);
    const uuvtrack::Matrix6<S> Ji = uuvtrack::Jinv(eta);
    uuvtrack::Matrix3<S> T;
    const uuvtrack::AttitudeStatus st2 = uuvtrack::Tzyx(eta(3), eta(4), T);
    V6 eta_dot;
    const uuvtrack::AttitudeStatus st3 = uuvtrack::etaDot(eta, nu, eta_dot);
    acc += nu_dot.sum() + tau_back.sum() + x.sum() + (Jm * Ji).trace() + T.sum() + eta_dot.sum() +
           model.M().sum() + (valid ? S(1) : S(0)) +
           S(static_cast<int>(st) + static_cast<int>(st2) + static_cast<int>(st3));
  }
  // ---- end of guarded region ----
  guard.stop();
  sink<S> = acc;

  CHECK(guard.newCalls() == 0);
  CHECK(guard.eigenFailures() == 0);
  using std::isfinite;
  CHECK(isfinite(acc));
}

TEMPLATE_TEST_CASE(
    "GeneralModel construction, validate() and accelerations() do not touch the heap",
    "[dynamics][general][nomalloc]", float, double) {
  using S = TestType;
  using V6 = uuvtrack::Vector6<S>;
  V6 eta, nu, tau, tau_d;
  eta << S(1), S(-2), S(3), S(0.2), S(-0.3), S(1.1);
  nu << S(0.5), S(-0.1), S(0.2), S(0.05), S(0.1), S(-0.2);
  tau << S(100), S(-50), S(20), S(7), S(-3), S(4);
  tau_d << S(1), S(2), S(3), S(0.4), S(0.5), S(0.6);
  uuvtrack::GeneralVehicleParams<S> params = uuvtrack::paperTable1General<S>();
  params.xg = S(0.01);
  params.yb = S(-0.02);
  params.Ixz = S(0.1);
  params.added_mass.row1(0) = S(5);
  params.added_mass.row2(6 - 1) = S(0.5);
  params.added_mass.row6(1) = S(0.5);
  params.linear_damping_coupling.row1(4) = S(0.3);

  HeapGuard guard;
  // ---- guarded region: no Catch2 macros in here (they allocate) ----
  S acc = S(0);
  for (const uuvtrack::CoriolisForm form :
       {uuvtrack::CoriolisForm::kM2c, uuvtrack::CoriolisForm::kRigidBodyForm}) {
    params.coriolis_form = form;
    const bool valid = uuvtrack::validate(params).ok;
    const uuvtrack::GeneralModel<S> model(params);
    const V6 nu_dot = model.accelerations(eta, nu, tau, tau_d);
    const V6 nu_dot2 =
        model.accelerations(uuvtrack::eulerTrig(eta(3), eta(4), eta(5)), nu, tau, tau_d);
    const uuvtrack::Matrix6<S> C = model.coriolisMatrix(nu);
    const uuvtrack::Matrix6<S> D = model.dampingMatrix(nu);
    acc += nu_dot.sum() + nu_dot2.sum() + C.sum() + D.sum() + model.Minv().sum() +
           (valid && model.ok() ? S(1) : S(0));
  }
  // ---- end of guarded region ----
  guard.stop();
  sink<S> = acc;

  CHECK(guard.newCalls() == 0);
  CHECK(guard.eigenFailures() == 0);
  using std::isfinite;
  CHECK(isfinite(acc));
}

TEMPLATE_TEST_CASE("Allocator (all methods, saturated) and ThrusterModel do not touch the heap",
                   "[allocation][nomalloc]", float, double) {
  using S = TestType;
  using V6 = uuvtrack::Vector6<S>;
  using V8 = Eigen::Matrix<S, 8, 1>;
  V6 tau_small, tau_big;
  tau_small << S(5), S(-3), S(2), S(0.4), S(-0.3), S(0.5);
  tau_big << S(300), S(-250), S(200), S(40), S(-30), S(50);  // saturates every method
  const auto t200 = uuvtrack::t200At16V<S>();

  HeapGuard guard;
  // ---- guarded region: no Catch2 macros in here (they allocate) ----
  S acc = S(0);
  const auto config = uuvtrack::bluerov2HeavyThrusters<S>();
  const bool valid = uuvtrack::validate(config).ok && uuvtrack::validate(t200).ok;
  const uuvtrack::Allocator<S, 8> alloc(config.matrix(), V8::Ones(),
                                        V8::Constant(t200.forward_limit),
                                        V8::Constant(t200.reverse_limit));
  for (const uuvtrack::SaturationMethod m :
       {uuvtrack::SaturationMethod::kNone, uuvtrack::SaturationMethod::kScale,
        uuvtrack::SaturationMethod::kRedistribute}) {
    const auto a = alloc.allocate(tau_small, m);
    const auto b = alloc.allocate(tau_big, m);
    acc += a.u.sum() + a.achieved.sum() + b.u.sum() + b.achieved.sum() + b.scale + S(b.rounds) +
           (b.saturated ? S(1) : S(0));
  }
  uuvtrack::ThrusterModel<S, 14> thruster(t200);
  for (int k = 0; k < 10; ++k) acc += thruster.step(S(1500 + 40 * k), S(0.01));
  acc += thruster.derivative(S(1700)) + (valid && alloc.ok() ? S(1) : S(0));
  // ---- end of guarded region ----
  guard.stop();
  sink<S> = acc;

  CHECK(guard.newCalls() == 0);
  CHECK(guard.eigenFailures() == 0);
  using std::isfinite;
  CHECK(isfinite(acc));
}
