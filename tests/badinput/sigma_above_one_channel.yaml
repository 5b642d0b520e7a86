name: bad
duration: 10
control_period: 0.1
trajectory:
  type: setpoint
  pose: [0, 0, 0, 0, 0, 0]
controllers:
  edlismc:
    trigger: {sigma: [0.01, 0.01, 0.01, 0.01, 1.5, 0.01]}
