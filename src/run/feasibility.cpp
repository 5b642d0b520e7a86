#include "run/feasibility.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "uuvtrack/dynamics/general_model.hpp"

namespace uuvtrack::sim {

namespace {
constexpr const auto& kThrustChannel = kThrustChannelNames;
constexpr const char* kChannelUnit[6] = {"N", "N", "N", "N m", "N m", "N m"};
}  // namespace

namespace {

/// The model with the current: the bias at the relative velocity nu_d - [R^T v_c; 0] (the
/// damping and added-mass terms feel the water; evaluating the whole bias there is the
/// approximation of this check, docs/simulator.md).
template <class VehicleModel>
struct InCurrent {
  const VehicleModel& model;
  const CurrentField& current;
  double t = 0;
  const Matrix6<double>& M() const { return model.M(); }
  Vec6 bias(const Vec6& eta, const Vec6& nu) const {
    if (!current.active()) return model.bias(eta, nu);
    Vector3<double> v, v_dot;
    current.velocity(t, v, v_dot);
    Vec6 nu_r = nu;
    nu_r.head<3>() -= Rzyx(eta(3), eta(4), eta(5)).transpose() * v;
    return model.bias(eta, nu_r);
  }
  Vec6 actuationInverse(const Vec6& f) const { return model.actuationInverse(f); }
};

/// The force each channel can produce on its own: the thrust limit, or with thrusters the
/// smaller of the largest +e_j and -e_j forces the allocation (scaling) reaches.
Vec6 availableForce(const Scenario& sc) {
  if (!sc.has_thrusters) return Vec6::Constant(sc.thrust_limit);
  const auto alloc = sc.thrusters.allocator();
  Vec6 out;
  for (int j = 0; j < 6; ++j) {
    double reach = sc.thrust_limit;
    for (double sign : {1.0, -1.0}) {
      Vec6 e = Vec6::Zero();
      e(j) = sign * 1e6;
      const auto r = alloc.allocate(e, SaturationMethod::kScale);
      reach = std::min(reach, std::abs(r.achieved(j)));
    }
    out(j) = reach;
  }
  return out;
}

template <class VehicleModel>
std::vector<FeasibilityExcess> checkWith(const VehicleModel& model, const Scenario& sc) {
  const CurrentField current(sc.current, sc.control_period, sc.duration);
  InCurrent<VehicleModel> in_current{model, current};
  // The reference is sampled at t; the current at the same t (the check walks t in order).
  const auto reference = [&sc, &in_current](double t) {
    in_current.t = t;
    return sc.trajectory.evaluate(t);
  };
  return checkFeasibility(in_current, reference, sc.disturbance.amplitude.cwiseAbs(),
                          availableForce(sc), sc.duration, sc.control_period);
}

}  // namespace

std::vector<FeasibilityExcess> checkFeasibility(const Scenario& sc) {
  std::vector<FeasibilityExcess> all = sc.vehicle_model == VehicleModelKind::kGeneral
                                           ? checkWith(GeneralModel<double>(sc.general_plant), sc)
                                           : checkWith(Model<double>(sc.plant), sc);
  // A passive DoF asks no force of the thrusters: the vehicle's restoring forces answer it
  // (the reader already refuses a reference that moves it).
  std::vector<FeasibilityExcess> actuated;
  for (const FeasibilityExcess& e : all)
    if (!sc.has_thrusters || sc.thrusters.actuated[e.channel]) actuated.push_back(e);
  return actuated;
}

std::string feasibilityMessage(const FeasibilityExcess& e) {
  const auto i = static_cast<std::size_t>(e.channel);
  char buf[320];
  std::snprintf(buf, sizeof buf,
                "reference needs more than the available force on %s from t = %g s: required "
                "%.4g %s against %.4g %s available (largest %.4g %s at t = %g s)",
                kThrustChannel[i], e.time, e.required, kChannelUnit[i], e.available,
                kChannelUnit[i], e.worst, kChannelUnit[i], e.worst_time);
  return buf;
}

std::vector<DisturbanceRejection> disturbanceRejection(const Scenario& sc) {
  const bool general = sc.vehicle_model == VehicleModelKind::kGeneral;
  const Matrix6<double> M_general =
      general ? GeneralModel<double>(sc.general_controller_model).M() : Matrix6<double>::Zero();
  std::vector<DisturbanceRejection> out;
  for (ControllerKind kind : {ControllerKind::kEdlismc, ControllerKind::kDlismc}) {
    const ControllerParams<double>& p = sc.controller(kind);
    const Matrix6<double> M = general ? M_general : Matrix6<double>(Model<double>(p.model).M());
    const auto& speed = p.ismc.speed;
    const auto& location = p.ismc.location;
    for (int j = 0; j < 6; ++j) {
      if (sc.has_thrusters && !sc.thrusters.actuated[j]) continue;
      DisturbanceRejection r;
      r.kind = kind;
      r.channel = j;
      r.speed = M(j, j) * speed.eps(j) / speed.alpha1(j);
      r.speed_gain = M(j, j) * speed.alpha2(j) / speed.alpha1(j);
      r.location_authority = location.eps(j) / location.alpha1(j);
      r.location_rate = location.alpha2(j) / location.alpha1(j);
      r.location = r.speed_gain * r.location_authority;
      r.disturbance = std::abs(sc.disturbance.amplitude(j));
      out.push_back(r);
    }
  }
  return out;
}

std::string disturbanceRejectionMessage(const DisturbanceRejection& r) {
  const auto i = static_cast<std::size_t>(r.channel);
  char buf[480];
  std::snprintf(buf, sizeof buf,
                "%s rejects at most %.4g %s of constant disturbance on %s with no steady error "
                "(%.4g from the speed loop's sliding term, eq. (50), %.4g from the location "
                "loop's), less than the amplitude %.4g %s; held at that amplitude the pose "
                "error would settle near %.3g (docs/equations.md C-6a)",
                controllerKindName(r.kind), r.rejected(), kChannelUnit[i], kThrustChannel[i],
                r.speed, r.location, r.disturbance, kChannelUnit[i], r.poseError(r.disturbance));
  return buf;
}

}  // namespace uuvtrack::sim
