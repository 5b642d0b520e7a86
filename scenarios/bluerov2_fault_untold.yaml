# scenarios/bluerov2_fault.yaml with the controller NOT told (`told: false`): thruster 1 (the
# front-left horizontal T200 of vehicles/bluerov2_heavy.yaml) gives no thrust from t = 50 s,
# but the allocation goes on using its column. The three horizontal thrusters that remain
# then deliver (I - b1 p1^T) times the requested force, where b1 is thruster 1's column of B
# and p1 its row of the pseudo-inverse (docs/equations.md G-7, G-13): along b1 a share
# 1 - p1 b1 of the request arrives, a quarter here (p1 b1 = 3/4: four horizontal thrusters
# of equal weight share surge, sway and yaw). Told, the allocation redistributes instead.
# tests/sim/test_thruster_faults.cpp compares the two files' errors (the same fault, told
# and untold). Untold, DLISMC loses the heading in the final window, so the claims below
# (twice what DLISMC reaches here, as for every BlueROV2 file) are loose: the comparison
# with the told file is the test's, not these claims.
name: bluerov2_fault_untold
description: "Thruster 1 dead from t = 50 s, controller NOT told; otherwise bluerov2_helix: BlueROV2 Heavy, the paper's helix at half size: radius 5 m, 0.025 pi rad/s, descent 0.125 m/s, heading along the path"
duration: 100
control_period: 0.1
thrust_limit: 200      # [N, N m] the controllers' own bound; the thrusters limit the force

initial_state:
  eta: [0.5, 5.5, 1.5, 0.05, 0, 0.05]   # [m, rad]: about 0.9 m and 3 deg off the start
  nu: 0

disturbance:
  amplitude: [5, 4.5, 4, 1, 0.5, 1.5]       # [N, N m]: 4.4, 4.0, 2.5, 2.9, 2.6, 5.0 % of capacity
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

vehicle_file: ../vehicles/bluerov2_heavy.yaml

# Gains and trigger thresholds: the vehicle file's.

solver:
  method: adams
  rtol: 1.0e-8
  atol: 1.0e-9

# The fault: thruster 1 gives no thrust from t = 50 s; the controller is not told.
faults:
  - {thruster: 1, from: 50, kind: dead, told: false}

# Success criterion (largest single-axis error over the last 20 s, summary final_max):
# twice what the time-triggered DLISMC reaches on this file, rounded down to two digits
# (scripts/derive_claims.py writes this block; a test checks it).
claims:
  position_m: 0.17
  angle_rad: 6.2
  linear_velocity_mps: 0.27
  angular_velocity_radps: 3.4
