#pragma once
/// \file
/// The dual-loop integral sliding-mode controller (DLISMC), Sec. 3.2 of Ju et al. 2025:
/// location loop (eq. (7)-(23)) feeding the speed loop (eq. (24)-(38)).
#include <array>
#include <utility>

#include "uuvtrack/control/control_common.hpp"
#include "uuvtrack/control/controller_base.hpp"
#include "uuvtrack/control/controller_params.hpp"
#include "uuvtrack/control/location_loop.hpp"
#include "uuvtrack/control/speed_loop.hpp"
#include "uuvtrack/guidance/reference.hpp"

namespace uuvtrack {

/// DLISMC, time-triggered: one update() per control period T.
///
///     nu_d     = J(eta)^-1 (eta_d_dot - (alpha2/alpha1) e - (eps/alpha1) sat(S))   (location)
///     nu_d_dot = analytic (docs/equations.md E-4) or (nu_d,k - nu_d,k-1) / T (0 at the first
///     sample) tau      = sat_tau_max( A^-1(M nu_dot* + C nu + D nu + g) ) (speed)
///
/// Both integrators are advanced after the thrust is known (h_{k+1} = h_k + T alpha2 e_k),
/// so conditional anti-windup can use this sample's saturation. A sample with non-finite
/// inputs, a time not after the previous accepted one, or a non-finite thrust is rejected
/// (ControllerBase): the last valid thrust is returned (zero before the first valid sample)
/// and no state changes. update(), reset(), status() and tau() come from ControllerBase.
/// ModelT and ActuationT are the speed loop's (SpeedLoop): by default the paper's model from
/// params.model and +-params.tau_max per channel; a vehicle with thrusters uses
/// GeneralModel and AllocatedActuation through the second constructor. Fixed size, no heap.
template <class Scalar_, class ModelT = Model<Scalar_>, class ActuationT = ClipActuation<Scalar_>>
class DualLoopIsmc : public ControllerBase<DualLoopIsmc<Scalar_, ModelT, ActuationT>, Scalar_> {
  using Base = ControllerBase<DualLoopIsmc<Scalar_, ModelT, ActuationT>, Scalar_>;
  friend Base;

 public:
  using Scalar = Scalar_;
  using Vec6 = Vector6<Scalar>;
  using Speed = SpeedLoop<Scalar, ModelT, ActuationT>;

  /// params assumed validated (validate(const ControllerParams&)).
  explicit DualLoopIsmc(const ControllerParams<Scalar>& params)
      : DualLoopIsmc(params, ModelT(params.model), ActuationT(params.tau_max)) {}

  /// The gains and options of params with another model and actuation (params.model and
  /// params.tau_max are not read).
  DualLoopIsmc(const ControllerParams<Scalar>& params, const ModelT& model,
               const ActuationT& actuation)
      : Base(params.cos_theta_min),
        p_(params.ismc),
        T_(params.period),
        location_(params.ismc.location, params.period, params.cos_theta_min),
        speed_(params.ismc, model, actuation, params.period) {
    this->reset();
  }

  const Vec6& nuDDot() const { return nu_d_dot_; }  ///< nu_d_dot used at the last sample
  const LocationLoop<Scalar>& location() const { return location_; }
  const Speed& speed() const { return speed_; }
  /// Thruster i gives `fraction` of its thrust: the speed loop's actuation allocates
  /// accordingly (only where it allocates, AllocatedActuation). Returns its fullRank().
  template <class A = ActuationT>
  auto setThrusterHealth(int i, Scalar fraction)
      -> decltype(std::declval<A&>().setThrusterHealth(i, fraction)) {
    return speed_.actuation().setThrusterHealth(i, fraction);
  }
  /// Thruster i holds `thrust` [N] (Allocator::setStuck), as setThrusterHealth().
  template <class A = ActuationT>
  auto setThrusterStuck(int i, Scalar thrust)
      -> decltype(std::declval<A&>().setThrusterStuck(i, thrust)) {
    return speed_.actuation().setThrusterStuck(i, thrust);
  }

 private:
  // reset(): h_0 = -alpha1 e_0 in both loops at the next sample, S_0 = 0.
  void resetLaw() {
    location_.reset();
    speed_.reset();
    nu_d_prev_.setZero();
    nu_d_dot_.setZero();
  }

  bool computeCandidate(Scalar /*t*/, const Vec6& eta, const Vec6& nu,
                        const Reference<Scalar>& ref) {
    const Vec6& nu_d = location_.compute(eta, nu, ref);
    if (p_.nu_d_dot == NuDotDesiredSource::kAnalytic)
      nu_d_dot_ = location_.nuDDot();
    else
      nu_d_dot_ = this->hasPrevious() ? Vec6((nu_d - nu_d_prev_) / T_) : Vec6(Vec6::Zero());
    const Vec6& tau = speed_.compute(eta, nu, nu_d, nu_d_dot_);
    return tau.allFinite() && nu_d.allFinite();
  }

  void commitCandidate(Scalar /*t*/, const Vec6& /*eta*/, const Vec6& /*nu*/,
                       const Reference<Scalar>& /*ref*/, ControllerStatus<Scalar>& status) {
    location_.commit(p_.anti_windup == AntiWindup::kConditional && speed_.anySaturated());
    speed_.commit();
    nu_d_prev_ = location_.nuD();
    status.tau_computed = speed_.tau();
    status.nu_d = location_.nuD();
    status.s_location = location_.surface();
    status.s_speed = speed_.surface();
    status.saturated = speed_.saturated();
  }

  DualLoopIsmcParams<Scalar> p_;
  Scalar T_;
  LocationLoop<Scalar> location_;
  Speed speed_;
  Vec6 nu_d_prev_, nu_d_dot_;
};

using DualLoopIsmcf = DualLoopIsmc<float>;
using DualLoopIsmcd = DualLoopIsmc<double>;

}  // namespace uuvtrack
