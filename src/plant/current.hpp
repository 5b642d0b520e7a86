#pragma once
/// \file
/// Ocean current in NED for the plant (Fossen 2011, sec. 8.3): horizontal speed V_c towards
/// the direction beta_c (from north, clockwise, the way the water flows), and a vertical
/// component w_c (down positive). Constant, or slowly varying: V_c and beta_c each a
/// first-order Gauss-Markov process about the given value,
///     dx/dt = -(x - x_0) / T_x + sigma_x w(t),      w white, unit intensity,
/// drawn on the control-period grid by its exact discretisation (x_k+1 - x_0 = a (x_k - x_0)
/// + sigma sqrt(T_x (1 - a^2) / 2) n_k, a = exp(-T / T_x), n_k ~ N(0, 1), seeded), V_c
/// kept >= 0, and linear in t between grid points (continuous, as the integrator needs).
/// The controllers are not told the current. Host-only.
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "uuvtrack/core/describe.hpp"
#include "uuvtrack/core/types.hpp"

namespace uuvtrack::sim {

enum class CurrentKind { kNone, kConstant, kGaussMarkov };
inline constexpr EnumTable<CurrentKind, 3> kCurrentKindNames = {{
    {CurrentKind::kNone, "none", paramDoc("still water")},
    {CurrentKind::kConstant, "constant", paramDoc("constant speed, direction and vertical part")},
    {CurrentKind::kGaussMarkov, "gauss_markov",
     paramDoc("speed and direction first-order Gauss-Markov (Fossen 2011 sec. 8.3), seeded")},
}};

/// The `current:` section.
struct Current {
  using Scalar = double;
  CurrentKind type = CurrentKind::kNone;
  double speed = 0;                      ///< V_c [m/s] (the mean for gauss_markov)
  double direction = 0;                  ///< beta_c [rad], towards, from north clockwise
  double vertical = 0;                   ///< w_c [m/s], down positive
  double speed_time_constant = 300;      ///< T_V [s] (gauss_markov)
  double speed_sigma = 0.002;            ///< sigma_V [m/s / sqrt(s)] (gauss_markov)
  double direction_time_constant = 300;  ///< T_beta [s] (gauss_markov)
  double direction_sigma = 0.005;        ///< sigma_beta [rad / sqrt(s)] (gauss_markov)
  long seed = 1;                         ///< gauss_markov draws

  template <class Self, class V>
  static void describe(Self& c, V& v) {
    v.choice(UUVTRACK_NVP(c, type), kCurrentKindNames, "the current's model");
    v.number(UUVTRACK_NVP(c, speed),
             nonNegative("m/s", "horizontal speed V_c (gauss_markov: mean)", 10.0));
    v.number(UUVTRACK_NVP(c, direction),
             magnitude("rad", "direction the water flows towards, from north clockwise", 100.0));
    v.number(UUVTRACK_NVP(c, vertical),
             magnitude("m/s", "vertical component, down positive", 10.0));
    v.number(UUVTRACK_NVP(c, speed_time_constant),
             positive("s", "gauss_markov: correlation time of the speed", 1e7));
    v.number(UUVTRACK_NVP(c, speed_sigma),
             nonNegative("m/s/sqrt(s)", "gauss_markov: intensity of the speed's noise", 10.0));
    v.number(UUVTRACK_NVP(c, direction_time_constant),
             positive("s", "gauss_markov: correlation time of the direction", 1e7));
    v.number(UUVTRACK_NVP(c, direction_sigma),
             nonNegative("rad/sqrt(s)", "gauss_markov: intensity of the direction's noise", 10.0));
    v.integer(UUVTRACK_NVP(c, seed),
              nonNegative("-", "gauss_markov: seed of the draws", 4294967295.0));
  }
};

/// The current of one run, drawn once for the whole run.
class CurrentField {
 public:
  using Vec3 = Vector3<double>;

  CurrentField() = default;
  /// grid_step: the control period [s]; duration [s].
  CurrentField(const Current& c, double grid_step, double duration)
      : active_(c.type != CurrentKind::kNone), vertical_(c.vertical), step_(grid_step) {
    const auto n = static_cast<std::size_t>(std::ceil(duration / grid_step)) + 2;
    speed_.assign(n, c.speed);
    direction_.assign(n, c.direction);
    if (c.type != CurrentKind::kGaussMarkov) return;
    std::mt19937_64 gen(static_cast<std::uint64_t>(c.seed));
    std::normal_distribution<double> normal(0.0, 1.0);
    auto draw = [&](std::vector<double>& x, double mean, double tc, double sigma, bool positive) {
      const double a = std::exp(-grid_step / tc);
      const double s = sigma * std::sqrt(tc * (1 - a * a) / 2);
      for (std::size_t k = 1; k < x.size(); ++k) {
        x[k] = mean + a * (x[k - 1] - mean) + s * normal(gen);
        if (positive && x[k] < 0) x[k] = 0;
      }
    };
    draw(speed_, c.speed, c.speed_time_constant, c.speed_sigma, true);
    draw(direction_, c.direction, c.direction_time_constant, c.direction_sigma, false);
  }

  bool active() const { return active_; }

  /// v_c(t) in NED [m/s] and its time derivative (of the linear interpolation).
  void velocity(double t, Vec3& v, Vec3& v_dot) const {
    double s = t / step_;
    if (s < 0) s = 0;
    auto k = static_cast<std::size_t>(s);
    if (k + 1 >= speed_.size()) k = speed_.size() - 2;
    const double f = s - static_cast<double>(k);
    const double V = speed_[k] + f * (speed_[k + 1] - speed_[k]);
    const double b = direction_[k] + f * (direction_[k + 1] - direction_[k]);
    const double dV = (speed_[k + 1] - speed_[k]) / step_;
    const double db = (direction_[k + 1] - direction_[k]) / step_;
    const double cb = std::cos(b), sb = std::sin(b);
    v = Vec3(V * cb, V * sb, vertical_);
    v_dot = Vec3(dV * cb - V * sb * db, dV * sb + V * cb * db, 0.0);
  }

 private:
  bool active_ = false;
  double vertical_ = 0;
  double step_ = 1;
  std::vector<double> speed_, direction_;
};

}  // namespace uuvtrack::sim
