#include "run/sim_controller.hpp"

#include <cmath>
#include <type_traits>
#include <utility>

#include "run/kind_controller.hpp"
#include "uuvtrack/control/thruster_controller.hpp"

namespace uuvtrack::sim {

namespace {

/// A kind chosen at run time on six force channels: KindController<double>. The paper's
/// model for every kind, and PID / DLPID on any vehicle without thrusters (they need no model).
class KindModelController final : public SimController {
 public:
  explicit KindModelController(const ControllerParams<double>& p) : c_(p) {}
  const Vec6& update(double t, const Vec6& eta, const Vec6& nu,
                     const Reference<double>& ref) override {
    return c_.update(t, eta, nu, ref);
  }
  const ControllerStatus<double>& status() const override { return c_.status(); }

 private:
  KindController<double> c_;
};

/// The ISMC kinds on the general model, six force channels: GeneralModel in the speed loop
/// behind the six-channel output (as on the paper's model).
class GeneralModelController final : public SimController {
 public:
  using Law = DualLoopIsmc<double, GeneralModel<double>>;
  GeneralModelController(const ControllerParams<double>& p, const GeneralVehicleParams<double>& m)
      : c_(p, {}, p.kind == ControllerKind::kEdlismc, GeneralModel<double>(m),
           ClipActuation<double>(p.tau_max)) {}
  const Vec6& update(double t, const Vec6& eta, const Vec6& nu,
                     const Reference<double>& ref) override {
    return c_.update(t, eta, nu, ref);
  }
  const ControllerStatus<double>& status() const override { return c_.status(); }

 private:
  Controller<Law, ForceOutput<double>> c_;
};

/// The general model with thrusters: the kind's law in front of the thrusters.
template <class Law>
class ThrusterVehicleController final : public SimController {
 public:
  using Built = ThrusterController<Law, kSimMaxThrusters, kSimMaxCurvePoints>;
  explicit ThrusterVehicleController(Built c) : c_(std::move(c)) {}
  const Vec6& update(double t, const Vec6& eta, const Vec6& nu,
                     const Reference<double>& ref) override {
    c_.update(t, eta, nu, ref);
    return c_.outputStatus().tau_sent;
  }
  const ControllerStatus<double>& status() const override { return c_.status(); }
  std::array<bool, 6> lawClipped() const override {
    if constexpr (std::is_same_v<Law, ThrusterIsmc<double, kSimMaxThrusters>>) {
      const auto& speed = c_.law().speed();
      std::array<bool, 6> clip{};
      for (int j = 0; j < 6; ++j)
        clip[static_cast<std::size_t>(j)] =
            std::abs(speed.tauUnclipped()(j)) >= speed.actuation().tauMax();
      return clip;
    } else {
      return c_.status().saturated;  // Pid, DualLoopPid: clipThrust at tau_max only
    }
  }
  const SimThrusterStatus* thrusters() const override { return &c_.outputStatus(); }
  bool setThrusterHealth(int i, double fraction) override {
    return c_.setThrusterHealth(i, fraction);
  }
  bool setThrusterStuck(int i, double thrust) override { return c_.setThrusterStuck(i, thrust); }

 private:
  Built c_;
};

template <class Law>
std::unique_ptr<SimController> withThrusters(const ControllerParams<double>& p,
                                             const SimThrusterSetup& setup) {
  using Built = typename ThrusterVehicleController<Law>::Built;
  return std::make_unique<ThrusterVehicleController<Law>>(
      Built(p, setup, p.kind == ControllerKind::kEdlismc));
}

}  // namespace

std::unique_ptr<SimController> makeController(const Scenario& sc, ControllerKind kind) {
  const ControllerParams<double>& p = sc.controller(kind);
  const bool ismc = kind == ControllerKind::kEdlismc || kind == ControllerKind::kDlismc;
  if (sc.vehicle_model == VehicleModelKind::kPaper || (!sc.has_thrusters && !ismc))
    return std::make_unique<KindModelController>(p);
  if (!sc.has_thrusters)
    return std::make_unique<GeneralModelController>(p, sc.general_controller_model);
  if (kind == ControllerKind::kPid) return withThrusters<Pid<double>>(p, sc.thrusters);
  if (kind == ControllerKind::kDlpid) return withThrusters<DualLoopPid<double>>(p, sc.thrusters);
  using Law = ThrusterIsmc<double, kSimMaxThrusters>;
  return std::make_unique<ThrusterVehicleController<Law>>(makeThrusterIsmc(
      p, sc.general_controller_model, sc.thrusters, kind == ControllerKind::kEdlismc));
}

}  // namespace uuvtrack::sim
