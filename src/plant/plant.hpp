#pragma once
/// \file
/// The simulated vehicle: the 12 states (eta, nu) integrated with CVODE between control
/// samples, the thrust held (zero-order hold), the disturbance evaluated continuously.
#include <memory>
#include <string>

#include "config/scenario.hpp"
#include "plant/plant_rhs.hpp"
#include "plant/sundials_plant.hpp"
#include "uuvtrack/dynamics/model.hpp"

namespace uuvtrack::sim {

/// How advance() restarts CVODE at a sample (the defaults are the fastest measured,
/// docs/performance.md; the other settings are kept for the benchmarks' comparison).
struct RestartOptions {
  /// Continue the integration without CVodeReInit when nothing is discontinuous at t0:
  /// t0 is where the previous advance() ended, x is the state it returned (bit for bit)
  /// and the clipped thrust equals the held one in every channel.
  bool skip_unchanged = true;
  /// After a CVodeReInit, start with the first step CVODE chose at the previous re-init
  /// (CVodeSetInitStep) instead of its own estimate, which costs RHS evaluations.
  bool reuse_init_step = true;
  /// CVodeSetMaxOrd, lower than before only; 0 keeps the current one (CVODE's default:
  /// 12 for Adams, 5 for BDF).
  int max_order = 0;
};

/// CVODE plant (the skeleton it shares with ErkPlant: sundials_plant.hpp). Owns, beyond the
/// context and the state vector, the CVODE memory and (BDF) the dense matrix and linear
/// solver, or (Adams) the fixed-point nonlinear solver. Not copyable.
class CvodePlant : public SundialsPlant<CvodePlant> {
 public:
  static constexpr const char* kSolverName = "CVODE";
  static constexpr const char* kReturnName = "CVode";
  /// CVODE's name of a return flag.
  static std::string flagName(int flag);

  /// thrust_limit [N, N m]: the actuators clip every channel of tau to +-thrust_limit.
  CvodePlant(const VehicleParams<double>& vehicle, const Disturbance& disturbance,
             const SolverOptions& options, double cos_theta_min, double thrust_limit);
  /// Either model (PlantVehicle). A vehicle with thrusters passes an infinite thrust_limit:
  /// its limits are the thrusters' (the simulation's thruster model).
  CvodePlant(const PlantVehicle& vehicle, const Disturbance& disturbance,
             const SolverOptions& options, double cos_theta_min, double thrust_limit);
  ~CvodePlant();
  CvodePlant(const CvodePlant&) = delete;
  CvodePlant& operator=(const CvodePlant&) = delete;

  // advance() (SundialsPlant): CVodeReInit at t0 unless nothing changed since the previous
  // advance() and RestartOptions::skip_unchanged; then CVODE continues with its step size
  // and order.

  /// The state derivative, as integrated (for tests).
  Vec12 derivative(double t, const Vec12& x, const Vector6<double>& tau) const;

  /// Changes the restart policy (takes effect at the next advance()).
  void setRestartOptions(const RestartOptions& r);
  const RestartOptions& restartOptions() const { return restart_; }

  /// The CVODE right-hand side on raw arrays of 12: 0 ok, -1 (unrecoverable) when the
  /// state is non-finite or the attitude is at the gimbal-lock guard.
  int evalRhs(double t, const double* y, double* ydot);

 private:
  friend class SundialsPlant<CvodePlant>;
  struct Sundials;  // the owned CVODE objects
  bool mayContinue() const { return restart_.skip_unchanged; }
  IntegrationStep integrate(double t0, double t1, const Vec12& x, bool resume, double& t_reached);
  void addStats();

  SolverStats since_init_;  // CVODE's counters at the previous advance(), since the re-init
  RestartOptions restart_;
  double init_step_ = 0;  // CVODE's first step after the previous re-init (0: none yet)
  std::unique_ptr<Sundials> s_;
};

// Instantiated in plant.cpp, where the SUNDIALS types are (sundials_plant_impl.hpp).
extern template class SundialsPlant<CvodePlant>;

}  // namespace uuvtrack::sim
