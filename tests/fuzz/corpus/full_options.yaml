name: fuzz_seed_full
description: "every section once"
duration: 4
control_period: 0.2
thrust_limit: 150
cos_theta_min: 0.01
initial_state: {eta: [1, 2, 3, 0.1, -0.1, pi/4], nu: 0.1}
disturbance: {amplitude: [1, 2, 3, 4, 5, 6], omega: 0.3, phase: -pi/2}
trajectory:
  type: planar_sine
  speed: 0.5
  amplitude: 3
  omega: 0.025*pi
  heading: tangent
vehicle: {preset: table1, m0: 130, reaction_torque: main_propeller, sway_roll_coupling: paper_printed}
controller_model: {m0: 120, d2: 200}
controllers:
  edlismc:
    preset: table2
    location: {alpha1: 1, alpha2: [1, 1, 1, 2, 2, 2], eps: 0.5}
    speed: {alpha1: 2, alpha2: 10, eps: 5}
    compensate_reaction_torque: true
    nu_d_dot: backward_difference
    coupling: measured
    anti_windup: conditional
    trigger: {sigma: 0.02, xi: 5, min_interval: 0.2}
  dlismc: {preset: default, cos_theta_min: 0.002}
  pid: {kp: 100, ki: [1, 1, 1, 0, 0, 0], kd: 10}
  dlpid: {kp_location: 0.5, ki_location: 0.01, kp_speed: 300, ki_speed: 100}
solver: {method: bdf, rtol: 1e-6, atol: 1e-7, max_steps: 5000}
claims: {position_m: 0.1, angle_rad: 0.01, linear_velocity_mps: 0.2, angular_velocity_radps: 0.05}
