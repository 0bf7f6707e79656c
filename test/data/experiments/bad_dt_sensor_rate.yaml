# Bad experiment fixture: dt_s longer than the 100 Hz IMU period (line 6)
name: rates
world: ../../../maps/paper.yaml
robot: ../../../experiments/robots/ibis.yaml
controller: ../../../experiments/controllers/ibis_default.yaml
dt_s: 0.05
runs: [{name: r1, seed: 1}]
