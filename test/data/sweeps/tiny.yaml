# A 6-episode sweep for the tests: nominal, FR and the scanner failing at 1 s, two seeds.
name: tiny
experiment: ../../../experiments/paper/sim1.yaml
factors:
  failed_sensors:
    sets: [[], [FR], [scanner]]
  faults: [{type: comm_error}]
  onset_s: [1.0]
  seeds: [1, 2]
