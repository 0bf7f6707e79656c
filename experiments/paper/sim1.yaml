# The study's Simulation 1: all sensors working, composite behaviour "go to goal and avoid
# obstacles" on the paper scenario (maps/paper.yaml). The reference row is the study's Table 1.
name: sim1
description: "Simulation 1 of the study: nominal run, no sensor failure"
world: ../../maps/paper.yaml
robot: ../robots/ibis.yaml
controller: ../controllers/ibis_default.yaml
t_max_s: 100          # the study's Tmax
dt_s: 0.01            # physics step; sensors and controller run at the rates of the robot/controller files
reference: {source: "study Table 1", E_m2s: 8533, S_mps: 0.284, s_m: 28.2, T_s: 38.8, vmax_mps: 1.34, vmean_mps: 0.726}
runs:
  - {name: sim1, seed: 1}
