# BlueROV2 (Blue Robotics, the standard frame): 6 T200 thrusters, four horizontal at 45
# degrees, two vertical beside each other, so the thrusters reach surge, sway, heave, roll
# and yaw but not pitch: pitch is passive, kept level by the righting moment (CB above CG).
# Every number carries its source:
#
# [blue-std] github Robotic-Decision-Making-Lab/blue, blue_description/config/bluerov2.yaml
#        at commit 37829c25c5ee05b0e1c1ec4e30e1341d5742e1c9, section `ismc`: mass, weight,
#        buoyancy, inertia, added mass and damping (the Wu 2018 hydrodynamic set, as the
#        Heavy's file; only mass, weight and buoyancy differ). Fossen's derivatives
#        (negative): M_A = -diag(added_mass_coeff), D = -diag(damping_coeff).
# [blue-urdf] the same repository at commit 812fea605cd2056ba20fac504f456457594595fb,
#        blue_description/description/bluerov2/urdf.xacro: thruster joint origins and axes,
#        the centre of mass (z 0.011 m above base_link) and the hull's collision box centre
#        (z 0.06 m above base_link, taken as the centre of buoyancy). That file is in ROS
#        axes (x forward, y left, z up); here y and z change sign (NED body axes), the
#        origin is base_link.
# [t200] Blue Robotics T200 performance data, github bluerobotics/bluerobotics.github.io,
#        thrusters/t200_force_plot.js at commit 43fff465f3703b4f9e211a597888ba1017ea9391,
#        array `thrust_16v` (kgf, converted with 1 kgf = 9.80665 N).
# [ardusub] ArduPilot libraries/AP_Motors/AP_Motors6DOF.cpp at commit
#        adc9ca3c9606fe901017f1195ca159c8655f8141, frame SUB_FRAME_VECTORED: the signs of
#        every thruster's forward, lateral, throttle, roll and yaw factors agree with the
#        directions and moments below (tests/sim checks B's sign pattern).
# Known gaps: the centre of buoyancy is the collision box's centre, not a measured figure;
# the inertia is [blue-std]'s 0.16 kg m^2 on each axis (the URDF gives 0.099 / 0.178 / 0.269).
description: "BlueROV2 (6 thrusters, pitch passive), hydrodynamics via [blue-std], thrusters and CG/CB via [blue-urdf], T200 at 16 V"
vehicle_model: general

general_vehicle:
  m: 10.0          # [kg]   [blue-std] mass
  W: 98.1          # [N]    [blue-std] weight
  B: 100.06        # [N]    [blue-std] buoyancy
  xg: 0            # [m]    [blue-urdf] centre of mass 0.011 m above base_link
  yg: 0
  zg: -0.011
  xb: 0            # [m]    [blue-urdf] collision box centre 0.06 m above base_link
  yb: 0
  zb: -0.06
  Ix: 0.16         # [kg m^2] [blue-std] inertia_tensor_coeff [0.16, 0.16, 0.16]
  Iy: 0.16
  Iz: 0.16
  Ixy: 0
  Ixz: 0
  Iyz: 0
  added_mass:      # [kg, kg m^2] [blue-std] added_mass_coeff [-5.50, -12.70, -14.57, -0.12, -0.12, -0.12]
    row1: [5.5, 0, 0, 0, 0, 0]
    row2: [0, 12.7, 0, 0, 0, 0]
    row3: [0, 0, 14.57, 0, 0, 0]
    row4: [0, 0, 0, 0.12, 0, 0]
    row5: [0, 0, 0, 0, 0.12, 0]
    row6: [0, 0, 0, 0, 0, 0.12]
  linear_damping: [4.03, 6.22, 5.18, 0.07, 0.07, 0.07]          # [N s/m, N m s] [blue-std] linear_damping_coeff (negated)
  quadratic_damping: [18.18, 21.66, 36.99, 1.55, 1.55, 1.55]    # [N s^2/m^2, N m s^2] [blue-std] quadratic_damping_coeff (negated)
  coriolis_form: m2c

thrusters:
  # [blue-urdf] joint origins (m, NED) and thrust axes (the joint axis rotated by the
  # origin's rpy); horizontal thrusters at z = 0, vertical ones 0.077 m above base_link.
  count: 6
  model:                   # every thruster is a T200 at 16 V
    # [t200] thrust_16v: 14 of its 201 points, pulse width [us] -> thrust [N] (kgf x 9.80665).
    curve:
      - {command: 1100, thrust: -39.9130655}   # -4.07 kgf
      - {command: 1200, thrust: -26.5760215}   # -2.71 kgf
      - {command: 1300, thrust: -14.121576}    # -1.44 kgf
      - {command: 1400, thrust: -4.707191999999999}   # -0.48 kgf
      - {command: 1440, thrust: -1.765197}     # -0.18 kgf
      - {command: 1468, thrust: -0.392266}     # -0.04 kgf
      - {command: 1472, thrust: 0.0}           # 0.00 kgf
      - {command: 1528, thrust: 0.0}           # 0.00 kgf
      - {command: 1532, thrust: 0.392266}      # 0.04 kgf
      - {command: 1560, thrust: 2.157463}      # 0.22 kgf
      - {command: 1600, thrust: 5.88399}       # 0.60 kgf
      - {command: 1700, thrust: 17.848103}     # 1.82 kgf
      - {command: 1800, thrust: 33.538743}     # 3.42 kgf
      - {command: 1900, thrust: 51.4849125}    # 5.25 kgf
    neutral: 1500          # [us] [t200]: 0.00 kgf from 1472 to 1528 us
    dead_band: 28          # [us] half width of that band
    forward_limit: 51.4849125   # [N] 5.25 kgf at 1900 us [t200]
    reverse_limit: 39.9130655   # [N] 4.07 kgf at 1100 us [t200]
    time_constant: 0       # [s] none published in [t200]
  list:
    - {x: 0.14, y: 0.092, z: 0, dx: -0.7071067811865475, dy: 0.7071067811865475, dz: 0.0}
    - {x: 0.14, y: -0.092, z: 0, dx: -0.7071067811865475, dy: -0.7071067811865475, dz: 0.0}
    - {x: -0.15, y: 0.092, z: 0, dx: 0.7071067811865475, dy: 0.7071067811865475, dz: 0.0}
    - {x: -0.15, y: -0.092, z: 0, dx: 0.7071067811865475, dy: -0.7071067811865475, dz: 0.0}
    - {x: 0, y: 0.109, z: -0.077, dx: 0.0, dy: 0.0, dz: 1.0}
    - {x: 0, y: -0.109, z: -0.077, dx: 0.0, dy: 0.0, dz: 1.0}
  actuated: {theta: false}   # no pitch moment: both vertical thrusters sit at x = 0
  allocation: scale        # direction-preserving scaling (allocation/allocator.hpp)
  trigger: per_thruster    # the event trigger gates each thruster's command (the bus)
  sigma: 0.01              # [-] relative threshold per thruster (tuned with the gains below)
  xi: 0.911                # [N] absolute threshold per thruster

# The controllers tuned for this vehicle (docs/lab/bluerov2-gains.md, "The standard
# BlueROV2"), on scenarios/bluerov2_std_helix.yaml and bluerov2_std_station.yaml together,
# from the Heavy's sets, with the Heavy's objectives on the axes the thrusters reach (pitch
# is passive):
# - EDLISMC and DLISMC share one set (and the gate's sigma and xi above): the smallest
#   EDLISMC thrusters.command_fraction of the two files, subject to roll and yaw errors
#   within 0.05 rad, p and r rate errors within 0.3 rad/s, position and linear-velocity
#   errors within 0.04 m and 0.04 m/s; 300 wide and 500 local steps,
#   `PYTHONPATH=build/default/python /usr/bin/python3 docs/lab/bluerov2_std_search.py ismc
#   --seed 1 --wide 300 --local 500 OUT`.
# - PID and DLPID: the smallest largest final error of the two files relative to 2 cm /
#   0.02 rad / 2 cm/s / 0.05 rad/s (x y z, roll, yaw; u v w, p, r); 300 random and 100 local
#   candidates, one gain for the translational and one for the rotational channels,
#   `... bluerov2_std_search.py pid --seed 3 --random 300 --local 100 OUT` (dlpid alike).
# Rates per channel (x y z phi theta psi, u v w p q r): K = alpha2/alpha1 and eps [1/s];
# pitch's are the Heavy's, not searched (no thruster acts on pitch).
controllers:
  edlismc:
    coupling: measured   # the reading these gains were found with (docs/equations.md D-6)
    location:
      alpha1: [1.9, 1.9, 1.9, 13, 13, 13]
      alpha2: [0.456, 0.456, 0.456, 10.3, 3.904, 4.647]
      eps: [1.5, 1.5, 1.5, 1.973, 2.225, 1.108]
    speed:
      alpha1: [1, 1, 1, 1, 1, 1]
      alpha2: [2.7, 2.856, 3.248, 3.947, 2.318, 2.533]
      eps: [1.088, 1.398, 1.331, 6.349, 6.519, 5.967]
    trigger:
      min_interval: 0
      policy: {kind: filtered, filter_time_constant: 0.02355}   # [s] low-pass of each thruster command before the gate
  dlismc:
    coupling: measured
    location:
      alpha1: [1.9, 1.9, 1.9, 13, 13, 13]
      alpha2: [0.456, 0.456, 0.456, 10.3, 3.904, 4.647]
      eps: [1.5, 1.5, 1.5, 1.973, 2.225, 1.108]
    speed:
      alpha1: [1, 1, 1, 1, 1, 1]
      alpha2: [2.7, 2.856, 3.248, 3.947, 2.318, 2.533]
      eps: [1.088, 1.398, 1.331, 6.349, 6.519, 5.967]
  pid:
    kp: [1380, 1380, 1380, 25.2, 25.2, 25.2]
    ki: [274, 274, 274, 139, 139, 139]
    kd: [86.5, 86.5, 86.5, 2.95, 2.95, 2.95]
  dlpid:
    kp_location: [4.59, 4.59, 4.59, 14.6, 14.6, 14.6]
    ki_location: [0.435, 0.435, 0.435, 0.711, 0.711, 0.711]
    kp_speed: [92.7, 92.7, 92.7, 3.2, 3.2, 3.2]
    ki_speed: [118, 118, 118, 7.83, 7.83, 7.83]
