# The study's future work: multi-sensor failures. All 256 subsets of {7 rangefinders, scanner}
# x 10 onset times x 4 seeds = 10,240 episodes of the paper scenario.
name: multi_failures
experiment: paper_study.yaml    # the study reading's calibrated controller (its runs are replaced by the episodes)
factors:
  failed_sensors:
    subsets_of: [FL, FC, FR, FU, SL, SR, B, scanner]
  faults: [{type: comm_error}]
  onset_s: [0.5, 1, 2, 3, 5, 7.5, 10, 15, 20, 30]
  seeds: {from: 1, to: 4}
