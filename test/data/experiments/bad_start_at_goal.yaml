# Bad experiment fixture: the goal 0.2 m from the start, inside the goal tolerance (line 6)
name: same
world: ../../../maps/paper.yaml
robot: ../../../experiments/robots/ibis.yaml
controller: ../../../experiments/controllers/ibis_default.yaml
start: {x_m: 25.5, y_m: 0.2, yaw_deg: 0}
runs: [{name: r1, seed: 1}]
