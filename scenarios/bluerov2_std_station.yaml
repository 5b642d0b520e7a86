# scenarios/bluerov2_station.yaml for the standard BlueROV2 (vehicles/bluerov2.yaml: six thrusters,
# no pitch authority). The same mission and disturbance, except in pitch, which no thruster
# can oppose here: 0.25 N m, about 5 % of the righting moment per radian (B * 0.049 m).
name: bluerov2_std_station
description: "standard BlueROV2 (pitch passive) station keeping at (0.5, -0.3, 1.4) m, heading pi/4, against disturbances at the Sec. 5.1 frequencies"
duration: 60
control_period: 0.1
thrust_limit: 200      # [N, N m] the controllers' own bound; the thrusters limit the force

initial_state:
  eta: [0, 0, 1, 0.05, -0.05, 0]        # [m, rad]
  nu: 0

disturbance:
  amplitude: [5.64, 5.64, 7.98, 1.74, 0.25, 1.51]       # [N, N m]: the Heavy scenario's, pitch 0.25
  omega: [0.6, 0.5, 0.4, 0.45, 0.3, 0.1]            # [rad/s] the paper's, Sec. 5.1
  phase: 0

trajectory:
  type: setpoint
  pose: [0.5, -0.3, 1.4, 0, 0, pi/4]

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
  position_m: 0.072
  angle_rad: 0.1
  linear_velocity_mps: 0.044
  angular_velocity_radps: 0.03
