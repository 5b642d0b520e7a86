#pragma once
/// \file
/// The definitions of SundialsPlant (sundials_plant.hpp) that need SUNDIALS' types. Included
/// by plant.cpp and erk_plant.cpp only, each of which instantiates its plant's base.
#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <type_traits>

#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>

#include "plant/sundials_compat.hpp"
#include "plant/sundials_plant.hpp"

namespace uuvtrack::sim {

template <class Plant>
struct SundialsPlant<Plant>::Serial {
  struct ContextDeleter {
    void operator()(SUNContext context) const { SUNContext_Free(&context); }
  };
  struct VectorDeleter {
    void operator()(N_Vector vector) const { N_VDestroy(vector); }
  };
  // Destroyed in reverse: the vector before the context, and both after the plant's own
  // solver memory (a derived class's members go first).
  std::unique_ptr<std::remove_pointer_t<SUNContext>, ContextDeleter> ctx;
  std::unique_ptr<std::remove_pointer_t<N_Vector>, VectorDeleter> y;
};

template <class Plant>
SundialsPlant<Plant>::SundialsPlant(const PlantVehicle& vehicle, const Disturbance& disturbance,
                                    const SolverOptions& options, double cos_theta_min,
                                    double thrust_limit)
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

template <class Plant>
SundialsPlant<Plant>::~SundialsPlant() = default;

template <class Plant>
auto SundialsPlant<Plant>::context() {
  return serial_->ctx.get();
}

template <class Plant>
auto SundialsPlant<Plant>::stateVector() {
  return serial_->y.get();
}

template <class Plant>
double* SundialsPlant<Plant>::stateData() {
  return NV_DATA_S(serial_->y.get());
}

template <class Plant>
AdvanceResult SundialsPlant<Plant>::advance(double t0, double t1, const Vector6<double>& tau,
                                            Vec12& x) {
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

}  // namespace uuvtrack::sim
