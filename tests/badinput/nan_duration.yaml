name: bad
duration: .nan
control_period: 0.1
trajectory:
  type: setpoint
  pose: [0, 0, 0, 0, 0, 0]
