name: fuzz_seed_line
duration: 1
trajectory:
  type: line
  start:
    - 0
    - 0
    - 2
    - 0
    - 0
    - 0.2
  rate: [0.5, 0, 0, 0, 0, 0]
