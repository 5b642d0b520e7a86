name: bad
duration: 10
control_period: 0.3
trajectory:
  type: setpoint
  pose: [0, 0, 0, 0, 0, 0]
