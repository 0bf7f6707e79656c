# Bad experiment fixture: a fault that starts after t_max_s (line 8)
name: onset
world: ../../../maps/paper.yaml
robot: ../../../experiments/robots/ibis.yaml
controller: ../../../experiments/controllers/ibis_default.yaml
t_max_s: 30
faults:
  - {sensor: FR, type: comm_error, onset_s: 40}
runs: [{name: r1, seed: 1}]
