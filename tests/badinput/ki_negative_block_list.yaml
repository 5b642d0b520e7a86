name: bad
duration: 10
control_period: 0.1
trajectory:
  type: setpoint
  pose: [0, 0, 0, 0, 0, 0]
controllers:
  dlpid:
    ki_speed:
      - 1
      - 1
      - -3
      - 1
      - 1
      - 1
