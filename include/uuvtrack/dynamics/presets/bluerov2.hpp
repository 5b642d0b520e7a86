#pragma once
/// \file
/// BlueROV2 (Blue Robotics, the standard frame; 6 T200 thrusters: four horizontal at 45
/// degrees, two vertical beside each other), the numbers of vehicles/bluerov2.yaml, named
/// after the same sources. The thrusters reach surge, sway, heave, roll and yaw but not
/// pitch (both vertical thrusters sit at x = 0): pitch is passive, kept level by the
/// righting moment (centre of buoyancy above the centre of gravity).
///
/// [blue-std] github Robotic-Decision-Making-Lab/blue, blue_description/config/bluerov2.yaml
///        at commit 37829c25c5ee05b0e1c1ec4e30e1341d5742e1c9, section `ismc`: mass, weight,
///        buoyancy, inertia, added mass and damping (the Heavy's hydrodynamic set of
///        bluerov2_heavy.hpp; only mass, weight and buoyancy differ). Fossen's derivatives
///        (negative): M_A = -diag(added_mass_coeff), D = -diag(damping_coeff).
/// [blue-urdf] the same repository at commit 812fea605cd2056ba20fac504f456457594595fb,
///        blue_description/description/bluerov2/urdf.xacro: thruster joint origins and axes,
///        the centre of mass (0.011 m above base_link) and the hull's collision box centre
///        (0.06 m above base_link, taken as the centre of buoyancy). That file is in ROS
///        axes (x forward, y left, z up); here y and z change sign (NED body axes), the
///        origin is base_link.
/// [t200] Blue Robotics T200 at 16 V (t200At16V() of bluerov2_heavy.hpp, cited there).
///
/// Known gaps, as in the vehicle file: the centre of buoyancy is the collision box's centre,
/// not a measured figure; the inertia is [blue-std]'s 0.16 kg m^2 on each axis (the URDF
/// gives 0.099 / 0.178 / 0.269).
#include "uuvtrack/allocation/thruster_config.hpp"
#include "uuvtrack/allocation/thruster_setup.hpp"
#include "uuvtrack/dynamics/general_params.hpp"
#include "uuvtrack/dynamics/presets/bluerov2_heavy.hpp"

namespace uuvtrack {

/// Rigid body, added mass, damping and restoring of the standard BlueROV2: [blue-std]
/// section `ismc`, with [blue-urdf]'s centres of gravity and buoyancy.
template <class Scalar>
inline GeneralVehicleParams<Scalar> bluerov2Std() {
  GeneralVehicleParams<Scalar> p;
  p.m = Scalar(10.0);       // [blue-std] mass: 10.0
  p.W = Scalar(98.1);       // [blue-std] weight: 98.1
  p.B = Scalar(100.06);     // [blue-std] buoyancy: 100.06
  p.xg = p.yg = Scalar(0);  // [blue-urdf] centre of mass on the axis of base_link
  p.zg = Scalar(-0.011);    // [blue-urdf] centre of mass 0.011 m above base_link
  p.xb = p.yb = Scalar(0);  // [blue-urdf] collision box centre on the axis of base_link
  p.zb = Scalar(-0.06);     // [blue-urdf] collision box centre 0.06 m above base_link
  p.Ix = Scalar(0.16);      // [blue-std] inertia_tensor_coeff: [0.16, 0.16, 0.16]
  p.Iy = Scalar(0.16);
  p.Iz = Scalar(0.16);
  p.Ixy = p.Ixz = p.Iyz = Scalar(0);
  Matrix6<Scalar> MA = Matrix6<Scalar>::Zero();
  // [blue-std] added_mass_coeff: [-5.50, -12.70, -14.57, -0.12, -0.12, -0.12]
  MA.diagonal() << Scalar(5.50), Scalar(12.70), Scalar(14.57), Scalar(0.12), Scalar(0.12),
      Scalar(0.12);
  p.added_mass.set(MA);
  // [blue-std] linear_damping_coeff: [-4.03, -6.22, -5.18, -0.07, -0.07, -0.07]
  p.linear_damping << Scalar(4.03), Scalar(6.22), Scalar(5.18), Scalar(0.07), Scalar(0.07),
      Scalar(0.07);
  // [blue-std] quadratic_damping_coeff: [-18.18, -21.66, -36.99, -1.55, -1.55, -1.55]
  p.quadratic_damping << Scalar(18.18), Scalar(21.66), Scalar(36.99), Scalar(1.55), Scalar(1.55),
      Scalar(1.55);
  p.coriolis_form = CoriolisForm::kM2c;
  return p;
}

/// The six thrusters, [blue-urdf] joint origins [m] (NED body axes from base_link) and thrust
/// axes (the joint axis rotated by the origin's rpy): horizontal thrusters 1-4 at z = 0 and
/// 45 degrees, vertical thrusters 5-6 0.077 m above base_link, pushing along +z.
template <class Scalar>
inline ThrusterConfig<Scalar, 6> bluerov2StdThrusters() {
  const Scalar s = Scalar(0.7071067811865475);  // [blue-urdf] axes at 45 degrees
  // [blue-urdf] joint origins (x, y, z) and axes (dx, dy, dz), converted to NED.
  const Scalar pos[6][3] = {
      {Scalar(0.14), Scalar(0.092), 0},   {Scalar(0.14), Scalar(-0.092), 0},
      {Scalar(-0.15), Scalar(0.092), 0},  {Scalar(-0.15), Scalar(-0.092), 0},
      {0, Scalar(0.109), Scalar(-0.077)}, {0, Scalar(-0.109), Scalar(-0.077)}};
  const Scalar dir[6][3] = {{-s, s, 0}, {-s, -s, 0}, {s, s, 0}, {s, -s, 0}, {0, 0, 1}, {0, 0, 1}};
  ThrusterConfig<Scalar, 6> c;
  for (int i = 0; i < 6; ++i) {
    auto& t = c.thrusters[static_cast<std::size_t>(i)];
    t.position = Vector3<Scalar>(pos[i][0], pos[i][1], pos[i][2]);
    t.direction = Vector3<Scalar>(dir[i][0], dir[i][1], dir[i][2]);
  }
  return c;
}

/// The DoFs the six thrusters act on: all but pitch ([blue-urdf]: both vertical thrusters
/// at x = 0, so no thruster gives a pitch moment).
inline ActuatedDofs bluerov2StdActuated() {
  ActuatedDofs a;
  a.dof[4] = false;  // theta: passive
  return a;
}

}  // namespace uuvtrack
