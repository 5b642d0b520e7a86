#pragma once
/// \file
/// A control law in front of N thrusters: Controller<Law, ThrusterOutput> (the law's
/// generalised force allocated to thrust commands, the event trigger per thruster or per
/// DoF). For the ISMC kinds the law itself already sees the achieved force B u
/// (AllocatedActuation), so its anti-windup holds the integrals that the thrusters cannot
/// follow. Fixed size, no heap, no virtual.
#include "uuvtrack/allocation/thruster_setup.hpp"
#include "uuvtrack/control/actuation.hpp"
#include "uuvtrack/control/controller.hpp"
#include "uuvtrack/control/controller_params.hpp"
#include "uuvtrack/control/dual_loop_ismc.hpp"
#include "uuvtrack/control/thruster_output.hpp"
#include "uuvtrack/dynamics/general_model.hpp"

namespace uuvtrack {

/// The ISMC law of a thruster vehicle: Fossen's general model in the speed loop and the
/// achieved force of the allocation in its anti-windup.
template <class Scalar, int N>
using ThrusterIsmc = DualLoopIsmc<Scalar, GeneralModel<Scalar>, AllocatedActuation<Scalar, N>>;

/// Law (ThrusterIsmc, Pid or DualLoopPid) in front of N thrusters with a K-point thrust
/// curve, its gates compiling the trigger rules `Rules` (every rule by default). Built as
/// Controller's: (params, setup, event_triggered, law arguments after params).
template <class Law, int N, int K, TriggerRuleSet Rules = kAllTriggerRules>
using ThrusterController = Controller<Law, ThrusterOutput<typename Law::Scalar, N, K, Rules>>;

/// The EDLISMC (or, event_triggered false, DLISMC) of a thruster vehicle: ThrusterIsmc on
/// the controller's general model `model`, with the setup's allocation in its actuation.
template <class Scalar, int N, int K, TriggerRuleSet Rules = kAllTriggerRules>
inline ThrusterController<ThrusterIsmc<Scalar, N>, N, K, Rules> makeThrusterIsmc(
    const ControllerParams<Scalar>& params, const GeneralVehicleParams<Scalar>& model,
    const ThrusterSetup<Scalar, N, K>& setup, bool event_triggered) {
  return ThrusterController<ThrusterIsmc<Scalar, N>, N, K, Rules>(
      params, setup, event_triggered, GeneralModel<Scalar>(model),
      AllocatedActuation<Scalar, N>(setup.allocator(), params.tau_max, setup.allocation));
}

}  // namespace uuvtrack
