# The study's Simulation 1 (experiments/paper/sim1.yaml) with the robust controller of the world
# suite (experiments/controllers/robust.yaml): does the robust file still reproduce Table 1?
# docs/worlds.md#the-robust-controller.
name: sim1_robust
description: "Simulation 1 of the study with the robust controller"
world: ../../maps/paper.yaml
robot: ../robots/ibis.yaml
controller: ../controllers/robust.yaml
t_max_s: 100
dt_s: 0.01
reference: {source: "study Table 1", E_m2s: 8533, S_mps: 0.284, s_m: 28.2, T_s: 38.8, vmax_mps: 1.34, vmean_mps: 0.726}
runs:
  - {name: sim1, seed: 1}
