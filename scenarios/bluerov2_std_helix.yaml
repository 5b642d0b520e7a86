# scenarios/bluerov2_helix.yaml for the standard BlueROV2 (vehicles/bluerov2.yaml: six thrusters,
# no pitch authority). The same helix and disturbance, except in pitch, which no thruster
# can oppose here: 0.25 N m, about 5 % of the righting moment per radian (B * 0.049 m).
name: bluerov2_std_helix
description: "standard BlueROV2 (pitch passive), the paper's helix at half size: radius 5 m, 0.025 pi rad/s, descent 0.125 m/s"
duration: 100
control_period: 0.1
thrust_limit: 200      # [N, N m] the controllers' own bound; the thrusters limit the force

initial_state:
  eta: [0.5, 5.5, 1.5, 0.05, 0, 0.05]   # [m, rad]: about 0.9 m and 3 deg off the start
  nu: 0

disturbance:
  amplitude: [5, 4.5, 4, 1, 0.25, 1.5]       # [N, N m]: the Heavy scenario's, pitch 0.25
  omega: [0.6, 0.5, 0.4, 0.45, 0.3, 0.1]    # [rad/s] the paper's, Sec. 5.1
  phase: 0

trajectory:
  type: helix
  radius: 5
  omega: 0.025*pi
  phase: 0
  x_c: 0
  y_c: 0
  z0: 1
  climb_rate: 0.125
  phi: 0
  theta: 0
  psi0: 0
  psi_rate: 0.025*pi

vehicle_file: ../vehicles/bluerov2.yaml

# Gains and trigger thresholds: the vehicle file's.

solver:
  method: adams
  rtol: 1.0e-8
  atol: 1.0e-9

# Success criterion (largest single-axis error over the last 20 s, summary final_max):
# twice what the time-triggered DLISMC reaches on this file, rounded down to two digits
# (scripts/derive_claims.py writes this block; a test checks it).
claims:
  position_m: 0.065
  angle_rad: 0.36
  linear_velocity_mps: 0.042
  angular_velocity_radps: 0.07
