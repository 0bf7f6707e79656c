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
# The `study` reading (docs/readings.md): paper.yaml with the controller it had before `ibis
# reconstruct` chose failure_cap_rf. The sensitivity sweeps (single_failures, onset_times,
# fault_types, gps_failures, multi_failures) run on it, so that their shipped results stand.
# The controller's free gains are fitted to Simulation 1 alone (`ibis calibrate experiments/paper/paper.yaml
# --base experiments/controllers/ibis_default.yaml`; the file's header records the fit).
controller: ../controllers/ibis_calibrated.yaml
t_max_s: 100
dt_s: 0.01
runs:
  - name: sim1
    seed: 1
    reference: {source: "study Table 1", E_m2s: 8533, S_mps: 0.284, s_m: 28.2, T_s: 38.8, vmax_mps: 1.34, vmean_mps: 0.726}
  - name: sim2
    seed: 1
    faults: [{sensor: FR, type: comm_error, onset_s: 1.0}]
    reference: {source: "study Table 2", E_m2s: 11016, S_mps: 0.116, s_m: 27.7, T_s: 50.0, vmax_mps: 0.68, vmean_mps: 0.555}
  - name: sim3
    seed: 1
    faults: [{sensor: scanner, type: comm_error, onset_s: 1.0}]
    reference: {source: "study Table 3", E_m2s: 10564, S_mps: 0.177, s_m: 28.9, T_s: 47.2, vmax_mps: 0.85, vmean_mps: 0.613}
