#include "plant/erk_plant.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include <arkode/arkode_erkstep.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>

#include "plant/sundials_compat.hpp"
#include "plant/sundials_plant_impl.hpp"

namespace uuvtrack::sim {

template class SundialsPlant<ErkPlant>;

namespace {

constexpr sunindextype kStates = ErkPlant::kStates;

void erkErrHandler(int error_code, const char* module, const char* function, const char* msg,
                   void* user) {
  static_cast<ErkPlant*>(user)->solverMessage(error_code, module, function, msg);
}

// The serial vector's data directly (NV_DATA_S): N_VGetArrayPointer is two calls into the
// shared library per RHS evaluation.
int erkRhs(sunrealtype t, N_Vector y, N_Vector ydot, void* user) {
  return static_cast<ErkPlant*>(user)->evalRhs(t, NV_DATA_S(y), NV_DATA_S(ydot));
}

struct ErkDeleter {
  void operator()(void* mem) const { ERKStepFree(&mem); }
};

/// z = sum_i c_i X_i for vectors of kStates (z may be X_0), ERKStep's stage and solution
/// combinations: the serial version's general loops cost more than the arithmetic here.
/// Terms with c_i = 0 after the first are skipped (Cash-Karp's solution weights b_2 = b_5 =
/// 0 and b_2 - d_2 = 0): adding 0 x_j changes no finite sum.
// NOLINTNEXTLINE(readability-non-const-parameter): the signature of N_Vector_Ops
int linearCombination12(int nvec, sunrealtype* c, N_Vector* X, N_Vector z) {
  double acc[kStates];
  const double* x0 = NV_DATA_S(X[0]);
  for (int j = 0; j < kStates; ++j) acc[j] = c[0] * x0[j];
  for (int i = 1; i < nvec; ++i) {
    const double ci = c[i];
    if (ci == 0.0) continue;
    const double* xi = NV_DATA_S(X[i]);
    for (int j = 0; j < kStates; ++j) acc[j] += ci * xi[j];
  }
  double* zd = NV_DATA_S(z);
  for (int j = 0; j < kStates; ++j) zd[j] = acc[j];
  return 0;
}

/// z = c x (ERKStep's copies and scalings) for vectors of kStates.
void scale12(sunrealtype c, N_Vector x, N_Vector z) {
  const double* xd = NV_DATA_S(x);
  double* zd = NV_DATA_S(z);
  for (int j = 0; j < kStates; ++j) zd[j] = c * xd[j];
}

/// sqrt(sum_j (x_j w_j)^2 / n), ERKStep's error norm, for vectors of kStates.
sunrealtype wrmsNorm12(N_Vector x, N_Vector w) {
  const double* xd = NV_DATA_S(x);
  const double* wd = NV_DATA_S(w);
  double sum = 0;
  for (int j = 0; j < kStates; ++j) sum += (xd[j] * wd[j]) * (xd[j] * wd[j]);
  return std::sqrt(sum / kStates);
}

/// The error weights 1 / (rtol |y_j| + atol) in one pass (ERKStepWFtolerances).
int errorWeights(N_Vector y, N_Vector ewt, void* user) {
  const SolverOptions& o = static_cast<const ErkPlant*>(user)->options();
  using V = Eigen::Array<double, kStates, 1>;
  const V tol = o.rtol * Eigen::Map<const V>(NV_DATA_S(y)).abs() + o.atol;
  if (!(tol > 0).all()) return -1;  // also for a NaN
  Eigen::Map<V>(NV_DATA_S(ewt)) = tol.inverse();
  return 0;
}

/// The largest step <= h that divides [t0, t1] into whole steps (the stop time then cuts
/// none short). (Allowing up to 1.1 h instead, i.e. one step fewer where it fits, measured
/// no fewer RHS evaluations: more steps failed the error test.)
double tiled(double h, double span) {
  if (!(h > 0) || !std::isfinite(h) || h >= span) return span;
  const double n = std::ceil(span / h * (1 - 1e-12));
  return span / n;
}

}  // namespace

/// Destroyed before the context and the state vector of SundialsPlant.
struct ErkPlant::Sundials {
  std::unique_ptr<void, ErkDeleter> mem;
};

std::string ErkPlant::flagName(int flag) { return sundials::erkFlagName(flag); }

ErkPlant::ErkPlant(const VehicleParams<double>& vehicle, const Disturbance& disturbance,
                   const SolverOptions& options, double cos_theta_min, double thrust_limit)
    : ErkPlant(PlantVehicle{VehicleModelKind::kPaper, vehicle, {}}, disturbance, options,
               cos_theta_min, thrust_limit) {}

ErkPlant::ErkPlant(const PlantVehicle& vehicle, const Disturbance& disturbance,
                   const SolverOptions& options, double cos_theta_min, double thrust_limit)
    : SundialsPlant(vehicle, disturbance, options, cos_theta_min, thrust_limit),
      s_(std::make_unique<Sundials>()) {
  if (options_.method != SolverMethod::kErk)
    throw std::invalid_argument("ErkPlant needs solver method erk");
  SUNContext ctx = context();
  N_Vector y = stateVector();
  // ERKStep spent most of a step in the serial vector's general loops over 12 values
  // (stage combinations, copies, the error norm): fixed-length forms of those operations
  // (the clones ERKStepCreate makes copy the operation table).
  y->ops->nvlinearcombination = linearCombination12;
  y->ops->nvwrmsnorm = wrmsNorm12;
  y->ops->nvscale = scale12;
  rhs_.beginPeriod(0.0, tau_held_);
  s_->mem.reset(checkPtr(ERKStepCreate(erkRhs, 0.0, y, ctx), "ERKStepCreate"));
  void* mem = s_->mem.get();
  check(ERKStepSetUserData(mem, this), "ERKStepSetUserData");
  check(sundials::setErkMessageHandler<erkErrHandler>(ctx, mem, this), "error handler");
  check(ERKStepSetTableName(mem, erkTableName(options_.table)), "ERKStepSetTableName");
  // The plant returns at stop times only, where ERKStep still evaluates its dense output
  // (arkGetDky at the stop time): the default Hermite degree (4 for Cash-Karp) costs one RHS
  // evaluation per period for it. Degree 1 gives y_new there exactly (weights -0 and 1)
  // without one.
  check(ERKStepSetInterpolantDegree(mem, 1), "ERKStepSetInterpolantDegree");
  // rtol |y| + atol as ERKStepSStolerances, in one pass instead of four vector operations;
  check(ERKStepWFtolerances(mem, errorWeights), "ERKStepWFtolerances");
  check(ERKStepSetMaxNumSteps(mem, options_.max_steps), "ERKStepSetMaxNumSteps");
}

ErkPlant::~ErkPlant() = default;

int ErkPlant::evalRhs(double t, const double* y, double* ydot) {
  return rhs_.fast(t, y, ydot, flags_);
}

Vec12 ErkPlant::derivative(double t, const Vec12& x, const Vector6<double>& tau) const {
  PlantRhs rhs = rhs_;
  rhs.beginPeriod(t, clipped(tau));
  Vec12 xd = Vec12::Constant(std::nan(""));
  RhsFlags flags;
  rhs.fast(t, x.data(), xd.data(), flags);
  return xd;
}

void ErkPlant::addStats() {
  void* mem = s_->mem.get();
  long nst = steps_seen_, nfe = rhs_seen_, netf = fails_seen_;
  if (ERKStepGetNumSteps(mem, &nst) != ARK_SUCCESS) nst = steps_seen_;
  if (ERKStepGetNumRhsEvals(mem, &nfe) != ARK_SUCCESS) nfe = rhs_seen_;
  if (ERKStepGetNumErrTestFails(mem, &netf) != ARK_SUCCESS) netf = fails_seen_;
  // A counter below the one seen means ERKStep restarted its counters (from 0).
  stats_.steps += nst >= steps_seen_ ? nst - steps_seen_ : nst;
  stats_.rhs_evals += nfe >= rhs_seen_ ? nfe - rhs_seen_ : nfe;
  stats_.error_test_fails += netf >= fails_seen_ ? netf - fails_seen_ : netf;
  steps_seen_ = nst;
  rhs_seen_ = nfe;
  fails_seen_ = netf;
}

IntegrationStep ErkPlant::integrate(double t0, double t1, const Vec12& x, bool resume,
                                    double& t_reached) {
  N_Vector y = stateVector();
  void* mem = s_->mem.get();
  // A(tau) and the disturbance's anchor for this period (also when resuming: the anchor
  // changes the disturbance by rounding only).
  rhs_.beginPeriod(0.5 * (t0 + t1), tau_held_);
  int flag = 0;
  if (!resume) {
    Eigen::Map<Vec12>{stateData()} = x;
    flag = ERKStepReset(mem, t0, y);
    if (flag < 0) return {flag, "ERKStepReset"};
    init_step_ = tiled(h_natural_, t1 - t0);
    if (h_natural_ > 0) {
      flag = ERKStepSetInitStep(mem, init_step_);
      if (flag < 0) return {flag, "ERKStepSetInitStep"};
    }
  }
  flag = ERKStepSetStopTime(mem, t1);
  if (flag < 0) return {flag, "ERKStepSetStopTime"};
  sunrealtype tret = t0;
  const double t_done = t1 - 1e-12 * std::max(1.0, std::abs(t1));
  double h_cur = 0;
  bool inner_step = false;
  while (tret < t_done) {
    flag = ERKStepEvolve(mem, t1, y, &tret, ARK_ONE_STEP);
    if (flag < 0) break;
    if (ERKStepGetCurrentStep(mem, &h_cur) == ARK_SUCCESS && tret < t_done && h_cur > 0) {
      h_natural_ = h_cur;  // proposed after a step the stop time did not cut
      inner_step = true;
    }
  }
  if (flag >= 0 && !inner_step && h_cur > 0) h_natural_ = std::max(h_natural_, h_cur);
  addStats();
  t_reached = tret;

  if (flag < 0) {
    sunrealtype tcur = t0;
    ERKStepGetCurrentTime(mem, &tcur);
    h_natural_ = 0;  // estimate afresh after a failure
    return {flag,
            integrationFailure("ERKStepEvolve", flags_, rhs_.cosThetaMin(), tcur, last_error_)};
  }
  return {flag, {}};
}

}  // namespace uuvtrack::sim
