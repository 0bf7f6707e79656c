# Bad experiment fixture: a run name that would leave the output folder (line 6)
name: names
world: ../../../maps/paper.yaml
robot: ../../../experiments/robots/ibis.yaml
controller: ../../../experiments/controllers/ibis_default.yaml
runs: [{name: ../../escape, seed: 1}]
