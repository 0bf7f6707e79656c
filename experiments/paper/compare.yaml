# `ibis compare experiments/paper/compare.yaml`: the study's three conditions (nominal, FR failed
# at 1 s, scanner failed at 1 s) driven by IBIS, a path tracker on the exact shortest path and on
# each OMPL planner's path, and MRPT's CReactiveNavigationSystem fed by the same (faulted) scanner.
name: compare
description: "IBIS against planned baselines and MRPT's reactive navigator, with and without the study's failures"
world: ../../maps/paper.yaml
robot: ../robots/ibis.yaml
controller: ../controllers/ibis_calibrated.yaml   # as paper.yaml
t_max_s: 100
dt_s: 0.01
runs:
  - name: sim1
    seed: 1
  - name: sim2
    seed: 1
    faults: [{sensor: FR, type: comm_error, onset_s: 1.0}]
  - name: sim3
    seed: 1
    faults: [{sensor: scanner, type: comm_error, onset_s: 1.0}]
