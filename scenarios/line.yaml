# A small check: straight line north at 0.5 m/s, constant attitude, no disturbance.
name: line
description: "Straight line x_d = 2 + 0.5 t at 2 m depth, heading north, from a 2 m offset"
duration: 40
control_period: 0.1
thrust_limit: 200
initial_state:
  eta: [0, 2, 3, 0, 0, 0.2]
  nu: 0
trajectory:
  type: line
  start: [2, 0, 2, 0, 0, 0]       # [m, rad]
  rate: [0.5, 0, 0, 0, 0, 0]      # [m/s, rad/s]
