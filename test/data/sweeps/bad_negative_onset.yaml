name: bad
experiment: ../../../experiments/paper/sim1.yaml
factors:
  onset_s: [1.0, -2.0]
