#pragma once
/// \file
/// The thrusters of one vehicle as a scenario or vehicle file gives them: geometry (N
/// thrusters), one thruster model shared by all (K-point thrust curve, dead band, limits,
/// spin-up lag), the allocation's saturation method, and what the event trigger watches
/// (each thruster's command, or the six generalised forces before allocation). The
/// controller side (ThrusterController) and the plant side (the simulator) both read it.
#include "uuvtrack/allocation/allocator.hpp"
#include "uuvtrack/allocation/thruster_config.hpp"
#include "uuvtrack/allocation/thruster_model.hpp"
#include "uuvtrack/core/describe.hpp"
#include "uuvtrack/core/validation.hpp"

namespace uuvtrack {

/// Which channels the event trigger gates when a vehicle has thrusters.
enum class ThrusterTrigger : unsigned char {
  kPerThruster = 0,  ///< one channel per thruster: what goes on the bus (N channels)
  kPerDof = 1,       ///< the six generalised forces, allocated after the gate
};

/// Scenario-file names of ThrusterTrigger.
inline constexpr EnumTable<ThrusterTrigger, 2> kThrusterTriggerNames = {{
    {ThrusterTrigger::kPerThruster, "per_thruster",
     paramDoc("one gate channel per thruster command")},
    {ThrusterTrigger::kPerDof, "per_dof", paramDoc("the six generalised forces, then allocation")},
}};

/// N thrusters with a K-point thrust curve.
template <class Scalar_, int N_, int K_>
struct ThrusterSetup {
  using Scalar = Scalar_;
  static constexpr int N = N_;
  static constexpr int K = K_;
  using VecN = Eigen::Matrix<Scalar, N, 1>;

  ThrusterConfig<Scalar, N> geometry;       ///< positions and directions, B = matrix()
  ThrusterModelParams<Scalar, K> thruster;  ///< every thruster's model (curve, limits, lag)
  SaturationMethod allocation = SaturationMethod::kScale;   ///< how limits are met
  ThrusterTrigger trigger = ThrusterTrigger::kPerThruster;  ///< what the event trigger gates
  /// Per-thruster gate thresholds (trigger per_thruster): an event when
  /// |u_i - u_held,i| >= sigma |u_i| + xi, the rule of eq. (39) on each thruster's thrust.
  Scalar sigma = Scalar(0.1);  ///< relative threshold [-]
  Scalar xi = Scalar(1);       ///< absolute threshold [N]

  /// Unit allocation weights (every thruster costs the same).
  Allocator<Scalar, N> allocator() const {
    const VecN ones = VecN::Ones();
    return Allocator<Scalar, N>(geometry.matrix(), ones, ones * thruster.forward_limit,
                                ones * thruster.reverse_limit);
  }

  template <class Self, class V>
  static void describe(Self& s, V& v) {
    v.section(UUVTRACK_NVP(s, geometry), "position and thrust direction of each thruster");
    v.section("model", s.thruster, "the thruster model every thruster shares");
    v.choice(UUVTRACK_NVP(s, allocation), kSaturationMethodNames,
             "how the allocation meets the thrust limits (allocation/allocator.hpp)");
    v.choice(UUVTRACK_NVP(s, trigger), kThrusterTriggerNames,
             "what the event trigger gates (edlismc)");
    v.number(UUVTRACK_NVP(s, sigma),
             halfOpen("-", "per-thruster relative trigger threshold", Scalar(0), Scalar(1), true));
    v.number(UUVTRACK_NVP(s, xi),
             nonNegative("N", "per-thruster absolute trigger threshold", Scalar(1e6)));
  }
};

/// Every field in range, the geometry's directions non-zero, the curve increasing, and B of
/// rank 6 (reported on "geometry").
template <class Scalar, int N, int K>
inline ValidationResult validate(const ThrusterSetup<Scalar, N, K>& s) {
  const ValidationResult fields = validateFields(s);
  if (!fields.ok) return fields;
  // The per-element checks name the element by index: report it at its own path.
  auto at = [](const char* section, const ValidationResult& inner) {
    ValidationResult r = inner;
    detail::FieldPath path;
    path.push(section);
    if (inner.index >= 0 && inner.index < 16) path.push(kIndexedNames[inner.index]);
    path.write(inner.field, r.field);
    r.index = -1;
    return r;
  };
  if (const ValidationResult g = validate(s.geometry); !g.ok) return at("geometry", g);
  if (const ValidationResult m = validate(s.thruster); !m.ok) return at("model", m);
  if (!s.allocator().ok())
    return ValidationResult::failure("geometry",
                                     "the thrusters cannot produce all six forces (B of rank < 6)");
  return ValidationResult::success();
}

}  // namespace uuvtrack
