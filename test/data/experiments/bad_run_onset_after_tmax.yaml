# Bad experiment fixture: a run's own fault starts at t_max_s (line 8)
name: run_onset
world: ../../../maps/paper.yaml
robot: ../../../experiments/robots/ibis.yaml
controller: ../../../experiments/controllers/ibis_default.yaml
t_max_s: 30
runs:
  - {name: r1, seed: 1, faults: [{sensor: FL, type: comm_error, onset_s: 30}]}
