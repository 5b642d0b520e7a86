#pragma once
/// \file
/// Parameter aggregates of every controller in uuvtrack (the contract between the library,
/// the simulator's scenario reader and firmware). Each has one describe() (core/describe.hpp)
/// that lists its members with name, unit, range and the paper's equation of Ju et al. 2025.
#include "uuvtrack/core/describe.hpp"
#include "uuvtrack/core/types.hpp"
#include "uuvtrack/core/validation.hpp"
#include "uuvtrack/dynamics/vehicle_params.hpp"
#include "uuvtrack/trigger/trigger_policy.hpp"

namespace uuvtrack {

/// The four controllers of Sec. 5.1.
enum class ControllerKind : unsigned char {
  kEdlismc = 0,  ///< dual-loop ISMC behind the event-trigger gate (the paper's method)
  kDlismc = 1,   ///< dual-loop ISMC, time-triggered (every sample transmitted)
  kPid = 2,      ///< single-loop PID on the pose error, mapped through J^T
  kDlpid = 3,    ///< dual-loop PID: location PI to nu_d, speed PI to tau
};

/// Names of ControllerKind (scenario files, output folders, the C facade).
inline constexpr EnumTable<ControllerKind, 4> kControllerKindNames = {{
    {ControllerKind::kEdlismc, "edlismc", paramDoc("dual-loop ISMC behind the event-trigger gate")},
    {ControllerKind::kDlismc, "dlismc", paramDoc("dual-loop ISMC, time-triggered")},
    {ControllerKind::kPid, "pid", paramDoc("PID on the pose error through J^T")},
    {ControllerKind::kDlpid, "dlpid", paramDoc("dual-loop PID")},
}};

/// Largest gain accepted anywhere (a sanity bound, not a stability limit).
template <class Scalar>
constexpr Scalar kMaxGain = Scalar(1e12);

/// Per-channel constants of one integral sliding-mode loop (6 channels).
/// S = alpha1 e + h, h_dot = alpha2 e, h(0) = -alpha1 e(0); reaching term eps sat(S).
/// The loop on its own has unit constants; the shipped gains of the two loops are the member
/// initializers of DualLoopIsmcParams.
/// Members are documented in describe() (docs/parameters.md).
template <class Scalar_>
struct IsmcLoopParams {
  using Scalar = Scalar_;
  Vector6<Scalar> alpha1 = Vector6<Scalar>::Ones();
  Vector6<Scalar> alpha2 = Vector6<Scalar>::Ones();
  Vector6<Scalar> eps = Vector6<Scalar>::Ones();

  template <class Self, class V>
  static void describe(Self& p, V& v) {
    NumberSpec<Scalar> slope =
        positive("-", "surface slope, eq. (9)-(14), (26)-(31)", kMaxGain<Scalar>);
    v.vector(UUVTRACK_NVP(p, alpha1), slope);
    v.vector(
        UUVTRACK_NVP(p, alpha2),
        nonNegative("1/s", "integral weight of the surface, same equations", kMaxGain<Scalar>));
    v.vector(UUVTRACK_NVP(p, eps),
             nonNegative("1/s", "reaching rate, eq. (15)-(16)", kMaxGain<Scalar>));
  }
};

/// Where nu_d_dot (the derivative of the virtual velocity) comes from, eq. (33)-(38).
enum class NuDotDesiredSource : unsigned char {
  kAnalytic = 0,            ///< exact derivative along the measured motion (default)
  kBackwardDifference = 1,  ///< (nu_d(t_k) - nu_d(t_k-1)) / T, 0 at the first sample
};
inline constexpr EnumTable<NuDotDesiredSource, 2> kNuDotDesiredSourceNames = {{
    {NuDotDesiredSource::kAnalytic, "analytic",
     paramDoc("exact derivative along the measured motion")},
    {NuDotDesiredSource::kBackwardDifference, "backward_difference",
     paramDoc("(nu_d,k - nu_d,k-1) / T, 0 at the first sample")},
}};

/// Which accelerations of the coupled channels enter the m0 zG terms of eq. (33)-(38).
enum class CouplingAcceleration : unsigned char {
  kCommanded = 0,  ///< M nu_dot*: the clean model-based form
  kMeasured = 1,   ///< eq. (33)-(38) literally: backward difference of the measured nu
  kNone = 2,       ///< off-diagonal M left out (the paper's m0 zG): the sliding term carries it
};
inline constexpr EnumTable<CouplingAcceleration, 3> kCouplingAccelerationNames = {{
    {CouplingAcceleration::kCommanded, "commanded", paramDoc("M nu_dot*: the model-based form")},
    {CouplingAcceleration::kMeasured, "measured",
     paramDoc("backward difference of the measured nu, eq. (33)-(38) literally")},
    {CouplingAcceleration::kNone, "none",
     paramDoc("the off-diagonal of M left out of the law (the m0 zG terms of the paper's "
              "model); docs/equations.md D-6")},
}};

/// Anti-windup of the integral surfaces (the paper has none).
enum class AntiWindup : unsigned char {
  kNone = 0,         ///< paper
  kConditional = 1,  ///< hold h of a channel while its thrust is saturated in the direction
                     ///< the integral pushes (speed loop), or any thrust saturates (location)
};
inline constexpr EnumTable<AntiWindup, 2> kAntiWindupNames = {{
    {AntiWindup::kNone, "none", paramDoc("the paper: no anti-windup")},
    {AntiWindup::kConditional, "conditional", paramDoc("hold the integral of a saturated channel")},
}};

/// The dual-loop integral sliding-mode controller (DLISMC), Sec. 3.2. The member initializers
/// are the shipped default, tuned for the 0.1 s sampled loop against the Monte-Carlo set
/// (docs/lab/tuning.md); the paper's Table 2 is the preset table2ControllerParams().
/// alpha2 = alpha1 K with K the loop's rate [1/s]; per axis u v w p q r (or x y z phi theta psi).
/// The speed loop's rotational rates are near d2/I: the rotational time constant is shorter
/// than the period, so the sampled rate loop has to move most of the way in one sample
/// (docs/equations.md C-8). The default leaves the m0 zG terms out of the speed loop
/// (`coupling`, docs/equations.md D-6); table2 keeps them.
/// Members are documented in describe() (docs/parameters.md).
template <class Scalar_>
struct DualLoopIsmcParams {
  using Scalar = Scalar_;
  IsmcLoopParams<Scalar> location{vec6<Scalar>(1.28, 1.28, 1.28, 4.81, 4.81, 3.69),
                                  vec6<Scalar>(0.2176, 0.2176, 0.2176, 11.3997, 7.9846, 6.1254),
                                  vec6<Scalar>(1.44, 1.44, 0.8, 2.31, 1.32, 1.33)};
  IsmcLoopParams<Scalar> speed{vec6<Scalar>(3.89, 3.89, 3.89, 13.9, 12.8, 12.8),
                               vec6<Scalar>(2.89027, 2.89027, 1.167, 590.75, 544, 544),
                               vec6<Scalar>(2, 2, 2, 1.68, 1.46, 1.02)};
  bool compensate_reaction_torque = true;
  NuDotDesiredSource nu_d_dot = NuDotDesiredSource::kAnalytic;
  CouplingAcceleration coupling = CouplingAcceleration::kNone;
  AntiWindup anti_windup = AntiWindup::kNone;

  template <class Self, class V>
  static void describe(Self& p, V& v) {
    v.section(UUVTRACK_NVP(p, location), "location loop (x y z phi theta psi), eq. (9)-(23)");
    v.section(UUVTRACK_NVP(p, speed), "speed loop (u v w p q r), eq. (26)-(38)");
    v.flag(UUVTRACK_NVP(p, compensate_reaction_torque),
           "divide the roll row by (1 + KQ/KT), the model's inverse of the actuation, "
           "docs/equations.md E-2.3 (eq. (36) leaves the reaction torque to the sliding term)");
    v.choice(UUVTRACK_NVP(p, nu_d_dot), kNuDotDesiredSourceNames,
             "source of the virtual acceleration, eq. (33)-(38)");
    v.choice(UUVTRACK_NVP(p, coupling), kCouplingAccelerationNames,
             "accelerations in the m0 zG coupling terms, eq. (33)-(38)");
    v.choice(UUVTRACK_NVP(p, anti_windup), kAntiWindupNames,
             "anti-windup of the integral surfaces (the paper has none)");
  }
};

/// Event-trigger gate, eq. (39)-(41): channel i transmits when
/// |tau_i(t_k) - tau_i(t)| >= sigma_i |tau_i(t)| + xi_i. The member initializers are the
/// shipped default (the confirmed rule with limit events, docs/equations.md T-3a, T-5); Table 2
/// of the paper (sigma 0.01, xi 10, the static rule) is the preset table2ControllerParams().
/// The default's xi on the moments is far below Table 2's: xi = 10 N m there would allow
/// about 0.05 rad/s of rate error (docs/equations.md E-3).
/// Members are documented in describe() (docs/parameters.md).
template <class Scalar_>
struct EventTriggerParams {
  using Scalar = Scalar_;
  Vector6<Scalar> sigma = vec6<Scalar>(0.03, 0.02);
  Vector6<Scalar> xi = vec6<Scalar>(7.33, 7.33, 4.68, 0.681, 0.71, 0.8);
  Scalar min_interval = Scalar(0);
  TriggerPolicyParams<Scalar> policy;

  template <class Self, class V>
  static void describe(Self& p, V& v) {
    describeThresholds(p, v);
    describeTiming(p, v);
  }
  /// The per-channel thresholds (a host that gates elsewhere, e.g. per thruster, leaves them
  /// out of its files).
  template <class Self, class V>
  static void describeThresholds(Self& p, V& v) {
    v.vector(UUVTRACK_NVP(p, sigma),
             halfOpen("-", "relative threshold, eq. (39)-(41), Table 2", Scalar(0), Scalar(1)));
    v.vector(UUVTRACK_NVP(p, xi),
             nonNegative("N, N m", "absolute threshold, eq. (39)-(41), Table 2", kMaxGain<Scalar>));
  }
  /// The dwell and the rule.
  template <class Self, class V>
  static void describeTiming(Self& p, V& v) {
    v.number(UUVTRACK_NVP(p, min_interval),
             nonNegative("s", "minimum time between two events of a channel (0: one period)",
                         Scalar(1e6)));
    v.section(UUVTRACK_NVP(p, policy),
              "the trigger rule and its parameters (docs/equations.md T-1)");
  }
};

/// Single-loop PID on the pose error, tau = J(eta)^T u_eta (Sec. 5.1, [28]). The paper gives
/// no gains; the member initializers were found by scripts/tune_baselines.py against the
/// nominal claims of both paper scenarios (docs/equations.md E-5).
/// Members are documented in describe() (docs/parameters.md).
template <class Scalar_>
struct PidParams {
  using Scalar = Scalar_;
  Vector6<Scalar> kp = vec6<Scalar>(2110.0, 535.0);
  Vector6<Scalar> ki = vec6<Scalar>(353.0, 2490.0);
  Vector6<Scalar> kd = vec6<Scalar>(753.0, 34.6);

  template <class Self, class V>
  static void describe(Self& p, V& v) {
    v.vector(UUVTRACK_NVP(p, kp),
             nonNegative("N/m, N m/rad", "proportional gain", kMaxGain<Scalar>));
    v.vector(UUVTRACK_NVP(p, ki),
             nonNegative("N/(m s), N m/(rad s)", "integral gain", kMaxGain<Scalar>));
    v.vector(UUVTRACK_NVP(p, kd),
             nonNegative("N s/m, N m s/rad", "derivative gain", kMaxGain<Scalar>));
  }
};

/// Dual-loop PID (Sec. 5.1, [29]): location PI to nu_d, speed PI to tau. Gains as for
/// PidParams: scripts/tune_baselines.py (the paper gives none).
/// Members are documented in describe() (docs/parameters.md).
template <class Scalar_>
struct DualLoopPidParams {
  using Scalar = Scalar_;
  Vector6<Scalar> kp_location = vec6<Scalar>(0.204, 2.49);
  Vector6<Scalar> ki_location = vec6<Scalar>(0.0136, 0.00866);
  Vector6<Scalar> kp_speed = vec6<Scalar>(1420.0, 65.5);
  Vector6<Scalar> ki_speed = vec6<Scalar>(8610.0, 494.0);

  template <class Self, class V>
  static void describe(Self& p, V& v) {
    const Scalar k = kMaxGain<Scalar>;
    v.vector(UUVTRACK_NVP(p, kp_location), nonNegative("1/s", "location P gain", k));
    v.vector(UUVTRACK_NVP(p, ki_location), nonNegative("1/s^2", "location I gain", k));
    v.vector(UUVTRACK_NVP(p, kp_speed), nonNegative("N s/m, N m s/rad", "speed P gain", k));
    v.vector(UUVTRACK_NVP(p, ki_speed), nonNegative("N/m, N m/rad", "speed I gain", k));
  }
};

/// Which sections of ControllerParams a kind runs on (the others are carried, not used).
struct ControllerSections {
  bool ismc, trigger, pid, dlpid;
};
constexpr ControllerSections sectionsUsedBy(ControllerKind kind) {
  switch (kind) {
    case ControllerKind::kEdlismc:
      return {true, true, false, false};
    case ControllerKind::kDlismc:
      return {true, false, false, false};
    case ControllerKind::kPid:
      return {false, false, true, false};
    case ControllerKind::kDlpid:
      return {false, false, false, true};
  }
  return {false, false, false, false};
}

/// Everything one controller instance needs. `ControllerParams<S>{}` is the shipped default
/// (every section filled, `kind` selects which one runs); named presets are functions that
/// return one (controller_presets.hpp: table2ControllerParams, the paper's Table 2).
/// Members are documented in describe() (docs/parameters.md).
template <class Scalar_>
struct ControllerParams {
  using Scalar = Scalar_;
  ControllerKind kind = ControllerKind::kEdlismc;
  Scalar period = Scalar(0.1);
  Scalar tau_max = Scalar(200);
  Scalar cos_theta_min = Scalar(1e-3);
  VehicleParams<Scalar> model;
  DualLoopIsmcParams<Scalar> ismc;
  EventTriggerParams<Scalar> trigger;
  PidParams<Scalar> pid;
  DualLoopPidParams<Scalar> dlpid;

  /// Every section, whatever the kind (so that validate() accepts a kind switched later).
  /// `kind` is the tag that chooses the law; it is copied, not described.
  template <class Self, class V>
  static void describe(Self& p, V& v) {
    v.number(UUVTRACK_NVP(p, period), periodSpec<Scalar>());
    v.number(UUVTRACK_NVP(p, tau_max), thrustLimitSpec<Scalar>());
    v.number(UUVTRACK_NVP(p, cos_theta_min),
             halfOpen("-", "gimbal-lock guard on |cos theta| (J^-1 is held below it)", Scalar(0),
                      Scalar(1), true));
    v.section(UUVTRACK_NVP(p, model), "the controller's model of the vehicle, eq. (6), Table 1");
    v.section(UUVTRACK_NVP(p, ismc), "dual-loop ISMC, Sec. 3.2 (edlismc, dlismc)");
    v.section(UUVTRACK_NVP(p, trigger), "event-trigger gate, eq. (39)-(41) (edlismc)");
    v.section(UUVTRACK_NVP(p, pid), "single-loop PID baseline, Sec. 5.1 (pid)");
    v.section(UUVTRACK_NVP(p, dlpid), "dual-loop PID baseline, Sec. 5.1 (dlpid)");
  }

  /// The control period's range: (0, 10] s.
  template <class S>
  static constexpr NumberSpec<S> periodSpec() {
    return positive("s", "control period T, Sec. 5.1", S(10));
  }
  /// The thrust limit's range: (0, 1e6] N or N m on every channel.
  template <class S>
  static constexpr NumberSpec<S> thrustLimitSpec() {
    return positive("N, N m", "thrust limit on every channel, Sec. 5.1", S(1e6));
  }
};

template <class From, class To>
inline void copyTags(const ControllerParams<From>& src, ControllerParams<To>& dst) {
  dst.kind = src.kind;
}

}  // namespace uuvtrack
