# A factor that cannot act: the front radar feeds none of IBIS's sub-behaviours, so its failure
# time must get ST = 0 (exactly, with common random numbers) beside the scanner's.
name: inert
experiment: ../../../experiments/paper/sim1.yaml
method: sobol
samples: 8
sampling_seed: 3
seed: 1
fault: {type: comm_error}
factors:
  - {sensor: scanner}
  - {sensor: radar_front}
outputs: [T_s, E_m2s, collisions]
bootstrap: 100
