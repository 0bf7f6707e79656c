# IBIS semiautonomy controller: the default gains (= the in-class defaults of
# libibis/control/include/ibis/control/params.h; test_control checks that they agree).
# The study (docs/study.md#3-the-semiautonomy-algorithm-as-published) fixes only the weights and alpha(n); everything else is a
# reimplementation choice (docs/study.md#44-sub-behaviour-3-modified-vfh-on-the-101-beams), documented in the control headers.
control_rate_hz: 20
semiautonomy_speed_max_mps: 1.4     # the study's nominal run peaks at 1.34 m/s
goal_reach_tolerance_m: 0.5         # paper: goal reached when e <= 0.5 m
track_eff_factor: 1.4               # slip-corrected track / geometric track (skid steer)
# operator_abort_t_s: 100           # operator aborts at this time (none by default)

heading:                            # sub-behaviour 1: turn toward the goal
  gain_per_s: 1
  omega_max_radps: 1                 # was 0.8: turns back to the goal line between obstacles

speed:                              # sub-behaviour 2: common speed V(e, d)
  goal_slowdown_distance_m: 3
  obstacle_stop_distance_m: 1.2     # from the body origin (front edge at 0.65 m)
  obstacle_slowdown_distance_m: 8    # was 6: brake for an obstacle on the path before the VFH (6 m) swerves
  corridor_half_width_m: 0.75       # robot half width 0.425 + margin
  avoid_speed_share: 0.6            # share of V carried by sub-behaviours 3 and 4
  # "nearest obstacle" also beside the path: footprint clearance c scales V by
  # 0.3 + 0.7 clip(c / 4 m): ~0.5-0.8 m/s passing obstacles, never a stop beside one (scanner points
  # and remembered holes/overhangs; live rangefinder echoes already slow the robot through f_4)
  proximity_slowdown_m: 4
  proximity_speed_min: 0.3

vfh:                                # sub-behaviour 3: modified VFH+ on the 101 beams
  sector_width_deg: 5
  span_deg: 90
  robot_radius_m: 0.6               # r_rs = 0.8 m (was 0.77 + 0.3): between half width 0.425 and
  safety_distance_m: 0.2            # half-diagonal 0.77; larger closed every 2-2.5 m gap of the paper scenario
  threshold_low: 1
  threshold_high: 2
  a: 1
  b: 0.027777777777777776          # a - b d_max^2 = 0
  d_max_m: 6                        # was 8: react to the next obstacle (~5 m apart), not the one after
  wide_valley_deg: 15               # was 40: a 20 deg border offset kept the robot 2-3 m off everything
  mu1: 5
  mu2: 2
  mu3: 2
  ground_tolerance_m: 0.5
  density_stop: 6
  narrow_speed_factor: 0.5
  heading_gain_per_s: 1.6666666666666667   # heading.gain_per_s / weights.c3
  omega_max_radps: 1.6666666666666667      # heading.omega_max_radps / weights.c3

braitenberg:                        # sub-behaviour 4: rangefinders -> wheels (crossed inhibition)
  ground_tolerance_m: 0.4
  overhang_clearance_height_m: 1.05 # robot height 0.95 + 0.1
  proximity_near_m: 0.5
  proximity_far_m: 4
  hole_proximity: 0.8
  slow_gain: 1
  turn_gain: 1.5
  side_weight: 0.3
  centre_bias: 0.6                  # tuned: rangefinder-only avoidance must turn off a dead-ahead obstacle
  turn_speed_mps: 1.5               # was 2: side units passing an obstacle 1 m away threw the robot off course
  # short-term memory of holes and overhangs (seen only briefly: a hole while a ground spot lies
  # in it, an overhang right in front); they join the VFH histogram, speed law and follow
  memory_time_s: 20                 # 0 disables
  memory_range_m: 8
  memory_merge_m: 0.25
  # sensors: {FR: {slow: 0.9, left: 0.6, right: 0}}   # optional per-sensor overrides

weights:                            # go to goal and avoid obstacles (paper §3.4)
  c1: 1
  c2: 1
  c3: 0.6
  c4: 0.4

alpha:                              # credibility alpha(n), paper §4
  law: power                        # power | linear | power_n | table

water_tank:                         # behaviour switching, paper §3.6
  enabled: true
  capacity_m: 3
  k_exp: 0.5
  leak_mps: 0.1
  follow_capacity_factor: 2
  leave_progress_m: 0.5
  front_blocked_distance_m: 5       # was 3: a robot stalled 3-4 m before a wall still has it "ahead"
  leave_max_bearing_deg: 90
  leave_max_bearing_no_scanner_deg: 30   # scanner failed: only the front rangefinders look there
  clear_check_distance_m: 5

follow:                             # follow obstacle left/right
  distance_set_m: 1.3
  gain_rad_per_m: 0.6
  max_angle_deg: 45
  front_turn_distance_m: 4.5        # was 2.5: turn off a wall the robot stalled before
  front_turn_angle_deg: 60
  search_angle_deg: 30
  look_ahead_m: 3
  look_behind_m: 1
  weights: {c1: 1, c2: 0.7, c3: 0.6, c4: 0.4}

detection:                          # environment-sensor failure detection, paper §3.5
  enabled: true
  sentinel_m: 0.01                  # type 1: the interface's failure flag in the data path
  sentinel_tolerance_m: 0.000001
  scanner_sentinel_fraction: 0.5    # scanner failed when >= this fraction of beams reads the sentinel
  silence_timeout_periods: 5        # failed after 5 sensor periods without a sample ...
  silence_margin_s: 0.02            # ... plus this
  startup_timeout_s: 0              # a sensor that never reported: 0 = never flagged
  latch_after_out_of_envelope: 0    # type 2 values are only filtered (0 = never flag)
  recovery_valid_samples: 0         # detected failures latch (0 = never recover, as in the study)
