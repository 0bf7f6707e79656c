# Bad experiment fixture: the operator aborts after t_max_s (line 7)
name: abort
world: ../../../maps/paper.yaml
robot: ../../../experiments/robots/ibis.yaml
controller: ../../../experiments/controllers/ibis_default.yaml
t_max_s: 50
operator: {abort_t_s: 60}
runs: [{name: r1, seed: 1}]
