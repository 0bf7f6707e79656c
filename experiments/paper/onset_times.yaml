# When does a failure hurt most? FR and the scanner failing at onsets from 0 to 30 s.
name: onset_times
experiment: paper_study.yaml    # the study reading's calibrated controller (its runs are replaced by the episodes)
factors:
  failed_sensors:
    sets: [[], [FR], [scanner], [FR, scanner]]
  faults: [{type: comm_error}]
  onset_s: [0, 1, 2.5, 5, 7.5, 10, 15, 20, 25, 30]
  seeds: {from: 1, to: 4}
