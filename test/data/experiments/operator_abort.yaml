# The operator aborts the semiautonomous run at 10 s.
name: operator_abort
world: ../../../maps/paper.yaml
robot: ../../../experiments/robots/ibis.yaml
controller: ../../../experiments/controllers/ibis_default.yaml
operator: {abort_t_s: 10}
runs: [{name: abort, seed: 1}]
