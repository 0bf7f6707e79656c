# Shipped-world experiment (test/unit/experiment/test_closed_loop.cpp runs it: goal, no contact,
# clearance > 0.2 m, deterministic). 27 staggered boxes and cylinders on a 4 m grid: dense avoidance, no switching needed.
name: cluttered
world: ../../maps/cluttered.yaml
robot: ../robots/ibis.yaml
controller: ../controllers/ibis_default.yaml
t_max_s: 100
dt_s: 0.01
runs:
  - {name: cluttered, seed: 1}
