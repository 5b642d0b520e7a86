#pragma once
/// \file
/// The thrusters of one vehicle as a scenario or vehicle file gives them: a list of at most
/// N thrusters (`count` of them present), each with its position, thrust direction and own
/// model (thrust curve of at most K points, dead band, limits, spin-up lag, reversed
/// propeller); the degrees of freedom they actuate (the others are passive: left to the
/// vehicle's restoring moments and damping); the allocation's saturation method; and what
/// the event trigger watches (each thruster's command, or the six generalised forces before
/// allocation) with the per-thruster thresholds. The controller side (ThrusterOutput,
/// AllocatedActuation) and the plant side (the simulator) both read it.
///
/// A firmware image sets N to its vehicle's count (count = N). A host that reads vehicles of
/// any count at run time (the simulator) instantiates N = 16 and sets `count`: thrusters
/// count..N-1 are absent, with zero columns in B, so the allocation gives them no thrust
/// and ThrusterOutput sends them nothing.
#include <array>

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

/// One thruster: where it is, where it pushes, and its own model.
/// Members are documented in describe() (docs/parameters.md).
template <class Scalar_, int K_>
struct Thruster {
  using Scalar = Scalar_;
  ThrusterGeometry<Scalar> geometry;
  ThrusterModelParams<Scalar, K_> model;

  template <class Self, class V>
  static void describe(Self& t, V& v) {
    v.inlined(UUVTRACK_NVP(t, geometry), "position and thrust direction");
    v.section(UUVTRACK_NVP(t, model),
              "this thruster's model: curve, dead band, limits, lag, reversed");
  }
};

/// The degrees of freedom the thrusters act on, by name (x y z phi theta psi: surge, sway,
/// heave, roll, pitch, yaw forces). A passive one is left to the vehicle: the allocation
/// does not try to produce its force and the controller does not track it.
struct ActuatedDofs {
  using Scalar = double;  // no numbers; the describe() visitors need a Scalar
  std::array<bool, 6> dof = {true, true, true, true, true, true};

  bool all() const {
    for (bool b : dof)
      if (!b) return false;
    return true;
  }
  bool operator[](int j) const { return dof[static_cast<std::size_t>(j)]; }

  template <class Self, class V>
  static void describe(Self& a, V& v) {
    v.flag("x", a.dof[0], "surge force X is actuated");
    v.flag("y", a.dof[1], "sway force Y is actuated");
    v.flag("z", a.dof[2], "heave force Z is actuated");
    v.flag("phi", a.dof[3], "roll moment K is actuated");
    v.flag("theta", a.dof[4], "pitch moment M is actuated");
    v.flag("psi", a.dof[5], "yaw moment N is actuated");
  }
};

/// At most N thrusters (count of them present) with thrust curves of at most K points.
/// Members are documented in describe() (docs/parameters.md).
template <class Scalar_, int N_, int K_>
struct ThrusterSetup {
  using Scalar = Scalar_;
  static constexpr int N = N_;
  static constexpr int K = K_;
  static_assert(N >= 1 && N <= 16, "1 to 16 thrusters");
  using VecN = Eigen::Matrix<Scalar, N, 1>;
  using MatB = Eigen::Matrix<Scalar, 6, N>;

  std::array<Thruster<Scalar, K>, N> thrusters{};
  int count = N;  ///< the list's length: thrusters[0 .. count-1] are present
  ActuatedDofs actuated;
  SaturationMethod allocation = SaturationMethod::kScale;
  ThrusterTrigger trigger = ThrusterTrigger::kPerThruster;
  Scalar sigma = Scalar(0.1);
  Scalar xi = Scalar(1);

  Thruster<Scalar, K>& operator[](int i) { return thrusters[static_cast<std::size_t>(i)]; }
  const Thruster<Scalar, K>& operator[](int i) const {
    return thrusters[static_cast<std::size_t>(i)];
  }

  /// The positions and directions of the N thrusters (absent ones as they are stored).
  ThrusterConfig<Scalar, N> geometry() const {
    ThrusterConfig<Scalar, N> c;
    for (int i = 0; i < N; ++i) c.thrusters[static_cast<std::size_t>(i)] = (*this)[i].geometry;
    return c;
  }

  /// B, 6 x N: column i is [d_i; r_i x d_i] (d_i normalised) for a present thruster, zero
  /// for an absent one.
  MatB matrix() const {
    MatB B = MatB::Zero();
    for (int i = 0; i < count && i < N; ++i) {
      const ThrusterGeometry<Scalar>& g = (*this)[i].geometry;
      const Vector3<Scalar> d = g.direction.normalized();
      B.template block<3, 1>(0, i) = d;
      B.template block<3, 1>(3, i) = Smtrx(g.position) * d;
    }
    return B;
  }

  /// Unit allocation weights (every thruster costs the same), each thruster's own limits,
  /// on the actuated DoFs. An absent thruster gets unit limits (its column is zero: it is
  /// never given thrust).
  Allocator<Scalar, N> allocator() const {
    VecN fwd = VecN::Ones(), rev = VecN::Ones();
    for (int i = 0; i < count && i < N; ++i) {
      fwd(i) = (*this)[i].model.forward_limit;
      rev(i) = (*this)[i].model.reverse_limit;
    }
    return Allocator<Scalar, N>(matrix(), VecN::Ones(), fwd, rev, actuated.dof);
  }

  template <class Self, class V>
  static void describe(Self& s, V& v) {
    v.sectionList("list", s.thrusters, s.count,
                  "each thruster (at least one): x y z, dx dy dz and its `model`");
    v.section(UUVTRACK_NVP(s, actuated),
              "the DoFs the thrusters act on (false: passive, left to the vehicle)");
    v.choice(UUVTRACK_NVP(s, allocation), kSaturationMethodNames,
             "how the allocation meets the thrust limits (allocation/allocator.hpp)");
    v.choice(UUVTRACK_NVP(s, trigger), kThrusterTriggerNames,
             "what the event trigger gates (edlismc)");
    // Read by the per-thruster gate only (per_dof takes the controller's trigger thresholds).
    if (s.trigger == ThrusterTrigger::kPerThruster || kVisitsOptional<V>) {
      v.number(UUVTRACK_NVP(s, sigma),
               halfOpen("-",
                        "per-thruster relative trigger threshold: an event when u_i is at least "
                        "sigma abs(u_i) + xi from the held thrust, eq. (39) on each thrust",
                        Scalar(0), Scalar(1), true));
      v.number(UUVTRACK_NVP(s, xi),
               nonNegative("N", "per-thruster absolute trigger threshold, eq. (39) on each thrust",
                           Scalar(1e6)));
    }
  }
};

/// N thrusters at `geometry`, all with `model`, every other field at its default.
template <class Scalar, int N, int K>
inline ThrusterSetup<Scalar, N, K> makeThrusterSetup(const ThrusterConfig<Scalar, N>& geometry,
                                                     const ThrusterModelParams<Scalar, K>& model) {
  ThrusterSetup<Scalar, N, K> s;
  for (int i = 0; i < N; ++i) {
    s[i].geometry = geometry.thrusters[static_cast<std::size_t>(i)];
    s[i].model = model;
  }
  return s;
}

namespace detail {
/// The setup's allocator is invertible and well conditioned. Out of line, so that the
/// Allocator is not in validate()'s stack frame (firmware stack budget).
template <class Scalar, int N, int K>
UUVTRACK_NOINLINE bool allocatorUsable(const ThrusterSetup<Scalar, N, K>& s) {
  const Allocator<Scalar, N> a = s.allocator();
  return a.ok() && !(a.conditioning() < kMinAllocationConditioning<Scalar>);
}
}  // namespace detail

/// Every field in range, at least one thruster, each direction non-zero, each model valid
/// (reported at "list[i].model.<field>"), no two
/// thrusters at one position, at least one DoF actuated, and the actuated rows of B well
/// conditioned (reported on "list").
template <class Scalar, int N, int K>
inline ValidationResult validate(const ThrusterSetup<Scalar, N, K>& s) {
  if (s.count < 1 || s.count > N)
    return ValidationResult::failure("list", "1 to the capacity's number of thrusters");
  const ValidationResult fields = validateFields(s);
  if (!fields.ok) return fields;
  // Thruster i's fields at "list[i].geometry.<field>", its model's at "list[i].model.<field>"
  // (the described paths; a file writes the geometry's keys in the entry itself).
  auto at = [](int i, const char* section, const char* field, const char* message) {
    ValidationResult r = ValidationResult::failure(field, message);
    detail::FieldPath path;
    path.push("list", i);
    path.push(section);
    path.write(field, r.field);
    return r;
  };
  for (int i = 0; i < s.count; ++i) {
    const Thruster<Scalar, K>& t = s[i];
    if (!(t.geometry.direction.norm() > Scalar(0)))
      return at(i, "geometry", "dx", "thrust direction must be non-zero");
    if (const ValidationResult m = validate(t.model); !m.ok)
      return at(i, "model", m.field, m.message);
    for (int k = 0; k < i; ++k)
      if ((s[k].geometry.position - t.geometry.position).norm() <= Scalar(1e-6))
        return at(i, "geometry", "x", "at the position of an earlier thruster");
  }
  int actuated = 0;
  for (bool b : s.actuated.dof) actuated += b ? 1 : 0;
  if (actuated == 0) return ValidationResult::failure("actuated", "no DoF is actuated");
  if (!detail::allocatorUsable(s))
    return ValidationResult::failure(
        "list",
        "the thrusters cannot produce every actuated force (the actuated rows of B are "
        "singular or ill-conditioned: mark the DoFs they do not reach passive in `actuated`)");
  return ValidationResult::success();
}

}  // namespace uuvtrack
