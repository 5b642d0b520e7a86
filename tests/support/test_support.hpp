#pragma once
// Helpers shared by the model tests: per-scalar tolerances, seeded random states, comparisons.
#include <algorithm>
#include <cmath>
#include <random>
#include <type_traits>

#include <Eigen/Core>

#include "uuvtrack/core/types.hpp"

namespace uuvtrack_test {

/// Tolerance used against exact or reference values: 1e-12 for double, 1e-5 for float.
/// Returned as double so comparisons with scaledError() need no float-to-double promotion.
template <class S>
constexpr double tol() {
  return std::is_same<S, float>::value ? 1e-5 : 1e-12;
}

/// max_ij |a_ij - b_ij| / max(1, |b_ij|): absolute error for entries of order one or less,
/// relative error for large ones.
template <class DA, class DB>
double scaledError(const Eigen::MatrixBase<DA>& a, const Eigen::MatrixBase<DB>& b) {
  double worst = 0.0;
  for (Eigen::Index i = 0; i < a.rows(); ++i) {
    for (Eigen::Index j = 0; j < a.cols(); ++j) {
      const double ref = static_cast<double>(b(i, j));
      const double err =
          std::abs(static_cast<double>(a(i, j)) - ref) / std::max(1.0, std::abs(ref));
      if (std::isnan(err)) return HUGE_VAL;  // a NaN entry is always a failure
      if (err > worst) worst = err;
    }
  }
  return worst;
}

/// Seeded source of random states. Every test that draws numbers makes its own Rng with a
/// fixed seed, so each run sees the same values.
class Rng {
 public:
  explicit Rng(unsigned seed) : gen_(seed) {}

  double uniform(double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(gen_);
  }

  template <class S>
  uuvtrack::Vector6<S> vector6(double lo, double hi) {
    uuvtrack::Vector6<S> x;
    for (int i = 0; i < 6; ++i) x(i) = static_cast<S>(uniform(lo, hi));
    return x;
  }

  /// Pose with position in [-50, 50] m, roll and yaw in [-pi, pi], pitch in
  /// [-max_pitch, max_pitch].
  template <class S>
  uuvtrack::Vector6<S> eta(double max_pitch) {
    const double pi = 3.14159265358979323846;
    uuvtrack::Vector6<S> e;
    for (int i = 0; i < 3; ++i) e(i) = static_cast<S>(uniform(-50.0, 50.0));
    e(3) = static_cast<S>(uniform(-pi, pi));
    e(4) = static_cast<S>(uniform(-max_pitch, max_pitch));
    e(5) = static_cast<S>(uniform(-pi, pi));
    return e;
  }

 private:
  std::mt19937 gen_;
};

}  // namespace uuvtrack_test
