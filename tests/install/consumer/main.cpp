// Consumer of the installed uuvtrack package: computes Model::accelerations() for the case worked
// by hand in tests/dynamics/test_model_hand.cpp and returns non-zero if a number is off.
#include <cmath>
#include <cstdio>

#include <uuvtrack/uuvtrack.hpp>

namespace {

template <class S>
int check(const char* scalar_name, double tolerance) {
  const uuvtrack::VehicleParams<S> params;  // Table 1 of Ju et al. 2025
  if (!uuvtrack::validate(params)) {
    std::printf("%s: default parameters rejected\n", scalar_name);
    return 1;
  }
  const uuvtrack::Model<S> model(params);
  uuvtrack::Vector6<S> eta, nu, tau, tau_d;
  eta << S(0), S(0), S(0), S(0.2), S(0), S(0);
  nu << S(0.5), S(0), S(0), S(0), S(0.1), S(0);
  tau << S(100), S(0), S(0), S(7), S(0), S(0);
  tau_d << S(0), S(0), S(0), S(0), S(0), S(2.315);
  const uuvtrack::Vector6<S> nu_dot = model.accelerations(eta, nu, tau, tau_d);

  const double expected[6] = {0.41031152287203243, -0.02525666872463453, 0.1005,
                              -0.5051333744926906, -6.1262304574406485,  0.5};
  int failures = 0;
  for (int i = 0; i < 6; ++i) {
    const double got = static_cast<double>(nu_dot(i));
    const double err = std::fabs(got - expected[i]) / std::fmax(1.0, std::fabs(expected[i]));
    if (!(err <= tolerance)) {
      std::printf("%s: nu_dot[%d] = %.17g, expected %.17g (error %.3g)\n", scalar_name, i, got,
                  expected[i], err);
      ++failures;
    }
  }
  std::printf("%s: nu_dot = [%.9g %.9g %.9g %.9g %.9g %.9g] %s\n", scalar_name,
              static_cast<double>(nu_dot(0)), static_cast<double>(nu_dot(1)),
              static_cast<double>(nu_dot(2)), static_cast<double>(nu_dot(3)),
              static_cast<double>(nu_dot(4)), static_cast<double>(nu_dot(5)),
              failures == 0 ? "ok" : "WRONG");
  return failures;
}

}  // namespace

int main() {
  const int failures = check<double>("double", 1e-12) + check<float>("float", 1e-5);
  return failures == 0 ? 0 : 1;
}
