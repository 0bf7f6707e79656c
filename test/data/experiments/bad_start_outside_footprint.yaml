# Bad experiment fixture: the robot's footprint reaches outside the world bounds (x_min_m -5; line 6)
name: edge
world: ../../../maps/paper.yaml
robot: ../../../experiments/robots/ibis.yaml
controller: ../../../experiments/controllers/ibis_default.yaml
start: {x_m: -4.7, y_m: 0, yaw_deg: 0}
runs: [{name: r1, seed: 1}]
