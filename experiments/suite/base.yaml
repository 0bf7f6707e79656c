# The base experiment of the world suite (suite.yaml): the robot, the study's calibrated controller,
# the loop timing and the run-ending checks. `ibis suite` replaces the world, start, goal, Tmax and
# runs per generated world (docs/worlds.md).
name: suite_base
world: ../../maps/paper.yaml
robot: ../robots/ibis.yaml
controller: ../controllers/ibis_calibrated.yaml
t_max_s: 100
dt_s: 0.01
# A quarter of the footprint over a pit is a fall; a corner out of the bounds ends the run; no 0.25 m
# of progress on the best distance to the goal for 25 s is "stuck".
checks: {fall_fraction: 0.25, bounds: true, stuck_time_s: 25, stuck_progress_m: 0.25}
runs: [{name: base, seed: 1}]
