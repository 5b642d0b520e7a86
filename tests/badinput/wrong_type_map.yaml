name: bad
duration: 10
control_period: {value: 0.1}
trajectory:
  type: setpoint
  pose: [0, 0, 0, 0, 0, 0]
