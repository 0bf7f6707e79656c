# Every single environmental sensor failing (type 1, comm_error) at t = 1 s, plus the nominal
# run, over 4 seeds: the sensitivity ranking of the sensors (README "Sensitivity").
name: single_failures
experiment: paper_study.yaml    # the study reading's calibrated controller (its runs are replaced by the episodes)
factors:
  failed_sensors:
    each_of: [FL, FC, FR, FU, SL, SR, B, scanner, radar_front, radar_left, radar_right]
    include_nominal: true
  # type 1 for the range sensors; a radar has no range to carry the sentinel: it goes silent
  faults: [{type: comm_error, radar: {type: off}}]
  onset_s: [1.0]
  seeds: {from: 1, to: 4}
