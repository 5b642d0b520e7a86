# A small check: hold a pose against the paper's disturbances.
name: setpoint
description: "Station keeping at (5, -3, 4) m, heading pi/4, against the Sec. 5.1 disturbances"
duration: 60
control_period: 0.1
thrust_limit: 200
initial_state:
  eta: [0, 0, 0, 0.1, -0.1, 0]
  nu: 0
disturbance:
  amplitude: [10, 9, 3, 4, 2, 6]
  omega: [0.6, 0.5, 0.4, 0.45, 0.3, 0.1]
trajectory:
  type: setpoint
  pose: [5, -3, 4, 0, 0, pi/4]
