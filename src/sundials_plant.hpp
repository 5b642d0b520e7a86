#pragma once
/// \file
/// What the two simulated plants (CvodePlant, ErkPlant) share, written once: the owned
/// SUNDIALS context and state vector, the set-up checks, the solver's messages, and the
/// skeleton of advance() (thrust clipping, whether the integration may continue without a
/// restart, the checks after it). A plant derives from SundialsPlant<Plant> (CRTP, as the
/// controllers derive from ControllerBase) and supplies
///
///     static constexpr const char* kSolverName;       "CVODE", "ERKStep": set-up messages
///     static constexpr const char* kReturnName;       "CVode", "ERKStep": the stop-time check
///     static std::string flagName(int flag);          its solver's name of a return flag
///     bool mayContinue() const;                       may advance() skip the restart at all
///     IntegrationStep integrate(double t0, double t1, const Vec12& x, bool resume,
///                               double& t_reached);   restart at (t0, x) unless resume, then
///                                                     integrate to the stop time t1
///
/// Host-only (std::string, exceptions for set-up errors).
#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>
#include <type_traits>

#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>

#include "plant_rhs.hpp"
#include "scenario.hpp"
#include "sundials_compat.hpp"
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
  long jac_evals = 0;      ///< BDF only
  long rhs_evals_jac = 0;  ///< BDF only: f evaluations for the difference-quotient Jacobian
};

/// Outcome of one advance().
struct AdvanceResult {
  bool ok = true;
  int flag = 0;         ///< the solver's return flag (0 when ok)
  std::string message;  ///< what failed, incl. the flag name
};

/// What a plant's integrate() reports: the solver's last return flag and, when it is
/// negative, what failed (without the flag's name, which advance() adds).
struct IntegrationStep {
  int flag = 0;
  std::string what;
};

template <class Plant>
class SundialsPlant {
 public:
  static constexpr sunindextype kStates = 12;

  SundialsPlant(const SundialsPlant&) = delete;
  SundialsPlant& operator=(const SundialsPlant&) = delete;

  /// The ocean current for every later advance() (not owned; PlantRhs::setCurrent).
  void setCurrent(const CurrentField* current) { rhs_.setCurrent(current); }

  /// Adds the thruster spin-up b exp(-(t - t0) / time_constant) to the held force during the
  /// next advance() only (t0 its start; PlantRhs::setTransient). time_constant > 0.
  void setTransient(const Vector6<double>& b, double time_constant) {
    transient_.set(b, time_constant);
  }

  /// Integrates x = [eta; nu] from t0 to t1 (exactly: the solver's stop time) with the
  /// clipped thrust tau held. The solver restarts at t0, where the input is discontinuous,
  /// unless nothing changed since the previous advance() (t0 where it ended, x bit for bit
  /// the state it returned, the clipped thrust the held one, no thruster transient in this
  /// period or the previous one) and the plant allows it (mayContinue()): then it continues
  /// with its step size (and CVODE its order). Throws std::runtime_error only for set-up
  /// errors; numerical failure is returned.
  AdvanceResult advance(double t0, double t1, const Vector6<double>& tau, Vec12& x) {
    AdvanceResult res;
    // The actuators cannot exceed their limit, whatever the controller sends.
    const Vector6<double> tau_clipped = clipped(tau);
    // A thruster transient changes the force within the period: never resume across one.
    const bool transient = transient_.apply(rhs_, t0);
    const bool resume = self().mayContinue() && can_continue_ && t0 == t_end_ && x == x_end_ &&
                        tau_clipped == tau_held_ && !transient;
    can_continue_ = false;
    tau_held_ = tau_clipped;
    flags_ = RhsFlags{};
    last_error_.clear();
    auto fail = [&](int flag, const std::string& what) {
      res.ok = false;
      res.flag = flag;
      res.message = what + " (" + Plant::flagName(flag) + ")";
      return res;
    };
    if (resume)
      ++continuations_;
    else
      ++reinits_;
    double t_reached = t0;
    const IntegrationStep step = self().integrate(t0, t1, x, resume, t_reached);
    if (step.flag < 0) return fail(step.flag, step.what);
    if (std::abs(t_reached - t1) > 1e-12 * std::max(1.0, std::abs(t1)))
      return fail(step.flag, std::string(Plant::kReturnName) + " returned at t = " +
                                 std::to_string(t_reached) + " instead of the stop time");
    x = Eigen::Map<const Vec12>(stateData());
    if (!x.allFinite()) {
      res.ok = false;
      res.flag = step.flag;
      res.message = "non-finite state at t = " + std::to_string(t1) + " s";
      return res;
    }
    can_continue_ = true;
    t_end_ = t1;
    x_end_ = x;
    return res;
  }

  const SolverStats& stats() const { return stats_; }
  /// advance() calls that restarted the solver / continued without a restart.
  long reinits() const { return reinits_; }
  long continuations() const { return continuations_; }
  const Model<double>& model() const { return rhs_.model(); }
  const SolverOptions& options() const { return options_; }

  /// The solver's error handler (the plant installs it): errors are kept for the failure
  /// message, warnings counted.
  void solverMessage(int error_code, const char* module, const char* function, const char* msg) {
    if (error_code < 0)
      last_error_ = std::string(module ? module : "") + " " + (function ? function : "") + ": " +
                    (msg ? msg : "");
    else
      ++warnings_;
  }
  /// Solver warnings since construction (e.g. CVODE's "t + h = t").
  long solverWarnings() const { return warnings_; }

 protected:
  /// Creates the context and the state vector (zero, fused operations on); thrust_limit
  /// [N, N m] clips every channel of tau.
  SundialsPlant(const PlantVehicle& vehicle, const Disturbance& disturbance,
                const SolverOptions& options, double cos_theta_min, double thrust_limit)
      : rhs_(vehicle, disturbance, cos_theta_min),
        options_(options),
        tau_max_(thrust_limit),
        serial_(std::make_unique<Serial>()) {
    SUNContext ctx = nullptr;
    check(sundials::createContext(&ctx), "SUNContext_Create");
    serial_->ctx.reset(ctx);
    serial_->y.reset(checkPtr(N_VNew_Serial(kStates, ctx), "N_VNew_Serial"));
    N_VConst(0.0, serial_->y.get());
    check(N_VEnableFusedOps_Serial(serial_->y.get(), SUNTRUE), "N_VEnableFusedOps_Serial");
  }
  ~SundialsPlant() = default;

  /// Throws "<solver> set-up: <what> failed: <flag name>" for a negative flag.
  static void check(int flag, const char* what) {
    if (flag < 0)
      throw std::runtime_error(std::string(Plant::kSolverName) + " set-up: " + what +
                               " failed: " + Plant::flagName(flag));
  }
  template <class T>
  static T* checkPtr(T* p, const char* what) {
    if (!p)
      throw std::runtime_error(std::string(Plant::kSolverName) + " set-up: " + what +
                               " returned NULL");
    return p;
  }

  Vector6<double> clipped(const Vector6<double>& tau) const {
    return tau.cwiseMax(-tau_max_).cwiseMin(tau_max_);
  }
  /// The next advance() restarts the solver whatever it is given.
  void forgetEnd() { can_continue_ = false; }
  SUNContext context() const { return serial_->ctx.get(); }
  N_Vector stateVector() const { return serial_->y.get(); }
  /// The state vector's data (NV_DATA_S: no call into the shared library).
  double* stateData() const { return NV_DATA_S(serial_->y.get()); }

  PlantRhs rhs_;
  SolverOptions options_;
  double tau_max_;
  Vector6<double> tau_held_ = Vector6<double>::Zero();
  RhsFlags flags_;  // set by the RHS
  SolverStats stats_;
  std::string last_error_;

 private:
  struct ContextDeleter {
    void operator()(SUNContext ctx) const { SUNContext_Free(&ctx); }
  };
  struct VectorDeleter {
    void operator()(N_Vector v) const { N_VDestroy(v); }
  };
  /// Declared in the order of construction; destroyed in reverse, and after the plant's own
  /// solver memory (a derived class's members go first).
  struct Serial {
    std::unique_ptr<std::remove_pointer_t<SUNContext>, ContextDeleter> ctx;
    std::unique_ptr<std::remove_pointer_t<N_Vector>, VectorDeleter> y;
  };

  Plant& self() { return static_cast<Plant&>(*this); }
  const Plant& self() const { return static_cast<const Plant&>(*this); }

  bool can_continue_ = false;    // the previous advance() succeeded: the solver holds its end
  double t_end_ = 0;             // where it ended
  Vec12 x_end_ = Vec12::Zero();  // the state it returned
  long reinits_ = 0;
  long continuations_ = 0;
  long warnings_ = 0;
  PendingTransient transient_;
  std::unique_ptr<Serial> serial_;
};

}  // namespace uuvtrack::sim
