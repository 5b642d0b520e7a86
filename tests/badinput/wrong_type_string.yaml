name: bad
duration: 10
control_period: fast
trajectory:
  type: setpoint
  pose: [0, 0, 0, 0, 0, 0]
