# Shipped-world experiment (test/unit/experiment/test_closed_loop.cpp runs it: goal, no contact,
# clearance > 0.2 m, deterministic). Goal behind the closed end of a U pocket facing the start: the WaterTank must switch to follow-obstacle.
name: u_trap
world: ../../maps/u_trap.yaml
robot: ../robots/ibis.yaml
controller: ../controllers/ibis_default.yaml
t_max_s: 100
dt_s: 0.01
runs:
  - {name: u_trap, seed: 1}
