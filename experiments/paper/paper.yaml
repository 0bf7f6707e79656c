# The study's three reported simulations on the paper scenario (docs/indices.md):
#   sim1: all sensors working (Table 1)
#   sim2: the front-right rangefinder FR fails at t = 1 s (Table 2): c4 = 0.4 alpha(1)
#   sim3: the laser scanner fails at t = 1 s (Table 3): c3 = 0
# Failures are the study's type 1 (comm_error): the sensor interface delivers the 0.01 m sentinel.
# `ibis run experiments/paper/paper.yaml` prints each run beside its table and counts how many of
# the 18 pairwise orderings (6 indices x 3 pairs of simulations) match the study's.
name: paper
description: "The study's Simulations 1-3"
world: ../../maps/paper.yaml
robot: ../robots/ibis.yaml
# The controller is the reading chosen by `ibis reconstruct experiments/paper/paper.yaml --readings
# experiments/paper/readings.yaml` (docs/readings.md): failure_cap_rf, today's laws plus half speed
# while a rangefinder failure is detected, its free gains fitted to Simulation 1 alone; sim2 and
# sim3 are predictions. paper_study.yaml keeps the `study` reading (the sensitivity sweeps use it);
# sim1.yaml keeps the default gains.
controller: ../controllers/ibis_reading.yaml
t_max_s: 100
dt_s: 0.01
runs:
  - name: sim1
    seed: 1
    reference: {source: "study Table 1", fitted: true, E_m2s: 8533, S_mps: 0.284, s_m: 28.2, T_s: 38.8, vmax_mps: 1.34, vmean_mps: 0.726}
  - name: sim2
    seed: 1
    faults: [{sensor: FR, type: comm_error, onset_s: 1.0}]
    reference: {source: "study Table 2", E_m2s: 11016, S_mps: 0.116, s_m: 27.7, T_s: 50.0, vmax_mps: 0.68, vmean_mps: 0.555}
  - name: sim3
    seed: 1
    faults: [{sensor: scanner, type: comm_error, onset_s: 1.0}]
    reference: {source: "study Table 3", E_m2s: 10564, S_mps: 0.177, s_m: 28.9, T_s: 47.2, vmax_mps: 0.85, vmean_mps: 0.613}
