name: bad
duration: 10
control_period: 0.1
trajectory:
  type: setpoint
  pose: [0, 0, 0, 0, 0, 0]
claims: {position_m: -0.05, angle_rad: 0.005, linear_velocity_mps: 0.2, angular_velocity_radps: 0.02}
