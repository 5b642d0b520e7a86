// The random part of a Monte-Carlo run: the generators seeded by (seed, run, stream),
// the draws of one run, and the scenario and sensors they perturb (docs/reliability.md,
// "Perturbation sets").
#include <cmath>
#include <cstdint>
#include <cstdlib>

#include "studies/montecarlo.hpp"

namespace uuvtrack::sim {

namespace {

std::uint64_t mix(std::uint64_t z) {
  z = (z ^ (z >> 30U)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27U)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31U);
}

}  // namespace

SplitMix64 runGenerator(std::uint64_t seed, std::uint64_t run, std::uint64_t stream) {
  return SplitMix64(mix(mix(mix(seed) ^ run) ^ (stream * 0x632be59bd9b4e019ULL)));
}

RunDraws drawRun(const MonteCarloConfig& c, int run, const Scenario& base) {
  return drawRun(c, run, base.vehicle_model, base.has_thrusters ? base.thrusters.count : 0);
}

RunDraws drawRun(const MonteCarloConfig& c, int run, VehicleModelKind model, int thrusters) {
  SplitMix64 g = runGenerator(c.seed, static_cast<std::uint64_t>(run), 0);
  RunDraws d;
  const double lo = 1 - c.param_spread, hi = 1 + c.param_spread;
  for (double* f : {&d.m0, &d.Ixx, &d.Iyy, &d.Izz, &d.dt1, &d.dt2, &d.d1, &d.d2})
    *f = g.uniform(lo, hi);
  d.disturbance = std::exp(g.uniform(std::log(c.disturbance_min), std::log(c.disturbance_max)));
  for (int i = 0; i < 6; ++i) {
    const double a = c.offset_eta[i < 3 ? 0 : 1];
    d.eta_offset(i) = g.uniform(-a, a);
  }
  for (int i = 0; i < 6; ++i) {
    const double a = c.offset_nu[i < 3 ? 0 : 1];
    d.nu_offset(i) = g.uniform(-a, a);
  }
  if (model == VehicleModelKind::kGeneral) {
    // A stream of its own: the draws above are the paper model's, bit for bit.
    SplitMix64 h = runGenerator(c.seed, static_cast<std::uint64_t>(run), 9);
    d.general = true;
    for (int i = 0; i < 6; ++i) d.added_mass(i) = h.uniform(lo, hi);
    const double a = c.cg_cb_offset;
    for (int i = 0; i < 3; ++i) d.cg_offset(i) = h.uniform(-a, a);
    for (int i = 0; i < 3; ++i) d.cb_offset(i) = h.uniform(-a, a);
  }
  if (thrusters > 0) {
    // Stream 10: the body's draws above do not depend on the thrusters.
    SplitMix64 h = runGenerator(c.seed, static_cast<std::uint64_t>(run), 10);
    const auto n = static_cast<std::size_t>(thrusters);
    const double s = c.thruster_gain_spread;
    d.thruster_gain.resize(n);
    d.thruster_lag.resize(n);
    for (double& gain : d.thruster_gain) gain = h.uniform(1 - s, 1 + s);
    for (double& lag : d.thruster_lag) lag = h.uniform(0, c.thruster_lag_max);
  }
  return d;
}

namespace {

/// The general model's perturbation (docs/reliability.md, "Perturbation sets").
void perturbGeneral(GeneralVehicleParams<double>& p, const RunDraws& d) {
  p.m *= d.m0;  // W and B kept: the trim of weight and buoyancy is not drawn
  p.Ix *= d.Ixx;
  p.Iy *= d.Iyy;
  p.Iz *= d.Izz;
  for (int i = 0; i < 3; ++i) {
    p.quadratic_damping(i) *= d.dt1;
    p.linear_damping(i) *= d.dt2;
    p.quadratic_damping(i + 3) *= d.d1;
    p.linear_damping(i + 3) *= d.d2;
  }
  // M_A' = F M_A F, F = diag(sqrt(f)): symmetric, and definite when M_A is.
  const Vec6 f = d.added_mass.cwiseSqrt();
  p.added_mass.set(f.asDiagonal() * p.added_mass.matrix() * f.asDiagonal());
  p.xg += d.cg_offset(0);
  p.yg += d.cg_offset(1);
  p.zg += d.cg_offset(2);
  p.xb += d.cb_offset(0);
  p.yb += d.cb_offset(1);
  p.zb += d.cb_offset(2);
}

/// The plant's thrusters of a run: thruster i's curve thrusts and limits x g_i (the dead
/// band and commands kept: the same ESC command gives g_i times the thrust), its time
/// constant + lag_i (docs/reliability.md, "Perturbation sets").
SimThrusterSetup perturbThrusters(SimThrusterSetup s, const RunDraws& d) {
  for (int i = 0; i < s.count && static_cast<std::size_t>(i) < d.thruster_gain.size(); ++i) {
    SimThrusterModel& m = s[i].model;
    const double g = d.thruster_gain[static_cast<std::size_t>(i)];
    for (int k = 0; k < m.points; ++k) m.curve[static_cast<std::size_t>(k)].thrust *= g;
    m.forward_limit *= g;
    m.reverse_limit *= g;
    m.time_constant += d.thruster_lag[static_cast<std::size_t>(i)];
  }
  return s;
}

}  // namespace

Scenario perturbedScenario(const Scenario& base, const MonteCarloConfig& c, const RunDraws& d) {
  Scenario sc = base;
  if (sc.vehicle_model == VehicleModelKind::kGeneral) perturbGeneral(sc.general_plant, d);
  if (sc.has_thrusters && !d.thruster_gain.empty())
    sc.plant_thrusters = perturbThrusters(sc.thrusters, d);
  VehicleParams<double>& p = sc.plant;
  p.m0 *= d.m0;
  // The gyroscopic coefficients Ip, Iq, Ir are the inertias (Table 1): scaled with them.
  p.Ixx *= d.Ixx;
  p.Ip *= d.Ixx;
  p.Iyy *= d.Iyy;
  p.Iq *= d.Iyy;
  p.Izz *= d.Izz;
  p.Ir *= d.Izz;
  p.dt1 *= d.dt1;
  p.dt2 *= d.dt2;
  p.d1 *= d.d1;
  p.d2 *= d.d2;
  sc.disturbance.amplitude *= d.disturbance;
  sc.thrust_limit *= c.thrust_limit_scale;
  sc.eta0 += d.eta_offset;
  sc.nu0 += d.nu_offset;
  if (c.fast_solver) sc.solver = fastSolverOptions(sc.solver);
  if (c.duration > 0) {
    sc.duration = c.duration;
    sc.samples = static_cast<int>(std::lround(c.duration / sc.control_period));
  }
  return sc;
}

SensorParams monteCarloSensors(const SensorParams& scenario, const MonteCarloConfig& c) {
  SensorParams p = scenario;
  for (int i = 0; i < 6; ++i) {
    p.noise_eta(i) = c.noise_eta[i < 3 ? 0 : 1];
    p.noise_nu(i) = c.noise_nu[i < 3 ? 0 : 1];
  }
  return p;
}

}  // namespace uuvtrack::sim
