#pragma once
/// \file
/// The simulated vehicle integrated with ARKODE's ERKStep (an explicit embedded Runge-Kutta
/// method, adaptive step): the one-step alternative to CvodePlant. A thrust change at a
/// sample restarts a multistep method at order 1 with a tiny step; ERKStep restarts with
/// ERKStepReset (one RHS evaluation: the first stage) and the step size carried over.
/// Same interface as CvodePlant (run/run.cpp runs either). Host-only.
#include <memory>
#include <string>

#include "config/scenario.hpp"
#include "plant/plant_rhs.hpp"
#include "plant/sundials_plant.hpp"

namespace uuvtrack::sim {

/// ERKStep plant (the skeleton it shares with CvodePlant: sundials_plant.hpp). Owns, beyond
/// the context and the state vector, the ARKODE memory. Not copyable.
class ErkPlant : public SundialsPlant<ErkPlant> {
 public:
  static constexpr const char* kSolverName = "ERKStep";
  static constexpr const char* kReturnName = "ERKStep";
  /// ARKODE's name of a return flag.
  static std::string flagName(int flag);

  /// options.method must be SolverMethod::kErk (std::invalid_argument otherwise);
  /// thrust_limit [N, N m]: the actuators clip every channel of tau to +-thrust_limit.
  ErkPlant(const VehicleParams<double>& vehicle, const Disturbance& disturbance,
           const SolverOptions& options, double cos_theta_min, double thrust_limit);
  /// Either model (PlantVehicle). A vehicle with thrusters passes an infinite thrust_limit:
  /// its limits are the thrusters' (the simulation's thruster model).
  ErkPlant(const PlantVehicle& vehicle, const Disturbance& disturbance,
           const SolverOptions& options, double cos_theta_min, double thrust_limit);
  ~ErkPlant();
  ErkPlant(const ErkPlant&) = delete;
  ErkPlant& operator=(const ErkPlant&) = delete;

  // advance() (SundialsPlant): continues without a reset when nothing changed since the
  // previous advance(); otherwise ERKStepReset at (t0, x) with the first step carried over
  // (see initStep()). stats(): linear / nonlinear counters stay 0.

  /// The state derivative at t, as integrated (the fast form, anchored at t0 = t; for tests).
  Vec12 derivative(double t, const Vec12& x, const Vector6<double>& tau) const;

  /// The first step of the next reset [s]: the last step ERKStep proposed that the stop
  /// time did not shorten, tiled to a whole number of steps per period (0: let ERKStep
  /// estimate it, before the first advance()).
  double initStep() const { return init_step_; }

  /// The right-hand side ERKStep calls (raw arrays of 12): 0 ok, -1 unrecoverable.
  int evalRhs(double t, const double* y, double* ydot);

 private:
  friend class SundialsPlant<ErkPlant>;
  struct Sundials;
  bool mayContinue() const { return true; }  // every unchanged period continues
  IntegrationStep integrate(double t0, double t1, const Vec12& x, bool resume, double& t_reached);
  void addStats();

  long steps_seen_ = 0, rhs_seen_ = 0, fails_seen_ = 0;  // ERKStep's counters (never reset)
  double h_natural_ = 0;  // last proposed step not cut by the stop time
  double init_step_ = 0;
  std::unique_ptr<Sundials> s_;
};

// Instantiated in erk_plant.cpp, where the SUNDIALS types are (sundials_plant_impl.hpp).
extern template class SundialsPlant<ErkPlant>;

}  // namespace uuvtrack::sim
