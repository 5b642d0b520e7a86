#pragma once
/// \file
/// Parameters of the general 6-DoF model (Fossen 2011, ch. 3, 4, 6, 7): rigid body with the
/// centre of gravity r_g, a symmetric 6x6 added mass, linear (diagonal or full) and diagonal
/// quadratic damping, and restoring forces from W, B, r_g, r_b. See GeneralModel and
/// docs/equations.md, G-1 to G-6.
#include "uuvtrack/core/describe.hpp"
#include "uuvtrack/core/linalg.hpp"
#include "uuvtrack/core/validation.hpp"

namespace uuvtrack {

/// A 6x6 matrix as six rows of six numbers, so that the description (core/describe.hpp)
/// needs no matrix call: `row1` .. `row6`, each a list of six.
template <class Scalar_>
struct Matrix6Rows {
  using Scalar = Scalar_;
  Vector6<Scalar> row1 = Vector6<Scalar>::Zero(), row2 = Vector6<Scalar>::Zero(),
                  row3 = Vector6<Scalar>::Zero(), row4 = Vector6<Scalar>::Zero(),
                  row5 = Vector6<Scalar>::Zero(), row6 = Vector6<Scalar>::Zero();

  Matrix6<Scalar> matrix() const {
    Matrix6<Scalar> A;
    A.row(0) = row1.transpose();
    A.row(1) = row2.transpose();
    A.row(2) = row3.transpose();
    A.row(3) = row4.transpose();
    A.row(4) = row5.transpose();
    A.row(5) = row6.transpose();
    return A;
  }
  void set(const Matrix6<Scalar>& A) {
    row1 = A.row(0).transpose();
    row2 = A.row(1).transpose();
    row3 = A.row(2).transpose();
    row4 = A.row(3).transpose();
    row5 = A.row(4).transpose();
    row6 = A.row(5).transpose();
  }

  template <class Self, class V>
  static void describe(Self& p, V& v) {
    const auto spec = magnitude("-", "row of the matrix (units of the matrix)", Scalar(1e7)).list();
    v.vector(UUVTRACK_NVP(p, row1), spec);
    v.vector(UUVTRACK_NVP(p, row2), spec);
    v.vector(UUVTRACK_NVP(p, row3), spec);
    v.vector(UUVTRACK_NVP(p, row4), spec);
    v.vector(UUVTRACK_NVP(p, row5), spec);
    v.vector(UUVTRACK_NVP(p, row6), spec);
  }
};

/// How C(nu) is parametrised (C(nu) nu, the physical force, is the same for both).
enum class CoriolisForm : unsigned char {
  /// C(nu) = m2c(M_RB) + m2c(M_A): Fossen 2011, Theorem 3.2 applied to each (MSS `m2c`).
  kM2c = 0,
  /// C_RB in the linear-velocity-independent form of Fossen 2011, sec. 3.3.1,
  /// [m S(nu2), -m S(nu2) S(r_g); m S(r_g) S(nu2), -S(I_b nu2)], plus m2c(M_A) for C_A.
  kRigidBodyForm = 1,
};

/// Scenario-file names of CoriolisForm.
inline constexpr EnumTable<CoriolisForm, 2> kCoriolisFormNames = {{
    {CoriolisForm::kM2c, "m2c", paramDoc("C = m2c(M_RB) + m2c(M_A), Fossen 2011 Theorem 3.2")},
    {CoriolisForm::kRigidBodyForm, "rigid_body",
     paramDoc("C_RB linear-velocity-independent form (Fossen 2011 sec. 3.3.1) + m2c(M_A)")},
}};

/// Parameters of GeneralModel. SI units, body axes x forward, y starboard, z down, origin
/// the CO. The defaults are a neutral 1-kg body (unit inertias, no added mass, no damping):
/// a vehicle is a complete set, e.g. a preset in dynamics/presets/.
/// Members are documented in describe() (docs/parameters.md).
template <class Scalar_>
struct GeneralVehicleParams {
  using Scalar = Scalar_;
  Scalar m = Scalar(1);
  Scalar W = Scalar(9.81);
  Scalar B = Scalar(9.81);
  Scalar xg = Scalar(0), yg = Scalar(0), zg = Scalar(0);
  Scalar xb = Scalar(0), yb = Scalar(0), zb = Scalar(0);
  Scalar Ix = Scalar(1), Iy = Scalar(1), Iz = Scalar(1);
  Scalar Ixy = Scalar(0), Ixz = Scalar(0), Iyz = Scalar(0);
  Matrix6Rows<Scalar> added_mass;
  Vector6<Scalar> linear_damping = Vector6<Scalar>::Zero();
  Matrix6Rows<Scalar> linear_damping_coupling;
  Vector6<Scalar> quadratic_damping = Vector6<Scalar>::Zero();
  CoriolisForm coriolis_form = CoriolisForm::kM2c;

  Vector3<Scalar> rg() const { return Vector3<Scalar>(xg, yg, zg); }
  Vector3<Scalar> rb() const { return Vector3<Scalar>(xb, yb, zb); }
  /// I_b with Fossen's sign convention for the products of inertia.
  Matrix3<Scalar> inertia() const {
    Matrix3<Scalar> I;
    I << Ix, -Ixy, -Ixz,  //
        -Ixy, Iy, -Iyz,   //
        -Ixz, -Iyz, Iz;
    return I;
  }

  template <class Self, class V>
  static void describe(Self& p, V& v) {
    const Scalar kMass(1e6), kLen(100), kDamping(1e7);
    v.number(UUVTRACK_NVP(p, m), positive("kg", "rigid-body mass", kMass));
    v.number(UUVTRACK_NVP(p, W), nonNegative("N",
                                             "weight, its own parameter: a published set's need "
                                             "not be m g (entrained water, weighed in air)",
                                             Scalar(1e8)));
    v.number(UUVTRACK_NVP(p, B), nonNegative("N", "buoyancy force rho g V", Scalar(1e8)));
    v.number(UUVTRACK_NVP(p, xg), magnitude("m", "centre of gravity x (forward)", kLen));
    v.number(UUVTRACK_NVP(p, yg), magnitude("m", "centre of gravity y (starboard)", kLen));
    v.number(UUVTRACK_NVP(p, zg), magnitude("m", "centre of gravity z (down)", kLen));
    v.number(UUVTRACK_NVP(p, xb), magnitude("m", "centre of buoyancy x (forward)", kLen));
    v.number(UUVTRACK_NVP(p, yb), magnitude("m", "centre of buoyancy y (starboard)", kLen));
    v.number(UUVTRACK_NVP(p, zb), magnitude("m", "centre of buoyancy z (down)", kLen));
    v.number(
        UUVTRACK_NVP(p, Ix),
        positive("kg m^2", "inertia about the CO, x (I_b = I_g - m S(r_g)^2, Fossen eq. (3.37))",
                 kMass));
    v.number(
        UUVTRACK_NVP(p, Iy),
        positive("kg m^2", "inertia about the CO, y (I_b = I_g - m S(r_g)^2, Fossen eq. (3.37))",
                 kMass));
    v.number(
        UUVTRACK_NVP(p, Iz),
        positive("kg m^2", "inertia about the CO, z (I_b = I_g - m S(r_g)^2, Fossen eq. (3.37))",
                 kMass));
    v.number(UUVTRACK_NVP(p, Ixy),
             magnitude("kg m^2", "product of inertia (I_b(0,1) = -Ixy)", kMass));
    v.number(UUVTRACK_NVP(p, Ixz),
             magnitude("kg m^2", "product of inertia (I_b(0,2) = -Ixz)", kMass));
    v.number(UUVTRACK_NVP(p, Iyz),
             magnitude("kg m^2", "product of inertia (I_b(1,2) = -Iyz)", kMass));
    v.section(UUVTRACK_NVP(p, added_mass),
              "added mass M_A = -[X_udot X_vdot ...] (kg, kg m, kg m^2), symmetric 6x6 with a "
              "positive diagonal, Fossen 2011 sec. 6.3.1");
    v.vector(UUVTRACK_NVP(p, linear_damping),
             nonNegative("N s/m, N m s",
                         "linear damping diagonal, D_lin = diag(-X_u, -Y_v, ..., -N_r)", kDamping));
    v.section(UUVTRACK_NVP(p, linear_damping_coupling),
              "off-diagonal (or extra) linear damping added to the diagonal (full D_lin)");
    v.vector(UUVTRACK_NVP(p, quadratic_damping),
             nonNegative("N s^2/m^2, N m s^2",
                         "quadratic damping diagonal: D_quad abs(nu) per axis", kDamping));
    v.choice(UUVTRACK_NVP(p, coriolis_form), kCoriolisFormNames,
             "parametrisation of C(nu), Fossen 2011 sec. 3.3.1 and 6.3.1");
  }
};

/// M_RB of Fossen 2011 eq. (3.44): [m I, -m S(r_g); m S(r_g), I_b].
template <class Scalar>
inline Matrix6<Scalar> rigidBodyMass(const GeneralVehicleParams<Scalar>& p) {
  Matrix3<Scalar> S;
  S << Scalar(0), -p.zg, p.yg,  //
      p.zg, Scalar(0), -p.xg,   //
      -p.yg, p.xg, Scalar(0);
  Matrix6<Scalar> M;
  M.template topLeftCorner<3, 3>() = p.m * Matrix3<Scalar>::Identity();
  M.template topRightCorner<3, 3>() = -p.m * S;
  M.template bottomLeftCorner<3, 3>() = p.m * S;
  M.template bottomRightCorner<3, 3>() = p.inertia();
  return M;
}

namespace detail {

/// The first pivot j at which the Cholesky factorisation of the symmetric A fails (the
/// leading (j+1)x(j+1) block is not positive definite), -1 when A is positive definite.
template <class Scalar, int N>
UUVTRACK_NOINLINE int firstNonPositivePivot(const Eigen::Matrix<Scalar, N, N>& A) {
  using std::sqrt;
  Eigen::Matrix<Scalar, N, N> L = Eigen::Matrix<Scalar, N, N>::Zero();
  for (int j = 0; j < N; ++j) {
    Scalar d = A(j, j);
    for (int k = 0; k < j; ++k) d -= L(j, k) * L(j, k);
    if (!(d > Scalar(0))) return j;
    L(j, j) = sqrt(d);
    for (int i = j + 1; i < N; ++i) {
      Scalar s = A(i, j);
      for (int k = 0; k < j; ++k) s -= L(i, k) * L(j, k);
      L(i, j) = s / L(j, j);
    }
  }
  return -1;
}

}  // namespace detail

/// Checks a GeneralVehicleParams: every field in its described range, then the mass matrix
/// part by part, each reported at the field that breaks it:
///  - the rigid-body inertia I_b positive definite: a product of inertia with
///    P^2 >= (its two moments' product), e.g. Ixy^2 >= Ix Iy, is named ("Ixy", "Ixz",
///    "Iyz"); with every pair within bounds but the 3x3 tensor still indefinite, the product
///    largest against its moments is named with a message about the tensor as a whole;
///  - M_RB positive definite (I_b valid but the CG too far from the CO for it): the largest
///    coordinate of r_g ("xg", "yg", "zg");
///  - M_A symmetric ("added_mass");
///  - the total M = M_RB + M_A positive definite (M_RB is, so M_A makes it indefinite): the
///    row of M_A where the factorisation fails ("added_mass.row1" .. "row6"; index = that
///    diagonal element when it alone is <= 0);
///  - the symmetric part of the full linear damping positive semi-definite
///    ("linear_damping_coupling").
template <class Scalar>
inline ValidationResult validate(const GeneralVehicleParams<Scalar>& p) {
  const ValidationResult fields = validateFields(p);
  if (!fields.ok) return fields;
  using std::abs;
  // Rigid-body inertia: the three 2x2 minors (one per product of inertia), then det I_b.
  struct Product {
    const char* field;
    const char* message;
    Scalar value, a, b;
  };
  const Product products[3] = {
      {"Ixy",
       "product of inertia too large for its moments: Ixy^2 must be < Ix Iy (I_b not "
       "positive definite)",
       p.Ixy, p.Ix, p.Iy},
      {"Ixz",
       "product of inertia too large for its moments: Ixz^2 must be < Ix Iz (I_b not "
       "positive definite)",
       p.Ixz, p.Ix, p.Iz},
      {"Iyz",
       "product of inertia too large for its moments: Iyz^2 must be < Iy Iz (I_b not "
       "positive definite)",
       p.Iyz, p.Iy, p.Iz},
  };
  int largest = 0;  // the product largest against its moments: P^2 / (a b)
  Scalar largest_ratio(-1);
  for (int i = 0; i < 3; ++i) {
    const Product& q = products[i];
    const Scalar ratio = q.value * q.value / (q.a * q.b);
    if (ratio > largest_ratio) {
      largest_ratio = ratio;
      largest = i;
    }
  }
  const Product& worst = products[largest];
  if (!(worst.a * worst.b - worst.value * worst.value > Scalar(0)))
    return ValidationResult::failure(worst.field, worst.message);
  if (detail::firstNonPositivePivot<Scalar, 3>(p.inertia()) >= 0)
    return ValidationResult::failure(
        worst.field,
        "the inertia tensor I_b = [Ix -Ixy -Ixz; -Ixy Iy -Iyz; -Ixz -Iyz Iz] is not positive "
        "definite (det <= 0) though each product of inertia is within its two moments: the "
        "products together are too large (this one is the largest for its moments)");
  // One 6 x 6 matrix at a time where possible (the firmware's stack): M is M_RB, then
  // M_RB + M_A, then the linear damping.
  Matrix6<Scalar> M = rigidBodyMass(p);
  if (detail::firstNonPositivePivot<Scalar, 6>(M) >= 0) {
    const char* rg[3] = {"xg", "yg", "zg"};
    int k = 0;
    for (int i = 1; i < 3; ++i)
      if (abs(p.rg()(i)) > abs(p.rg()(k))) k = i;
    return ValidationResult::failure(
        rg[k],
        "M_RB is not positive definite: the inertia about the CG, I_b + m S(r_g)^2, is not "
        "(the CG is too far from the CO for Ix, Iy, Iz; this is r_g's largest coordinate)");
  }
  {
    const Matrix6<Scalar> MA = p.added_mass.matrix();
    const Scalar scale = Scalar(1) + MA.cwiseAbs().maxCoeff();
    if ((MA - MA.transpose()).cwiseAbs().maxCoeff() > Scalar(1e-6) * scale)
      return ValidationResult::failure("added_mass", "must be symmetric");
    M += MA;
  }
  if (const int j = detail::firstNonPositivePivot<Scalar, 6>(M); j >= 0) {
    const char* rows[6] = {"added_mass.row1", "added_mass.row2", "added_mass.row3",
                           "added_mass.row4", "added_mass.row5", "added_mass.row6"};
    if (!(M(j, j) > Scalar(0)))
      return ValidationResult::failure(
          rows[j],
          "M = M_RB + M_A must be positive definite: this diagonal element of M_A makes "
          "M_RB(j,j) + M_A(j,j) <= 0",
          j);
    return ValidationResult::failure(
        rows[j],
        "M = M_RB + M_A must be positive definite (M_RB is): with this row of M_A its leading "
        "rows are not (off-diagonal added mass too large for the diagonal)");
  }
  // The symmetric part of D_lin, positive semi-definite: Dsym + eps I, eps relative to its
  // size, must factor.
  M = p.linear_damping_coupling.matrix();
  M.diagonal() += p.linear_damping;
  Matrix6<Scalar> Dsym = Scalar(0.5) * (M + M.transpose());
  const Scalar eps = Scalar(1e-9) * (Scalar(1) + Dsym.cwiseAbs().maxCoeff()) + Scalar(1e-30);
  Dsym.diagonal().array() += eps;
  if (detail::firstNonPositivePivot<Scalar, 6>(Dsym) >= 0)
    return ValidationResult::failure("linear_damping_coupling",
                                     "symmetric part of D_lin must be positive semi-definite");
  return ValidationResult::success();
}

}  // namespace uuvtrack
