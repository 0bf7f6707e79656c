# Bad experiment fixture: 1e8 simulation steps (t_max_s / dt_s; line 6)
name: steps
world: ../../../maps/paper.yaml
robot: ../../../experiments/robots/ibis.yaml
controller: ../../../experiments/controllers/ibis_default.yaml
t_max_s: 100000
dt_s: 0.001
runs: [{name: r1, seed: 1}]
