name: bad
duration: 100
control_period: 20
trajectory:
  type: setpoint
  pose: [0, 0, 0, 0, 0, 0]
