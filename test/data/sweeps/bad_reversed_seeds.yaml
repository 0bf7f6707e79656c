name: bad
experiment: ../../../experiments/paper/sim1.yaml
factors:
  seeds: {from: 5, to: 2}
