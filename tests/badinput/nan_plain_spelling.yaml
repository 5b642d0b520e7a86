name: bad
duration: 10
control_period: nan
trajectory:
  type: setpoint
  pose: [0, 0, 0, 0, 0, 0]
