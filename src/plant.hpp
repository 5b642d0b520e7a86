#pragma once
/// \file
/// The simulated vehicle: the 12 states (eta, nu) integrated with CVODE between control
/// samples, the thrust held (zero-order hold), the disturbance evaluated continuously.
#include <memory>
#include <string>

#include "scenario.hpp"
#include "uuvtrack/dynamics/model.hpp"

namespace uuvtrack::sim {

using Vec12 = Vector12<double>;

/// Counters summed over every control period (CVodeReInit resets CVODE's own counters).
struct SolverStats {
  long steps = 0;
  long rhs_evals = 0;
  long linear_setups = 0;
  long error_test_fails = 0;
  long nonlinear_iters = 0;
  long nonlinear_conv_fails = 0;
  long jac_evals = 0;          ///< BDF only
  long rhs_evals_jac = 0;      ///< BDF only: f evaluations for the difference-quotient Jacobian
};

/// Outcome of one advance().
struct AdvanceResult {
  bool ok = true;
  int flag = 0;          ///< CVODE return flag (0 when ok)
  std::string message;   ///< what failed, incl. the flag name
};

/// CVODE plant. Owns SUNContext, N_Vector, the CVODE memory and (BDF) the dense matrix and
/// linear solver, or (Adams) the fixed-point nonlinear solver. Not copyable.
class CvodePlant {
 public:
  CvodePlant(const VehicleParams<double>& vehicle, const Disturbance& disturbance,
             const SolverOptions& options, double cos_theta_min);
  ~CvodePlant();
  CvodePlant(const CvodePlant&) = delete;
  CvodePlant& operator=(const CvodePlant&) = delete;

  /// Integrates x = [eta; nu] from t0 to t1 (exactly, CVodeSetStopTime) with the body
  /// thrust tau held. The solver is re-initialised at t0: the input is discontinuous there.
  /// Throws std::runtime_error only for set-up errors; numerical failure is returned.
  AdvanceResult advance(double t0, double t1, const Vector6<double>& tau, Vec12& x);

  /// The state derivative, as integrated (for tests).
  Vec12 derivative(double t, const Vec12& x, const Vector6<double>& tau) const;

  const SolverStats& stats() const { return stats_; }
  const Model<double>& model() const { return model_; }

  /// The CVODE right-hand side on raw arrays of 12: 0 ok, -1 (unrecoverable) when the
  /// state is non-finite or the attitude is at the gimbal-lock guard.
  int evalRhs(double t, const double* y, double* ydot);

  /// CVODE's error handler (installed by the constructor): errors are kept for the failure
  /// message, warnings counted.
  void solverMessage(int error_code, const char* module, const char* function, const char* msg);
  /// CVODE warnings since construction (e.g. "t + h = t").
  long solverWarnings() const { return warnings_; }

 private:
  struct Sundials;  // the owned SUNDIALS objects
  int rhsWith(double t, const double* y, double* ydot, const Vector6<double>& tau,
              bool& gimbal_lock, bool& non_finite) const;

  Model<double> model_;
  Disturbance disturbance_;
  SolverOptions options_;
  double cos_theta_min_;
  double tau_max_;
  Vector6<double> tau_held_ = Vector6<double>::Zero();
  bool gimbal_lock_ = false;    // set by the RHS
  bool non_finite_ = false;     // set by the RHS
  SolverStats stats_;
  std::string last_error_;
  long warnings_ = 0;
  std::unique_ptr<Sundials> s_;
};

}  // namespace uuvtrack::sim
