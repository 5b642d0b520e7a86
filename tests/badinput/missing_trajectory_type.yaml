name: bad
duration: 10
control_period: 0.1
trajectory:
  pose: [0, 0, 0, 0, 0, 0]
