name: bad
experiment: ../../../experiments/paper/sim1.yaml
factors:
  failed_sensors:
    sets: []
