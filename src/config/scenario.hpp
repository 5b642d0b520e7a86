#pragma once
/// \file
/// A simulation scenario (one YAML file in scenarios/) and its reader. Host-only.
#include <array>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include <nlohmann/json.hpp>

#include "config/error_figures.hpp"
#include "plant/current.hpp"
#include "uuvtrack/allocation/thruster_setup.hpp"
#include "uuvtrack/control/controller_params.hpp"
#include "uuvtrack/control/controller_presets.hpp"
#include "uuvtrack/control/controller_validation.hpp"
#include "uuvtrack/core/describe.hpp"
#include "uuvtrack/core/types.hpp"
#include "uuvtrack/dynamics/general_params.hpp"
#include "uuvtrack/dynamics/vehicle_params.hpp"
#include "uuvtrack/estimation/navigation_params.hpp"
#include "uuvtrack/guidance/trajectory.hpp"

namespace uuvtrack::sim {

using Vec6 = Vector6<double>;

/// The plant's integrator: a linear multistep family of CVODE, or an explicit Runge-Kutta
/// method of ARKODE's ERKStep (one-step: cheap to restart at a thrust change).
enum class SolverMethod { kAdams, kBdf, kErk };
inline constexpr EnumTable<SolverMethod, 3> kSolverMethodNames = {{
    {SolverMethod::kAdams, "adams", paramDoc("CVODE Adams-Moulton, fixed-point iteration")},
    {SolverMethod::kBdf, "bdf", paramDoc("CVODE BDF, Newton with a dense linear solver")},
    {SolverMethod::kErk, "erk",
     paramDoc("ARKODE ERKStep, explicit embedded Runge-Kutta (`table`)")},
}};

/// The ARKODE explicit Butcher tables the ERK plant accepts, by their ARKODE names
/// (NAME_S_Q_P: S stages, order Q, embedding order P). docs/performance.md measures them.
enum class ErkTable {
  kBogackiShampine423,
  kZonneveld534,
  kCashKarp645,
  kFehlberg645,
  kDormandPrince745,
  kVerner856,
  kFehlberg1378
};
inline constexpr EnumTable<ErkTable, 7> kErkTableNames = {{
    {ErkTable::kBogackiShampine423, "ARKODE_BOGACKI_SHAMPINE_4_2_3",
     paramDoc("Bogacki-Shampine, order 3, 4 stages (FSAL)")},
    {ErkTable::kZonneveld534, "ARKODE_ZONNEVELD_5_3_4", paramDoc("Zonneveld, order 4, 5 stages")},
    {ErkTable::kCashKarp645, "ARKODE_CASH_KARP_6_4_5", paramDoc("Cash-Karp, order 5, 6 stages")},
    {ErkTable::kFehlberg645, "ARKODE_FEHLBERG_6_4_5", paramDoc("Fehlberg, order 5, 6 stages")},
    {ErkTable::kDormandPrince745, "ARKODE_DORMAND_PRINCE_7_4_5",
     paramDoc("Dormand-Prince, order 5, 7 stages (FSAL)")},
    {ErkTable::kVerner856, "ARKODE_VERNER_8_5_6", paramDoc("Verner, order 6, 8 stages")},
    {ErkTable::kFehlberg1378, "ARKODE_FEHLBERG_13_7_8", paramDoc("Fehlberg, order 8, 13 stages")},
}};

/// Integrator settings (docs/simulator.md explains the default, docs/performance.md the
/// cost and accuracy of each).
struct SolverOptions {
  using Scalar = double;
  SolverMethod method = SolverMethod::kAdams;
  ErkTable table = ErkTable::kCashKarp645;  ///< method erk only
  double rtol = 1e-8;                       ///< relative tolerance [-]
  double atol = 1e-9;      ///< absolute tolerance on every state [m, rad, m/s, rad/s]
  long max_steps = 20000;  ///< steps allowed per control period

  template <class Self, class V>
  static void describe(Self& s, V& v) {
    v.choice(UUVTRACK_NVP(s, method), kSolverMethodNames, "integrator of the plant");
    // Only erk has a table: CVODE scenarios dump as before.
    if (s.method == SolverMethod::kErk || V::kVisitsOptional)
      v.choice(UUVTRACK_NVP(s, table), kErkTableNames, "Butcher table of method erk");
    NumberSpec<double> rtol = positive("-", "relative tolerance", 1e-2);
    rtol.lo = 1e-14;
    rtol.lo_open = false;
    v.number(UUVTRACK_NVP(s, rtol), rtol);
    v.number(UUVTRACK_NVP(s, atol),
             positive("m, rad, m/s, rad/s", "absolute tolerance on every state", 1e-1));
    v.integer(UUVTRACK_NVP(s, max_steps),
              positive("-", "integrator steps allowed per control period", 1e8));
  }
};

/// Name of a method / table (as in scenario files).
inline const char* solverMethodName(SolverMethod m) {
  const auto* e = findEnum(kSolverMethodNames, m);
  return e ? e->name : "?";
}
inline const char* erkTableName(ErkTable t) {
  const auto* e = findEnum(kErkTableNames, t);
  return e ? e->name : "?";
}

/// The integrator Monte-Carlo studies and tuning use unless told otherwise: the cheapest
/// setting measured to keep every sample of a 100 s DLISMC run of both paper scenarios
/// within 1e-6 (m, rad) of a run at rtol 1e-12 (docs/performance.md, "Accuracy study").
inline SolverOptions fastSolverOptions(SolverOptions base = {}) {
  base.method = SolverMethod::kErk;
  base.table = ErkTable::kCashKarp645;
  base.rtol = 3e-6;
  base.atol = 3e-7;
  return base;
}

/// tau_d,i(t) = amplitude_i sin(omega_i t + phase_i) per body channel, Sec. 5.1.
struct Disturbance {
  using Scalar = double;
  Vec6 amplitude = Vec6::Zero();  ///< [N, N m]
  Vec6 omega = Vec6::Zero();      ///< [rad/s]
  Vec6 phase = Vec6::Zero();      ///< [rad]

  Vec6 evaluate(double t) const;

  template <class Self, class V>
  static void describe(Self& d, V& v) {
    v.vector(UUVTRACK_NVP(d, amplitude), magnitude("N, N m", "amplitude per body channel", 1e6));
    v.vector(UUVTRACK_NVP(d, omega), magnitude("rad/s", "angular frequency", 1e3));
    v.vector(UUVTRACK_NVP(d, phase), magnitude("rad", "phase", 1e3));
  }
};

/// The `sensors:` section: what the controller measures instead of the true state
/// (src/run/sensors.hpp applies it; docs/simulator.md, "Sensors"). The defaults change nothing.
struct SensorParams {
  using Scalar = double;
  Vec6 noise_eta = Vec6::Zero();  ///< Gaussian sigma on eta [m, rad]
  Vec6 noise_nu = Vec6::Zero();   ///< Gaussian sigma on nu [m/s, rad/s]
  Vec6 bias_eta = Vec6::Zero();   ///< constant offset on eta [m, rad]
  Vec6 bias_nu = Vec6::Zero();    ///< constant offset on nu [m/s, rad/s]
  long delay = 0;                 ///< the controller sees the state of `delay` samples ago
  double dropout = 0;             ///< probability that a sample is lost (the last one held)
  long seed = 1;                  ///< seed of the noise and the losses

  /// Any effect at all (otherwise the controller is given the true state).
  bool active() const {
    return !noise_eta.isZero(0) || !noise_nu.isZero(0) || !bias_eta.isZero(0) ||
           !bias_nu.isZero(0) || delay != 0 || dropout != 0;
  }

  template <class Self, class V>
  static void describe(Self& s, V& v) {
    v.vector(UUVTRACK_NVP(s, noise_eta), nonNegative("m, rad", "Gaussian noise sigma on eta", 1e3));
    v.vector(UUVTRACK_NVP(s, noise_nu),
             nonNegative("m/s, rad/s", "Gaussian noise sigma on nu", 1e2));
    v.vector(UUVTRACK_NVP(s, bias_eta), magnitude("m, rad", "constant bias on eta", 1e3));
    v.vector(UUVTRACK_NVP(s, bias_nu), magnitude("m/s, rad/s", "constant bias on nu", 1e2));
    v.integer(
        UUVTRACK_NVP(s, delay),
        nonNegative("samples", "the controller sees the state of this many samples ago", 1e5));
    v.number(UUVTRACK_NVP(s, dropout),
             halfOpen("-", "probability that a sample is lost (the last one is held)", 0.0, 1.0));
    v.integer(UUVTRACK_NVP(s, seed), nonNegative("-", "seed of the noise and the losses", 9e15));
  }
};

/// What the controller is given when a scenario has an `estimator:` section.
enum class EstimatorKind { kNone, kKalman };
inline constexpr EnumTable<EstimatorKind, 2> kEstimatorKindNames = {{
    {EstimatorKind::kNone, "none",
     paramDoc("the latest raw measurement of each group, held until the next arrives")},
    {EstimatorKind::kKalman, "kalman",
     paramDoc("the navigation filter's estimate (estimation/navigation_filter.hpp)")},
}};

/// The `estimator:` section: the vehicle's navigation sensors (one group each: rate and
/// noise) and what the controller sees, the raw measurements or the filter's estimate
/// (src/run/navigation.hpp; docs/simulator.md, "Estimator"). The groups' sigmas are both the
/// noise the simulated sensors add and the filter's measurement noise; the tuning keys
/// (accel_sigma, initial_sigma_*) only with kind kalman.
struct EstimatorSection {
  using Scalar = double;
  EstimatorKind kind = EstimatorKind::kNone;
  NavigationFilterParams<double> filter;

  template <class Self, class V>
  static void describe(Self& s, V& v) {
    v.choice(UUVTRACK_NVP(s, kind), kEstimatorKindNames, "what the controller is given");
    NavigationFilterParams<double>::describeSensors(s.filter, v);
    if (s.kind == EstimatorKind::kKalman || kVisitsOptional<V>)
      NavigationFilterParams<double>::describeTuning(s.filter, v);
  }
};

/// Error bounds a run must meet over the final window (summary `final_max`, largest
/// single-axis error, in the figure's unit), e.g. the paper's claims for one scenario. Used by
/// `uuvsim montecarlo` for the success rate.
using Claims = PerErrorFigure<double>;

/// The `claims:` section: one required bound per error figure, keyed by its name
/// (kErrorFigureNames). `C` is Claims or its const version.
template <class C>
struct ClaimsSection {
  using Scalar = double;
  C& claims;

  template <class Self, class V>
  static void describe(Self& s, V& v) {
    for (const ErrorFigure f : kAllErrorFigures) {
      const ErrorFigureName& n = errorFigureName(f);
      v.number(n.key, s.claims[f],
               positive(n.unit, "largest single-axis error over the final window", 1e6).require());
    }
  }
};

/// Which model the plant and the controllers use.
enum class VehicleModelKind { kPaper, kGeneral };
inline constexpr EnumTable<VehicleModelKind, 2> kVehicleModelNames = {{
    {VehicleModelKind::kPaper, "paper", paramDoc("the paper's eq. (6), Table 1 (`vehicle`)")},
    {VehicleModelKind::kGeneral, "general",
     paramDoc("Fossen's general 6-DoF model (`general_vehicle`)")},
}};

/// The thrusters the simulator takes: any count the library supports (1 to 16), each with a
/// thrust curve of up to 16 points. One instantiation at the largest size serves every
/// vehicle; the file's count is `SimThrusterSetup::count` (thruster_setup.hpp: the absent
/// ones have zero columns in B and are never sent a command).
inline constexpr int kSimMaxThrusters = 16;
inline constexpr int kSimMaxCurvePoints = 16;
using SimThrusterSetup = ThrusterSetup<double, kSimMaxThrusters, kSimMaxCurvePoints>;
using SimThrusterModel = ThrusterModelParams<double, kSimMaxCurvePoints>;

/// The `thrusters:` section of a vehicle or scenario file: the count it declares, the model
/// every thruster starts from, then the setup (the list of thrusters, each of which may
/// override any key of that model in its own `model:`, the actuated DoFs, allocation and
/// trigger). The list must give exactly `count` thrusters. `Setup`, `Model`, `Count` are
/// the types or their const versions.
template <class Setup, class Model, class Count>
struct ThrusterSection {
  using Scalar = double;
  Setup& setup;
  Model& model;
  Count& count;

  template <class Self, class V>
  static void describe(Self& s, V& v) {
    v.integer("count", s.count,
              positive("-", "thrusters `list` gives (required with it, and exactly this many)",
                       double(kSimMaxThrusters)));
    v.section("model", s.model,
              "the model every thruster starts from (a thruster's own "
              "`model:` overrides its keys)");
    v.inlined("setup", s.setup, "the thrusters, actuated DoFs, allocation and trigger");
  }
};

/// What a thruster fault does at the plant (`faults[i].kind`).
enum class FaultKind { kDead, kStuck, kFraction };
inline constexpr EnumTable<FaultKind, 3> kFaultKindNames = {{
    {FaultKind::kDead, "dead", paramDoc("gives no thrust")},
    {FaultKind::kStuck, "stuck", paramDoc("holds the thrust it gave at `from`")},
    {FaultKind::kFraction, "fraction", paramDoc("gives `fraction` x the thrust it is commanded")},
}};

/// One thruster fault of a scenario (`faults:`, vehicles with thrusters only): from time
/// `from` on, thruster `thruster` (1-based, as the vehicle's list) is dead, stuck or gives a
/// fraction of its thrust at the plant. With `told` the controller is told at `from`
/// (Controller::setThrusterHealth): dead and stuck take the thruster out of the allocation,
/// a stuck one reported with the thrust it holds, which the allocation feeds forward
/// (Controller::setThrusterStuck); fraction scales its column of B.
struct ThrusterFault {
  using Scalar = double;
  long thruster = 0;  ///< 1-based index into thrusters.list (required)
  double from = 0;    ///< [s] time the fault starts
  FaultKind kind = FaultKind::kDead;
  double fraction = 0.5;  ///< [-] kind fraction: share of the commanded thrust (required)
  bool told = true;       ///< the controller is told at `from`

  /// The health the controller is told (0 for dead and stuck).
  double health() const { return kind == FaultKind::kFraction ? fraction : 0.0; }

  template <class Self, class V>
  static void describe(Self& f, V& v) {
    v.integer(UUVTRACK_NVP(f, thruster),
              between("-", "the failing thruster, 1-based index into thrusters.list (required)",
                      1.0, double(kSimMaxThrusters))
                  .require());
    v.number(UUVTRACK_NVP(f, from), nonNegative("s", "time the fault starts", 1e6));
    v.choice(UUVTRACK_NVP(f, kind), kFaultKindNames, "what the thruster does from `from` on");
    if (f.kind == FaultKind::kFraction || kVisitsOptional<V>)
      v.number(
          UUVTRACK_NVP(f, fraction),
          between(
              "-",
              "share of the commanded thrust the thruster gives (kind fraction, required with it)",
              0.0, 1.0));
    v.flag(UUVTRACK_NVP(f, told),
           "the controller is told at `from` and allocates over the thrusters that remain "
           "(false: it goes on allocating to the failed thruster)");
  }
};

/// At most this many faults per scenario.
inline constexpr int kSimMaxFaults = 8;

/// The four controllers in the order of the paper's tables.
inline constexpr std::array<ControllerKind, 4> kAllControllers = {
    ControllerKind::kEdlismc, ControllerKind::kDlismc, ControllerKind::kPid,
    ControllerKind::kDlpid};

/// The `trigger` section of edlismc: EventTriggerParams, its thresholds only where they
/// are used (ControllerSection::gate_thresholds; a reader and the docs visit them anyway,
/// and the reader refuses them where they are not used).
template <class T>
struct TriggerSection {
  using Scalar = double;
  T& trigger;
  bool thresholds = true;

  template <class Self, class V>
  static void describe(Self& s, V& v) {
    if (s.thresholds || kVisitsOptional<V>)
      EventTriggerParams<double>::describeThresholds(s.trigger, v);
    EventTriggerParams<double>::describeTiming(s.trigger, v);
  }
};

/// How one controller appears in a scenario file, `controllers.<kind>`: the guard, then
/// the members of the kind's own law at the top of the section (`location`, `speed`, ...
/// for the ISMC kinds, `kp`, ... for PID), and the gate as `trigger` for edlismc. Period,
/// thrust limit and model are scenario-wide (control_period, thrust_limit,
/// controller_model). `P` is ControllerParams<double> or its const version.
template <class P>
struct ControllerSection {
  using Scalar = double;
  P& params;
  /// The gate reads trigger.sigma and xi (false on a vehicle whose thrusters are gated one
  /// by one: those take thrusters.sigma and xi, and a dump leaves these out).
  bool gate_thresholds = true;

  template <class Self, class V>
  static void describe(Self& s, V& v) {
    auto& p = s.params;
    v.number(UUVTRACK_NVP(p, cos_theta_min),
             halfOpen("-", "gimbal-lock guard on |cos theta|", 0.0, 1.0, true));
    const ControllerSections used = sectionsUsedBy(p.kind);
    if (used.ismc) v.inlined(UUVTRACK_NVP(p, ismc), "dual-loop ISMC, Sec. 3.2");
    using Trigger = std::conditional_t<std::is_const_v<P>, const EventTriggerParams<double>,
                                       EventTriggerParams<double>>;
    TriggerSection<Trigger> trigger{p.trigger, s.gate_thresholds};
    if (used.trigger) v.section("trigger", trigger, "event-trigger gate, eq. (39)-(41)");
    if (used.pid) v.inlined(UUVTRACK_NVP(p, pid), "PID gains");
    if (used.dlpid) v.inlined(UUVTRACK_NVP(p, dlpid), "dual-loop PID gains");
  }
};

/// The `controllers` section: one ControllerSection per kind, indexed by ControllerKind.
template <class Array>
struct ControllerSet {
  using Scalar = double;
  Array& all;
  bool gate_thresholds = true;  ///< ControllerSection::gate_thresholds

  template <class Self, class V>
  static void describe(Self& s, V& v) {
    for (ControllerKind kind : kAllControllers) {
      auto& p = s.all[static_cast<std::size_t>(kind)];
      ControllerSection<std::remove_reference_t<decltype(p)>> section{p, s.gate_thresholds};
      v.section(controllerKindName(kind), section,
                kControllerKindNames[static_cast<std::size_t>(kind)].doc);
    }
  }
};

/// `initial_state`: eta(0), nu(0) of the plant (members of Scenario, viewed as a section).
template <class Vec>
struct InitialState {
  using Scalar = double;
  Vec& eta;
  Vec& nu;

  template <class Self, class V>
  static void describe(Self& s, V& v) {
    v.vector(UUVTRACK_NVP(s, eta), magnitude("m, rad", "eta(0)", 1e6).list());
    v.vector(UUVTRACK_NVP(s, nu), magnitude("m/s, rad/s", "nu(0)", 1e2));
  }
};

/// Everything one scenario file specifies, already validated.
struct Scenario {
  using Scalar = double;
  std::string file;  ///< path it was read from
  std::string name;  ///< output folder name
  std::string description;
  double duration = 100;        ///< [s]
  double control_period = 0.1;  ///< T [s]
  int samples = 1000;           ///< duration / T
  double thrust_limit = 200;    ///< thrust limit of the plant and of every controller [N, N m]
  double cos_theta_min = 1e-3;  ///< plant gimbal-lock guard on |cos theta| [-]
  Vec6 eta0 = Vec6::Zero();     ///< [m, rad]
  Vec6 nu0 = Vec6::Zero();      ///< [m/s, rad/s]
  Disturbance disturbance;
  Current current;  ///< ocean current (none by default)
  Trajectory<double> trajectory;
  /// A vehicle file whose keys were read before this file's (path as given; empty: none).
  std::string vehicle_file;
  /// What the reader found questionable but not wrong, one line each ("key: why"): printed
  /// by `uuvsim validate` and `run` as warnings, copied to summary.json.
  std::vector<std::string> warnings;
  VehicleModelKind vehicle_model = VehicleModelKind::kPaper;
  VehicleParams<double> plant;                 ///< the simulated vehicle (`vehicle`), paper model
  VehicleParams<double> controller_model;      ///< the controllers' model (defaults to plant)
  GeneralVehicleParams<double> general_plant;  ///< `general_vehicle`, general model
  GeneralVehicleParams<double> general_controller_model;  ///< defaults to general_plant
  bool has_thrusters = false;  ///< a `thrusters:` section was given (general model only)
  /// The thrusters: count 0 until a file gives its list (no thruster is ever made up).
  SimThrusterSetup thrusters = noThrusters();
  SimThrusterModel thruster_model;  ///< `thrusters.model`: what each thruster starts from
  long thruster_count = 0;          ///< `thrusters.count` as the file declares it
  /// The plant's thrusters where they differ from `thrusters`, which stays the controllers'
  /// (and the ESC's) view: a Monte-Carlo run's drawn gains and lags. Not a file key; empty:
  /// the plant has `thrusters`.
  std::optional<SimThrusterSetup> plant_thrusters;
  std::array<ControllerParams<double>, 4> controllers;  ///< indexed by ControllerKind
  SolverOptions solver;
  bool has_claims = false;  ///< a `claims:` block was given
  Claims claims;
  bool has_sensors = false;  ///< a `sensors:` block was given
  SensorParams sensors;
  bool has_estimator = false;  ///< an `estimator:` block was given
  EstimatorSection estimator;
  /// `faults:` (thrusters only): the first fault_count entries.
  std::array<ThrusterFault, kSimMaxFaults> faults{};
  int fault_count = 0;

  const ControllerParams<double>& controller(ControllerKind kind) const {
    return controllers[static_cast<std::size_t>(kind)];
  }

  /// The thrusters the plant simulates: `plant_thrusters` when set, else `thrusters`.
  const SimThrusterSetup& plantThrusters() const {
    return plant_thrusters ? *plant_thrusters : thrusters;
  }

  static SimThrusterSetup noThrusters() {
    SimThrusterSetup s;
    s.count = 0;
    return s;
  }

  /// The file's layout, in order (the reader relies on it: vehicle before
  /// controller_model before controllers).
  template <class Self, class V>
  static void describe(Self& sc, V& v) {
    using Vec = std::conditional_t<std::is_const_v<Self>, const Vec6, Vec6>;
    using Array =
        std::conditional_t<std::is_const_v<Self>, const std::array<ControllerParams<double>, 4>,
                           std::array<ControllerParams<double>, 4>>;
    v.text(UUVTRACK_NVP(sc, name), "output folder name (letters, digits, '_', '-', '.')");
    v.text(UUVTRACK_NVP(sc, description), "free text, copied to summary.json");
    v.number(UUVTRACK_NVP(sc, duration),
             positive("s", "simulated time, a whole number of control periods", 1e6));
    v.number(UUVTRACK_NVP(sc, control_period), ControllerParams<double>::periodSpec<double>());
    v.number(UUVTRACK_NVP(sc, thrust_limit), ControllerParams<double>::thrustLimitSpec<double>());
    v.number(UUVTRACK_NVP(sc, cos_theta_min),
             halfOpen("-", "plant gimbal-lock guard on |cos theta|", 0.0, 1.0, true));
    InitialState<Vec> initial{sc.eta0, sc.nu0};
    v.section("initial_state", initial, "initial state of the plant");
    v.section(UUVTRACK_NVP(sc, disturbance), "sinusoidal disturbance force, Sec. 5.1");
    if (sc.current.type != CurrentKind::kNone || V::kVisitsOptional)
      v.section(UUVTRACK_NVP(sc, current), "ocean current in NED (the controllers are not told)");
    v.section(UUVTRACK_NVP(sc, trajectory), "the reference eta_d(t)");
    // Read first by the reader (its keys are the defaults of this file's); never dumped:
    // a dump holds the vehicle's values themselves.
    if (V::kVisitsOptional)
      v.text(UUVTRACK_NVP(sc, vehicle_file),
             "a vehicle file (vehicles/*.yaml, path relative to this file) read before this "
             "file: it may hold vehicle_model, vehicle, general_vehicle and thrusters, and "
             "this file's keys override its values");
    v.choice(UUVTRACK_NVP(sc, vehicle_model), kVehicleModelNames,
             "the model of the plant and of the controllers");
    const bool paper = sc.vehicle_model == VehicleModelKind::kPaper;
    if (paper || V::kVisitsOptional)
      v.section("vehicle", sc.plant, "the simulated vehicle, eq. (6), Table 1 (model paper)");
    if (!paper || V::kVisitsOptional)
      v.section("general_vehicle", sc.general_plant,
                "the simulated vehicle, Fossen's general model (model general)");
    using Setup =
        std::conditional_t<std::is_const_v<Self>, const SimThrusterSetup, SimThrusterSetup>;
    using Model =
        std::conditional_t<std::is_const_v<Self>, const SimThrusterModel, SimThrusterModel>;
    using Count = std::conditional_t<std::is_const_v<Self>, const long, long>;
    ThrusterSection<Setup, Model, Count> thrusters{sc.thrusters, sc.thruster_model,
                                                   sc.thruster_count};
    if (sc.has_thrusters || V::kVisitsOptional)
      v.section("thrusters", thrusters,
                "1 to 16 thrusters and their allocation (model general; replaces the "
                "per-channel thrust limit at the plant)");
    if (paper)
      v.section(UUVTRACK_NVP(sc, controller_model),
                "the controllers' model of the vehicle (each value defaults to vehicle's)");
    else
      v.section("controller_model", sc.general_controller_model,
                "the controllers' general model (each value defaults to general_vehicle's)");
    const bool per_thruster =
        sc.has_thrusters && sc.thrusters.trigger == ThrusterTrigger::kPerThruster;
    ControllerSet<Array> set{sc.controllers, !per_thruster};
    v.section("controllers", set, "controller parameters per kind");
    v.section(UUVTRACK_NVP(sc, solver), "the plant's integrator");
    using ClaimsRef = std::conditional_t<std::is_const_v<Self>, const Claims, Claims>;
    ClaimsSection<ClaimsRef> claims{sc.claims};
    if (sc.has_claims || V::kVisitsOptional)
      v.section("claims", claims, "error bounds of the final window (success criterion)");
    if (sc.has_sensors || V::kVisitsOptional)
      v.section(UUVTRACK_NVP(sc, sensors), "what the controller measures (none: the true state)");
    if (sc.has_estimator || V::kVisitsOptional)
      v.section(UUVTRACK_NVP(sc, estimator),
                "navigation sensors at their own rates, and the filter the controller sees");
    if (sc.fault_count > 0 || V::kVisitsOptional)
      v.sectionList("faults", sc.faults, sc.fault_count,
                    "thruster faults, at most 8 (vehicles with thrusters only)");
  }
};

/// A scenario that cannot be read: what() is "FILE:LINE: key 'a.b': message".
class ScenarioError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Reads and validates a scenario file. Throws ScenarioError.
Scenario loadScenario(const std::string& path);

/// Same, from YAML text; `file` is only used in messages. Every failure, including any
/// exception of yaml-cpp, becomes a ScenarioError (the fuzz target checks this).
Scenario parseScenario(const std::string& yaml_text, const std::string& file);

/// The effective configuration of `sc` as a scenario file: every described value explicit
/// (defaults and presets filled in, numbers in the shortest decimal that reads back exactly),
/// each with its unit and meaning as a comment. Reading it back gives the same Scenario.
std::string dumpScenario(const Scenario& sc);

/// The same configuration as a JSON object with the file's keys (numbers exact).
nlohmann::ordered_json dumpScenarioJson(const Scenario& sc);

/// One Markdown table of every key a scenario file may hold: path, type, unit, range,
/// default and meaning, all from the descriptions (docs/parameters.md is this output).
std::string parameterTables();

/// The message for a value outside its described range, e.g. "must be > 0" (the reader's
/// and the Python bindings').
std::string rangeMessage(const NumberSpec<double>& spec, NumberSpec<double>::Fault fault);

/// Fewest samples showing a state after t = 0 that a run's `sensors:` must be expected to
/// deliver (sensorsAgainstRun; half of them on a run shorter than twice this).
inline constexpr double kMinDeliveredSamples = 10;

/// What is wrong with `sensors` on a run of `samples` control samples, "" when nothing:
/// a delay that leaves no sample with a state after t = 0 (`field` = "sensors.delay"), or a
/// dropout p whose expected deliveries (1 - p) (samples - 1 - delay) fall below
/// kMinDeliveredSamples ("sensors.dropout"). The reader and `uuvsim montecarlo --duration`.
std::string sensorsAgainstRun(const SensorParams& sensors, long samples, std::string& field);

/// Largest magnitude accepted for any number in a scenario file (gains included); fields
/// with a physical meaning have tighter ranges (docs/simulator.md, "Ranges").
inline constexpr double kMaxMagnitude = 1e12;

}  // namespace uuvtrack::sim
