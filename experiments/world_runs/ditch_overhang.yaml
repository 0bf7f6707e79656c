# Shipped-world experiment (test/unit/experiment/test_closed_loop.cpp runs it: goal, no contact,
# clearance > 0.2 m, deterministic). A ditch and a low bar across the line: the rangefinder hole/overhang rules (and their memory) must keep the robot out.
name: ditch_overhang
world: ../../maps/ditch_overhang.yaml
robot: ../robots/ibis.yaml
controller: ../controllers/ibis_default.yaml
t_max_s: 100
dt_s: 0.01
runs:
  - {name: ditch_overhang, seed: 1}
