# `ibis sensitivity experiments/paper/sobol_sensors.yaml`: which environmental sensor's failure
# matters, and how much through interactions, when each of the 11 may fail at its own time.
# Each sensor's onset is uniform in [0, Tmax]: a failure after the goal is reached is no failure
# (common random numbers make such an episode identical to the one without it). Sobol indices
# (Saltelli), N = 512 base samples: 512 x (2 x 11 + 2) = 12,288 episodes. README "Sensitivity".
name: sobol_sensors
description: "11 environmental sensors, each failing (comm_error; radars off) at a uniform time in [0, 100 s]"
experiment: paper.yaml          # the calibrated controller, as single_failures.yaml
method: sobol
samples: 512
sampling_seed: 1
seed: 1
fault: {type: comm_error}
factors:
  - {sensor: FL}
  - {sensor: FC}
  - {sensor: FR}
  - {sensor: FU}
  - {sensor: SL}
  - {sensor: SR}
  - {sensor: B}
  - {sensor: scanner}
  - {sensor: radar_front}
  - {sensor: radar_left}
  - {sensor: radar_right}
outputs: [T_s, reached, E_m2s, vmax_mps, vmean_mps, collisions, min_clearance_m]
bootstrap: 1000
confidence: 0.95
