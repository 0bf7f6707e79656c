# GPS faults and the teleoperation handover (docs/study.md#48-failure-detection): each GPS fault type at several onsets.
# The integrity monitor hands over when the fix is lost or the position / goal distance jumps by
# more than 10 m between iterations; the operator then stops and waits (the default model), so the
# run ends short of the goal: `handovers`, `handover_t_s`, `handover_latency_s` and
# `teleop_distance_m` in results.csv tell how each fault was caught. A 9 m jump and a slow drift
# are not caught by the study's rule: the EKF absorbs them and the robot drives on a biased pose.
name: gps_failures
experiment: paper_study.yaml    # the study reading's calibrated controller (its runs are replaced by the episodes)
factors:
  failed_sensors:
    sets: [[], [gps]]
  faults:
    - {type: no_fix}
    - {type: jump, east_m: 11, north_m: 0}
    - {type: jump, east_m: 9, north_m: 0}
    - {type: drift, drift_east_mps: 0.5, drift_north_mps: 0}
    - {type: jam, jam_duration_s: 3, jam_sigma_m: 3, jam_flap_probability: 0.3}
    - {type: delayed, delay_s: 1.0}
  onset_s: [2, 5, 10, 20]
  seeds: {from: 1, to: 2}
