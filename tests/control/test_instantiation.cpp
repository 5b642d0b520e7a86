// Explicit instantiation of every controller class for float and double, so that every
// member compiles under the project's warning flags.
#include "run/kind_controller.hpp"
#include "uuvtrack/control/controller.hpp"
#include "uuvtrack/control/static_controller.hpp"
#include "uuvtrack/control/thruster_controller.hpp"
#include "uuvtrack/guidance/trajectory.hpp"
#include "uuvtrack/guidance/waypoints.hpp"

namespace uuvtrack {
namespace sim {
template class KindController<float>;
template class KindController<double>;
}  // namespace sim
template class EventTriggerGate<float, 6>;
template class EventTriggerGate<double, 6>;
template class EventTriggerGate<float, 1>;
template class EventTriggerGate<double, 3>;
template class LocationLoop<float>;
template class LocationLoop<double>;
template class SpeedLoop<float>;
template class SpeedLoop<double>;
template class DualLoopIsmc<float>;
template class DualLoopIsmc<double>;
template class Pid<float>;
template class Pid<double>;
template class DualLoopPid<float>;
template class DualLoopPid<double>;
template class ControllerBase<DualLoopIsmc<float>, float>;
template class ControllerBase<DualLoopIsmc<double>, double>;
template class ControllerBase<Pid<float>, float>;
template class ControllerBase<Pid<double>, double>;
template class ControllerBase<DualLoopPid<float>, float>;
template class ControllerBase<DualLoopPid<double>, double>;
template class Controller<DualLoopIsmc<float>, ForceOutput<float>>;
template class Controller<DualLoopIsmc<double>, ForceOutput<double>>;
template class Controller<Pid<float>, ForceOutput<float>>;
template class Controller<Pid<double>, ForceOutput<double>>;
template class Controller<DualLoopPid<float>, ForceOutput<float>>;
template class Controller<DualLoopPid<double>, ForceOutput<double>>;
template class ForceOutput<float>;
template class ForceOutput<double>;
template class ThrusterOutput<float, 8, 14>;
template class ThrusterOutput<double, 6, 3>;
template class AllocatedActuation<float, 8>;
template class Controller<ThrusterIsmc<float, 8>, ThrusterOutput<float, 8, 14>>;
template class Controller<ThrusterIsmc<double, 6>, ThrusterOutput<double, 6, 3>>;
template class Controller<Pid<float>, ThrusterOutput<float, 8, 14>>;
template class StaticController<float, ControllerKind::kEdlismc>;
template class StaticController<double, ControllerKind::kEdlismc>;
template class StaticController<float, ControllerKind::kDlismc>;
template class StaticController<double, ControllerKind::kDlismc>;
template class StaticController<float, ControllerKind::kPid>;
template class StaticController<double, ControllerKind::kPid>;
template class StaticController<float, ControllerKind::kDlpid>;
template class StaticController<double, ControllerKind::kDlpid>;
// A controller whose gates compile one trigger rule (a firmware image's choice).
template class StaticController<float, ControllerKind::kEdlismc,
                                kTriggerRules<TriggerPolicy::kFiltered>>;
template class Controller<ThrusterIsmc<float, 8>,
                          ThrusterOutput<float, 8, 14, kTriggerRules<TriggerPolicy::kConfirmed>>>;
template ValidationResult validate<float>(const ControllerParams<float>&);
template ValidationResult validate<double>(const ControllerParams<double>&);
template ControllerParams<float> defaultControllerParams<float>(ControllerKind);
template ControllerParams<double> defaultControllerParams<double>(ControllerKind);
template ControllerParams<float> table2ControllerParams<float>();
template ControllerParams<double> table2ControllerParams<double>();
// The waypoint reference (guidance/waypoints.hpp), in the firmware's float and a small
// capacity as well as the simulator's; validate() walks its description.
template struct WaypointParams<float, 4>;
template struct WaypointParams<double, kTrajectoryWaypoints>;
template ValidationResult validate<float, 4>(const WaypointParams<float, 4>&);
template ValidationResult validate<double, kTrajectoryWaypoints>(
    const WaypointParams<double, kTrajectoryWaypoints>&);
template struct Trajectory<float>;
template ValidationResult validate<float>(const Trajectory<float>&);
}  // namespace uuvtrack
