# Bad experiment fixture: the start 0.55 m from box b1, clear of a 0.43 m disc, but the robot (1.3 m long, turned 90 deg) overlaps it (line 6)
name: footprint
world: ../../../maps/paper.yaml
robot: ../../../experiments/robots/ibis.yaml
controller: ../../../experiments/controllers/ibis_default.yaml
start: {x_m: 5.0, y_m: -0.25, yaw_deg: 90}
runs: [{name: r1, seed: 1}]
