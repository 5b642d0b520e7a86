name: bad
duration: 10
control_period: 0.1
trajectory:
  type: helix
  radius: 1e7
