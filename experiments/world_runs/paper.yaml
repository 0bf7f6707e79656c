# Shipped-world experiment (test/unit/experiment/test_closed_loop.cpp runs it: goal, no contact,
# clearance > 0.2 m, deterministic). The paper scenario (maps/paper.yaml) with the default controller; sim1 is the same world scored against the study.
name: paper
world: ../../maps/paper.yaml
robot: ../robots/ibis.yaml
controller: ../controllers/ibis_default.yaml
t_max_s: 100
dt_s: 0.01
runs:
  - {name: paper, seed: 1}
