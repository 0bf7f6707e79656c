# The shipped world suite: 9 kinds x 5 difficulties x 7 seeds = 315 generated worlds, made on the
# fly by `ibis suite` (the same bytes every time; each is written to OUT/worlds/). docs/worlds.md.
#   ibis suite experiments/suite/suite.yaml --faults experiments/suite/failures.yaml --out results/suite
name: suite
experiment: base.yaml
# The optimum time of the BARN score: the exact shortest path at the study's speed cap
# (semiautonomy_speed_max_mps of the calibrated controller, rounded).
speed_cap_mps: 1.31
# Tmax per world: 30 s + 3 x the optimum time (a run without progress ends earlier: base.yaml checks).
t_max: {base_s: 30, per_optimum_s: 3}
controllers:
  ibis: {type: ibis}                                                  # the study's controller (base.yaml)
  ibis_robust: {type: ibis, controller: ../controllers/robust.yaml}   # the robust options on (docs/worlds.md)
  mrpt_reactive: {type: mrpt_reactive}
  path_tracker: {type: path_tracker}
default_controllers: [ibis, mrpt_reactive, path_tracker]
grid:
  kinds: [field, corridor, gap_wall, u_trap, long_wall, ditch, overhang, reversed_start, thin_wall_goal]
  difficulties: [0.0, 0.25, 0.5, 0.75, 1.0]
  seeds: {from: 1, to: 7}
