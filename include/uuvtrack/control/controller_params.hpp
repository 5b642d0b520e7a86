#pragma once
/// \file
/// Parameter aggregates of every controller in uuvtrack (the contract between the library,
/// the simulator's scenario reader and firmware). Units in brackets, paper equation numbers
/// of Ju et al. 2025 on every field.
#include "uuvtrack/core/types.hpp"
#include "uuvtrack/core/validation.hpp"
#include "uuvtrack/dynamics/vehicle_params.hpp"

namespace uuvtrack {

/// The four controllers of Sec. 5.1.
enum class ControllerKind : unsigned char {
  kEdlismc = 0,  ///< dual-loop ISMC behind the event-trigger gate (the paper's method)
  kDlismc = 1,   ///< dual-loop ISMC, time-triggered (every sample transmitted)
  kPid = 2,      ///< single-loop PID on the pose error, mapped through J^T
  kDlpid = 3,    ///< dual-loop PID: location PI to nu_d, speed PI to tau
};

/// Per-channel constants of one integral sliding-mode loop (6 channels).
/// S = alpha1 e + h, h_dot = alpha2 e, h(0) = -alpha1 e(0); reaching term eps sat(S).
template <class Scalar_>
struct IsmcLoopParams {
  using Scalar = Scalar_;
  Vector6<Scalar> alpha1 = Vector6<Scalar>::Ones();  ///< surface slope [-], eq. (9)-(14)/(26)-(31)
  Vector6<Scalar> alpha2 = Vector6<Scalar>::Ones();  ///< integral weight [1/s], same eqs.
  Vector6<Scalar> eps = Vector6<Scalar>::Ones();     ///< reaching rate [1/s], eq. (15)-(16)
};

/// Where nu_d_dot (the derivative of the virtual velocity) comes from, eq. (33)-(38).
enum class NuDotDesiredSource : unsigned char {
  kAnalytic = 0,            ///< exact derivative along the measured motion (default)
  kBackwardDifference = 1,  ///< (nu_d(t_k) - nu_d(t_k-1)) / T, 0 at the first sample
};

/// Which accelerations of the coupled channels enter the m0 zG terms of eq. (33)-(38).
enum class CouplingAcceleration : unsigned char {
  kCommanded = 0,  ///< M nu_dot*: the clean model-based form
  kMeasured = 1,   ///< eq. (33)-(38) literally: backward difference of the measured nu
};

/// Anti-windup of the integral surfaces (the paper has none).
enum class AntiWindup : unsigned char {
  kNone = 0,         ///< paper
  kConditional = 1,  ///< hold h of a channel while its thrust is saturated in the direction
                     ///< the integral pushes (speed loop), or any thrust saturates (location)
};

/// The dual-loop integral sliding-mode controller (DLISMC), Sec. 3.2.
template <class Scalar_>
struct DualLoopIsmcParams {
  using Scalar = Scalar_;
  IsmcLoopParams<Scalar> location;  ///< x y z phi theta psi, eq. (9)-(23)
  IsmcLoopParams<Scalar> speed;     ///< u v w p q r, eq. (26)-(38)
  /// Divide the roll row by (1 + K_Q/K_T) (model-based inverse of the actuation, E-2.3).
  /// The paper's eq. (36) does not, leaving the reaction torque to the sliding term.
  bool compensate_reaction_torque = true;
  NuDotDesiredSource nu_d_dot = NuDotDesiredSource::kAnalytic;
  CouplingAcceleration coupling = CouplingAcceleration::kMeasured;
  AntiWindup anti_windup = AntiWindup::kNone;
};

/// Event-trigger gate, eq. (39)-(41): channel i transmits when
/// |tau_i(t_k) - tau_i(t)| >= sigma_i |tau_i(t)| + xi_i.
template <class Scalar_>
struct EventTriggerParams {
  using Scalar = Scalar_;
  Vector6<Scalar> sigma =
      Vector6<Scalar>::Constant(Scalar(0.01));  ///< relative threshold [-], Table 2
  Vector6<Scalar> xi =
      Vector6<Scalar>::Constant(Scalar(10));  ///< absolute threshold [N, N m], Table 2
  Scalar min_interval = Scalar(0);  ///< minimum inter-event time per channel [s] (0: one period)
};

/// Single-loop PID on the pose error, tau = J(eta)^T u_eta (Sec. 5.1, [28]).
template <class Scalar_>
struct PidParams {
  using Scalar = Scalar_;
  Vector6<Scalar> kp = Vector6<Scalar>::Zero();  ///< [N/m, N m/rad]
  Vector6<Scalar> ki = Vector6<Scalar>::Zero();  ///< [N/(m s), N m/(rad s)]
  Vector6<Scalar> kd = Vector6<Scalar>::Zero();  ///< [N s/m, N m s/rad]
};

/// Dual-loop PID (Sec. 5.1, [29]): location PI to nu_d, speed PI to tau.
template <class Scalar_>
struct DualLoopPidParams {
  using Scalar = Scalar_;
  Vector6<Scalar> kp_location = Vector6<Scalar>::Zero();  ///< [1/s]
  Vector6<Scalar> ki_location = Vector6<Scalar>::Zero();  ///< [1/s^2]
  Vector6<Scalar> kp_speed = Vector6<Scalar>::Zero();     ///< [N s/m, N m s/rad]
  Vector6<Scalar> ki_speed = Vector6<Scalar>::Zero();     ///< [N/m, N m/rad]
};

/// Everything one controller instance needs.
template <class Scalar_>
struct ControllerParams {
  using Scalar = Scalar_;
  ControllerKind kind = ControllerKind::kEdlismc;
  Scalar period = Scalar(0.1);          ///< control period T [s], Sec. 5.1
  Scalar tau_max = Scalar(200);         ///< thrust limit per channel [N, N m], Sec. 5.1
  Scalar cos_theta_min = Scalar(1e-3);  ///< gimbal-lock guard on |cos theta| [-]
  VehicleParams<Scalar> model;          ///< the controller's model of the vehicle
  DualLoopIsmcParams<Scalar> ismc;      ///< used by kEdlismc and kDlismc
  EventTriggerParams<Scalar> trigger;   ///< used by kEdlismc
  PidParams<Scalar> pid;                ///< used by kPid
  DualLoopPidParams<Scalar> dlpid;      ///< used by kDlpid
};

}  // namespace uuvtrack
