#pragma once
/// \file
/// A fixed set of N thrusters: position r_i (body axes, from the CO) and unit thrust
/// direction d_i each, and the 6xN configuration matrix B with columns
/// B_i = [d_i; r_i x d_i] (Fossen 2011, sec. 11.2.1, the thrust configuration matrix T;
/// tau = B u for thrusts u [N]).
#include <array>
#include <cmath>

#include "uuvtrack/core/describe.hpp"
#include "uuvtrack/core/math.hpp"
#include "uuvtrack/core/types.hpp"
#include "uuvtrack/core/validation.hpp"

namespace uuvtrack {

/// Geometry of one thruster: position r_i and thrust direction d_i.
/// Members are documented in describe() (docs/parameters.md): x y z, dx dy dz.
template <class Scalar>
struct ThrusterGeometry {
  Vector3<Scalar> position = Vector3<Scalar>::Zero();
  Vector3<Scalar> direction = Vector3<Scalar>::UnitX();

  template <class Self, class V>
  static void describe(Self& t, V& v) {
    const Scalar kLen(100);
    v.number("x", t.position(0), magnitude("m", "position x (forward) from the CO", kLen));
    v.number("y", t.position(1), magnitude("m", "position y (starboard) from the CO", kLen));
    v.number("z", t.position(2), magnitude("m", "position z (down) from the CO", kLen));
    v.number("dx", t.direction(0),
             magnitude("-", "direction x of the thrust of u_i > 0 (normalised in B)", kLen));
    v.number("dy", t.direction(1),
             magnitude("-", "direction y of the thrust of u_i > 0 (normalised in B)", kLen));
    v.number("dz", t.direction(2),
             magnitude("-", "direction z of the thrust of u_i > 0 (normalised in B)", kLen));
  }
};

/// Section names of the thrusters and curve points in describe() (literals; N, K <= 16).
inline constexpr const char* kIndexedNames[16] = {"t1",  "t2",  "t3",  "t4",  "t5",  "t6",
                                                  "t7",  "t8",  "t9",  "t10", "t11", "t12",
                                                  "t13", "t14", "t15", "t16"};

/// N thrusters, N a template parameter (fixed size, no heap).
template <class Scalar_, int N_>
struct ThrusterConfig {
  using Scalar = Scalar_;
  static constexpr int N = N_;
  static_assert(N >= 1 && N <= 16, "1 to 16 thrusters");
  using MatB = Eigen::Matrix<Scalar, 6, N>;
  std::array<ThrusterGeometry<Scalar>, N> thrusters{};

  /// B, 6 x N: column i is [d_i; r_i x d_i], with d_i normalised here (so a direction may be
  /// given unscaled, e.g. (1, -1, 0) for 45 degrees).
  MatB matrix() const {
    MatB B;
    for (int i = 0; i < N; ++i) {
      const auto& t = thrusters[static_cast<std::size_t>(i)];
      const Vector3<Scalar> d = t.direction.normalized();
      B.template block<3, 1>(0, i) = d;
      B.template block<3, 1>(3, i) = Smtrx(t.position) * d;
    }
    return B;
  }

  template <class Self, class V>
  static void describe(Self& c, V& v) {
    for (int i = 0; i < N; ++i)
      v.section(kIndexedNames[i], c.thrusters[static_cast<std::size_t>(i)],
                "one thruster: position and direction");
  }
};

/// Every number in range and every direction non-zero (reported on "t<i>.dx").
template <class Scalar, int N>
inline ValidationResult validate(const ThrusterConfig<Scalar, N>& c) {
  const ValidationResult fields = validateFields(c);
  if (!fields.ok) return fields;
  for (int i = 0; i < N; ++i)
    if (!(c.thrusters[static_cast<std::size_t>(i)].direction.norm() > Scalar(0)))
      return ValidationResult::failure("dx", "thrust direction must be non-zero", i);
  return ValidationResult::success();
}

}  // namespace uuvtrack
