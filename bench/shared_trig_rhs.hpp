#pragma once
/// \file
/// Prototype of a cheaper plant right-hand side, to measure what the fix proposed in
/// docs/performance.md would give (it belongs in include/ and src/plant.*, which this
/// benchmark does not own):
///  - the sines and cosines of phi, theta, psi computed once per evaluation (3 sin/cos
///    pairs) and shared by R_nb, T_nb and g(eta), instead of 13 separate calls;
///  - the disturbance amplitude_i sin(omega_i t + phase_i) advanced from the start of the
///    control period by the angle-addition formula with a table of the fixed-step offsets,
///    instead of 6 sin calls per evaluation;
///  - M^-1 formed once (M is constant), so nu_dot is one 6x6 product instead of two
///    triangular solves, whose chain of dependent divisions sets the latency of the RHS.
/// Same equations as CvodePlant::evalRhs (checked in the benchmark set-up).
#include <cmath>
#include <vector>

#include "plant.hpp"
#include "scenario.hpp"
#include <Eigen/LU>

#include "uuvtrack/dynamics/model.hpp"

namespace uuvtrack::bench {

class SharedTrigRhs {
 public:
  /// substeps: fixed RK4 steps per control period T (stage offsets j h/2, j = 0..2n).
  SharedTrigRhs(const sim::Scenario& sc, int substeps)
      : model_(sc.plant),
        Minv_(model_.M().inverse()),
        dist_(sc.disturbance),
        cos_theta_min_(sc.cos_theta_min) {
    const double half = 0.5 * sc.control_period / substeps;
    for (int j = 0; j <= 2 * substeps; ++j) {
      Vector6<double> c, s;
      for (int i = 0; i < 6; ++i) {
        c(i) = std::cos(dist_.omega(i) * j * half);
        s(i) = std::sin(dist_.omega(i) * j * half);
      }
      cos_off_.push_back(c);
      sin_off_.push_back(s);
    }
  }

  /// sin and cos of omega t0 + phase at the start of a period (12 trig calls per period).
  void beginPeriod(double t0) {
    for (int i = 0; i < 6; ++i) {
      const double a = dist_.omega(i) * t0 + dist_.phase(i);
      s0_(i) = std::sin(a);
      c0_(i) = std::cos(a);
    }
  }

  /// x_dot at t0 + j h/2 for thrust tau (already clipped).
  sim::Vec12 operator()(int j, const sim::Vec12& x, const Vector6<double>& tau) const {
    const auto& co = cos_off_[static_cast<std::size_t>(j)];
    const auto& so = sin_off_[static_cast<std::size_t>(j)];
    const Vector6<double> tau_d =
        dist_.amplitude.cwiseProduct(s0_.cwiseProduct(co) + c0_.cwiseProduct(so));
    const double sphi = std::sin(x(3)), cphi = std::cos(x(3));
    double cth = std::cos(x(4));
    const double sth = std::sin(x(4));
    const double spsi = std::sin(x(5)), cpsi = std::cos(x(5));
    const double cth_g = cth;  // restoring uses the true cos(theta)
    if (!(std::abs(cth) >= cos_theta_min_)) cth = (cth < 0) ? -cos_theta_min_ : cos_theta_min_;
    const double u = x(6), v = x(7), w = x(8), p = x(9), q = x(10), r = x(11);
    sim::Vec12 xd;
    // R_nb [u v w]^T (Fossen's Rzyx) and T_nb [p q r]^T (Tzyx).
    xd(0) = cpsi * cth_g * u + (-spsi * cphi + cpsi * sth * sphi) * v + (spsi * sphi + cpsi * cphi * sth) * w;
    xd(1) = spsi * cth_g * u + (cpsi * cphi + sphi * sth * spsi) * v + (-cpsi * sphi + sth * spsi * cphi) * w;
    xd(2) = -sth * u + cth_g * sphi * v + cth_g * cphi * w;
    const double tth = sth / cth;
    xd(3) = p + sphi * tth * q + cphi * tth * r;
    xd(4) = cphi * q - sphi * r;
    xd(5) = (sphi * q + cphi * r) / cth;
    const VehicleParams<double>& P = model_.params();
    Vector6<double> g = Vector6<double>::Zero();
    const double wz = P.zG * P.m0 * P.g;
    g(3) = wz * cth_g * sphi;
    g(4) = wz * sth;
    const Vector6<double> nu = x.tail<6>();
    xd.tail<6>() =
        Minv_ * (model_.actuation(tau) + tau_d - model_.coriolis(nu) - model_.damping(nu) - g);
    return xd;
  }

 private:
  Model<double> model_;
  Matrix6<double> Minv_;
  sim::Disturbance dist_;
  double cos_theta_min_;
  std::vector<Vector6<double>> cos_off_, sin_off_;
  Vector6<double> s0_ = Vector6<double>::Zero(), c0_ = Vector6<double>::Zero();
};

/// RK4 over [t0, t0 + n h] with the shared-trigonometry right-hand side.
inline void rk4AdvanceShared(SharedTrigRhs& f, double t0, int n, double h,
                             const Vector6<double>& tau, sim::Vec12& x, long& rhs_evals) {
  f.beginPeriod(t0);
  for (int i = 0; i < n; ++i) {
    const int j = 2 * i;
    const sim::Vec12 k1 = f(j, x, tau);
    const sim::Vec12 k2 = f(j + 1, x + (0.5 * h) * k1, tau);
    const sim::Vec12 k3 = f(j + 1, x + (0.5 * h) * k2, tau);
    const sim::Vec12 k4 = f(j + 2, x + h * k3, tau);
    x += (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  }
  rhs_evals += 4L * n;
}

}  // namespace uuvtrack::bench
