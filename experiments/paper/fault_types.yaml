# The fault vocabulary on the two sensors the study failed: detectable faults (comm_error, off,
# intermittent) against plausible wrong values (type 2: bias, scale, noise, spurious, stuck,
# max-range glitches) that the envelope filter cannot catch.
name: fault_types
experiment: paper_study.yaml    # the study reading's calibrated controller (its runs are replaced by the episodes)
factors:
  failed_sensors:
    sets: [[FR], [FC], [scanner]]
  faults:
    - {type: comm_error}
    - {type: off}
    - {type: stuck}
    - {type: intermittent, period_s: 2.0, duty: 0.5}
    - {type: bias, bias_m: -1.0}
    - {type: scale, scale: 0.6}
    - {type: noise, sigma_m: 0.5}
    - {type: max_range_glitch, probability: 0.3}
    - {type: spurious, probability: 0.2}
    - {type: delayed, delay_s: 0.5}
  onset_s: [1.0]
  seeds: {from: 1, to: 4}
