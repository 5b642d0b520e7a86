#include "plant/plant.hpp"

#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include "plant/sundials_compat.hpp"
#include "plant/sundials_plant_impl.hpp"

namespace uuvtrack::sim {

template class SundialsPlant<CvodePlant>;

namespace {

/// CVODE's messages go to the plant (the last error is added to the failure message)
/// instead of stderr: a failed Monte-Carlo run must not flood the terminal.
void cvodeErrHandler(int error_code, const char* module, const char* function, const char* msg,
                     void* user) {
  static_cast<CvodePlant*>(user)->solverMessage(error_code, module, function, msg);
}

int cvodeRhs(sunrealtype t, N_Vector y, N_Vector ydot, void* user) {
  return static_cast<CvodePlant*>(user)->evalRhs(t, N_VGetArrayPointer(y),
                                                 N_VGetArrayPointer(ydot));
}

struct CvodeDeleter {
  void operator()(void* mem) const { CVodeFree(&mem); }
};
struct MatrixDeleter {
  void operator()(SUNMatrix m) const { SUNMatDestroy(m); }
};
struct LinSolDeleter {
  void operator()(SUNLinearSolver ls) const { SUNLinSolFree(ls); }
};
struct NonlinSolDeleter {
  void operator()(SUNNonlinearSolver nls) const { SUNNonlinSolFree(nls); }
};

}  // namespace

std::string CvodePlant::flagName(int flag) {
  char* name = CVodeGetReturnFlagName(flag);  // malloc'ed by SUNDIALS
  std::string s = name ? name : ("flag " + std::to_string(flag));
  std::free(name);
  return s;
}

/// Destroyed in reverse order of declaration: the CVODE memory first (it is created before
/// the matrix and the solvers, but refers to them once attached), then the nonlinear solver,
/// the linear solver and the matrix; all before SundialsPlant's state vector and context.
struct CvodePlant::Sundials {
  std::unique_ptr<std::remove_pointer_t<SUNMatrix>, MatrixDeleter> A;
  std::unique_ptr<std::remove_pointer_t<SUNLinearSolver>, LinSolDeleter> ls;
  std::unique_ptr<std::remove_pointer_t<SUNNonlinearSolver>, NonlinSolDeleter> nls;
  std::unique_ptr<void, CvodeDeleter> mem;
};

CvodePlant::CvodePlant(const VehicleParams<double>& vehicle, const Disturbance& disturbance,
                       const SolverOptions& options, double cos_theta_min, double thrust_limit)
    : CvodePlant(PlantVehicle{VehicleModelKind::kPaper, vehicle, {}}, disturbance, options,
                 cos_theta_min, thrust_limit) {}

CvodePlant::CvodePlant(const PlantVehicle& vehicle, const Disturbance& disturbance,
                       const SolverOptions& options, double cos_theta_min, double thrust_limit)
    : SundialsPlant(vehicle, disturbance, options, cos_theta_min, thrust_limit),
      s_(std::make_unique<Sundials>()) {
  if (options_.method == SolverMethod::kErk)
    throw std::invalid_argument("CvodePlant: solver method erk is ErkPlant's");
  SUNContext ctx = context();
  N_Vector y = stateVector();
  const int lmm = options_.method == SolverMethod::kBdf ? CV_BDF : CV_ADAMS;
  s_->mem.reset(checkPtr(CVodeCreate(lmm, ctx), "CVodeCreate"));
  void* mem = s_->mem.get();
  check(CVodeInit(mem, cvodeRhs, 0.0, y), "CVodeInit");
  check(CVodeSetUserData(mem, this), "CVodeSetUserData");
  check(sundials::setMessageHandler<cvodeErrHandler>(ctx, mem, this), "error handler");
  check(CVodeSStolerances(mem, options_.rtol, options_.atol), "CVodeSStolerances");
  check(CVodeSetMaxNumSteps(mem, options_.max_steps), "CVodeSetMaxNumSteps");
  if (options_.method == SolverMethod::kBdf) {
    s_->A.reset(checkPtr(SUNDenseMatrix(kStates, kStates, ctx), "SUNDenseMatrix"));
    s_->ls.reset(checkPtr(SUNLinSol_Dense(y, s_->A.get(), ctx), "SUNLinSol_Dense"));
    check(CVodeSetLinearSolver(mem, s_->ls.get(), s_->A.get()), "CVodeSetLinearSolver");
  } else {
    s_->nls.reset(checkPtr(SUNNonlinSol_FixedPoint(y, 0, ctx), "SUNNonlinSol_FixedPoint"));
    check(CVodeSetNonlinearSolver(mem, s_->nls.get()), "CVodeSetNonlinearSolver");
  }
}

CvodePlant::~CvodePlant() = default;

int CvodePlant::evalRhs(double t, const double* y, double* ydot) {
  return rhs_.exact(t, y, ydot, tau_held_, flags_);
}

Vec12 CvodePlant::derivative(double t, const Vec12& x, const Vector6<double>& tau) const {
  Vec12 xd = Vec12::Constant(std::nan(""));
  RhsFlags flags;
  rhs_.exact(t, x.data(), xd.data(), clipped(tau), flags);
  return xd;
}

void CvodePlant::setRestartOptions(const RestartOptions& r) {
  // CVODE accepts a lower maximum order only (it keeps the arrays it allocated at CVodeInit).
  if (r.max_order > 0) check(CVodeSetMaxOrd(s_->mem.get(), r.max_order), "CVodeSetMaxOrd");
  restart_ = r;
  restart_.max_order = r.max_order > 0 ? r.max_order : restart_.max_order;
  forgetEnd();  // the new order takes effect cleanly at the next re-init
}

void CvodePlant::addStats() {
  // CVODE's counters run from the last CVodeReInit; add what this advance() added.
  void* mem = s_->mem.get();
  SolverStats now;
  long nni = 0, nncf = 0;
  if (CVodeGetNumSteps(mem, &now.steps) != CV_SUCCESS) now.steps = since_init_.steps;
  if (CVodeGetNumRhsEvals(mem, &now.rhs_evals) != CV_SUCCESS) now.rhs_evals = since_init_.rhs_evals;
  if (CVodeGetNumLinSolvSetups(mem, &now.linear_setups) != CV_SUCCESS)
    now.linear_setups = since_init_.linear_setups;
  if (CVodeGetNumErrTestFails(mem, &now.error_test_fails) != CV_SUCCESS)
    now.error_test_fails = since_init_.error_test_fails;
  if (CVodeGetNonlinSolvStats(mem, &nni, &nncf) == CV_SUCCESS) {
    now.nonlinear_iters = nni;
    now.nonlinear_conv_fails = nncf;
  } else {
    now.nonlinear_iters = since_init_.nonlinear_iters;
    now.nonlinear_conv_fails = since_init_.nonlinear_conv_fails;
  }
  if (options_.method == SolverMethod::kBdf) {
    if (CVodeGetNumJacEvals(mem, &now.jac_evals) != CVLS_SUCCESS)
      now.jac_evals = since_init_.jac_evals;
    if (CVodeGetNumLinRhsEvals(mem, &now.rhs_evals_jac) != CVLS_SUCCESS)
      now.rhs_evals_jac = since_init_.rhs_evals_jac;
  }
  stats_.steps += now.steps - since_init_.steps;
  stats_.rhs_evals += now.rhs_evals - since_init_.rhs_evals;
  stats_.linear_setups += now.linear_setups - since_init_.linear_setups;
  stats_.error_test_fails += now.error_test_fails - since_init_.error_test_fails;
  stats_.nonlinear_iters += now.nonlinear_iters - since_init_.nonlinear_iters;
  stats_.nonlinear_conv_fails += now.nonlinear_conv_fails - since_init_.nonlinear_conv_fails;
  stats_.jac_evals += now.jac_evals - since_init_.jac_evals;
  stats_.rhs_evals_jac += now.rhs_evals_jac - since_init_.rhs_evals_jac;
  since_init_ = now;
}

IntegrationStep CvodePlant::integrate(double t0, double t1, const Vec12& x, bool resume,
                                      double& t_reached) {
  N_Vector y = stateVector();
  void* mem = s_->mem.get();
  int flag = 0;
  if (!resume) {
    Eigen::Map<Vec12>{stateData()} = x;
    flag = CVodeReInit(mem, t0, y);
    if (flag < 0) return {flag, "CVodeReInit"};
    since_init_ = SolverStats{};
    // CVODE's own first-step estimate costs RHS evaluations at every sample; the step it
    // chose at the previous re-init fits the next one (same dynamics, same tolerances).
    flag = CVodeSetInitStep(mem, restart_.reuse_init_step ? init_step_ : 0.0);
    if (flag < 0) return {flag, "CVodeSetInitStep"};
  }
  flag = CVodeSetStopTime(mem, t1);
  if (flag < 0) return {flag, "CVodeSetStopTime"};
  sunrealtype tret = t0;
  flag = CVode(mem, t1, y, &tret, CV_NORMAL);
  t_reached = tret;

  // Statistics of this interval, also after a failure.
  addStats();
  if (!resume && restart_.reuse_init_step && flag >= 0) {
    sunrealtype h0 = 0;
    if (CVodeGetActualInitStep(mem, &h0) == CV_SUCCESS && std::isfinite(h0) && h0 > 0)
      init_step_ = h0;
  }
  if (flag < 0) {
    sunrealtype tcur = t0;
    CVodeGetCurrentTime(mem, &tcur);
    return {flag, integrationFailure("CVode", flags_, rhs_.cosThetaMin(), tcur, last_error_)};
  }
  return {flag, {}};
}

}  // namespace uuvtrack::sim
