#include "run/sim_controller.hpp"

#include "run/kind_controller.hpp"
#include "uuvtrack/control/thruster_controller.hpp"

namespace uuvtrack::sim {

namespace {

/// The paper's model: the kind chosen at run time, KindController<double>.
class PaperModelController final : public SimController {
 public:
  explicit PaperModelController(const ControllerParams<double>& p) : c_(p) {}
  const Vec6& update(double t, const Vec6& eta, const Vec6& nu,
                     const Reference<double>& ref) override {
    return c_.update(t, eta, nu, ref);
  }
  const ControllerStatus<double>& status() const override { return c_.status(); }

 private:
  KindController<double> c_;
};

/// The general model, six force channels: the ISMC kinds with GeneralModel in the speed
/// loop behind the six-channel output (as on the paper's model); PID and DLPID need no
/// model (KindController).
class GeneralModelController final : public SimController {
 public:
  using Law = DualLoopIsmc<double, GeneralModel<double>>;
  GeneralModelController(const ControllerParams<double>& p, const GeneralVehicleParams<double>& m)
      : ismc_(isIsmc(p.kind)),
        law_(p, {}, p.kind == ControllerKind::kEdlismc, GeneralModel<double>(m),
             ClipActuation<double>(p.tau_max)),
        other_(p) {}
  const Vec6& update(double t, const Vec6& eta, const Vec6& nu,
                     const Reference<double>& ref) override {
    return ismc_ ? law_.update(t, eta, nu, ref) : other_.update(t, eta, nu, ref);
  }
  const ControllerStatus<double>& status() const override {
    return ismc_ ? law_.status() : other_.status();
  }

 private:
  static bool isIsmc(ControllerKind kind) {
    return kind == ControllerKind::kEdlismc || kind == ControllerKind::kDlismc;
  }
  bool ismc_;
  Controller<Law, ForceOutput<double>> law_;
  KindController<double> other_;
};

/// The general model with thrusters: the kind's law in front of the thrusters.
template <class Law>
class ThrusterVehicleController final : public SimController {
 public:
  template <class... LawArgs>
  ThrusterVehicleController(const ControllerParams<double>& p, const SimThrusterSetup& setup,
                            const LawArgs&... law_args)
      : c_(p, setup, p.kind == ControllerKind::kEdlismc, law_args...) {}
  const Vec6& update(double t, const Vec6& eta, const Vec6& nu,
                     const Reference<double>& ref) override {
    c_.update(t, eta, nu, ref);
    return c_.outputStatus().tau_sent;
  }
  const ControllerStatus<double>& status() const override { return c_.status(); }
  const SimThrusterStatus* thrusters() const override { return &c_.outputStatus(); }

 private:
  ThrusterController<Law, kSimThrusters, kSimCurvePoints> c_;
};

}  // namespace

std::unique_ptr<SimController> makeController(const Scenario& sc, ControllerKind kind) {
  const ControllerParams<double>& p = sc.controller(kind);
  if (sc.vehicle_model == VehicleModelKind::kPaper)
    return std::make_unique<PaperModelController>(p);
  if (!sc.has_thrusters)
    return std::make_unique<GeneralModelController>(p, sc.general_controller_model);
  switch (kind) {
    case ControllerKind::kPid:
      return std::make_unique<ThrusterVehicleController<Pid<double>>>(p, sc.thrusters);
    case ControllerKind::kDlpid:
      return std::make_unique<ThrusterVehicleController<DualLoopPid<double>>>(p, sc.thrusters);
    case ControllerKind::kEdlismc:
    case ControllerKind::kDlismc:
      break;
  }
  using Law = ThrusterIsmc<double, kSimThrusters>;
  return std::make_unique<ThrusterVehicleController<Law>>(
      p, sc.thrusters, GeneralModel<double>(sc.general_controller_model),
      AllocatedActuation<double, kSimThrusters>(sc.thrusters.allocator(), p.tau_max,
                                                sc.thrusters.allocation));
}

}  // namespace uuvtrack::sim
