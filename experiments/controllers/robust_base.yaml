# The robust IBIS controller of the world suite (docs/worlds.md#the-robust-controller), before
# calibration: the calibrated study controller (ibis_calibrated.yaml) with the robust sub-behaviour
# variants and the robust options switched on. experiments/controllers/robust.yaml is this file
# with its free gains refitted to Simulation 1:
#   ibis calibrate experiments/suite/sim1_robust.yaml --base experiments/controllers/robust_base.yaml --out experiments/controllers/robust.yaml
control_rate_hz: 20
semiautonomy_speed_max_mps: 1.3129159429874258
goal_reach_tolerance_m: 0.5
track_eff_factor: 1.3999999999999999
heading:
  gain_per_s: 0.83166175797857744
  omega_max_radps: 1
speed:
  goal_slowdown_distance_m: 5.5080849321441354
  goal_speed_factor_min: 0.3
  obstacle_stop_distance_m: 1.2
  obstacle_slowdown_distance_m: 8.9783878274615745
  corridor_half_width_m: 0.55
  corridor_half_width_no_scanner_m: 0.75
  avoid_speed_share: 0.59999999999999998
  proximity_slowdown_m: 8
  proximity_speed_min: 0.55118185110222351
  passage_side_gap_m: 1.5
vfh:
  sector_width_deg: 5
  span_deg: 90
  robot_radius_m: 0.45
  safety_distance_m: 0.1
  threshold_low: 1
  threshold_high: 2
  a: 1
  b: 0.027777777777777776
  d_max_m: 6
  wide_valley_deg: 14.999999999999998
  mu1: 5
  mu2: 2
  mu3: 2
  ground_tolerance_m: 0.5
  density_stop: 6
  narrow_speed_factor: 0.5
  heading_gain_per_s: 1.3861029299642957
  omega_max_radps: 1.6666666666666667
braitenberg:
  ground_tolerance_m: 0.40000000000000002
  overhang_clearance_height_m: 1.05
  proximity_near_m: 0.5
  proximity_far_m: 4
  hole_proximity: 0.80000000000000004
  slow_gain: 1
  turn_gain: 1.5
  side_weight: 0.29999999999999999
  centre_bias: 0.59999999999999998
  turn_speed_mps: 1.5
  memory_time_s: 20
  memory_range_m: 8
  memory_merge_m: 0.25
weights:
  c1: 1
  c2: 1
  c3: 0.59999999999999998
  c4: 0.40000000000000002
alpha:
  law: power
water_tank:
  enabled: true
  capacity_m: 3
  k_exp: 0.5
  leak_mps: 0.10000000000000001
  follow_capacity_factor: 2
  leave_progress_m: 0.5
  front_blocked_distance_m: 5
  leave_max_bearing_deg: 90
  leave_max_bearing_no_scanner_deg: 29.999999999999996
  clear_check_distance_m: 5
follow:
  distance_set_m: 1.3
  gain_rad_per_m: 0.59999999999999998
  max_angle_deg: 45
  front_turn_distance_m: 4.5
  front_turn_angle_deg: 59.999999999999993
  search_angle_deg: 29.999999999999996
  look_ahead_m: 3
  look_behind_m: 1
  weights:
    c1: 1
    c2: 0.69999999999999996
    c3: 0.59999999999999998
    c4: 0.40000000000000002
detection:
  enabled: true
  sentinel_m: 0.01
  sentinel_tolerance_m: 9.9999999999999995e-07
  scanner_sentinel_fraction: 0.5
  silence_timeout_periods: 5
  silence_margin_s: 0.02
  startup_timeout_s: 0
  latch_after_out_of_envelope: 0
  recovery_valid_samples: 0
# The robust variants (libibis/control/src/sub_behaviours_robust.cpp): goal_aware = heading-aware
# speed in the three speed-carrying slots (turn on the spot when the target is > 60 deg off the
# heading), the corridor-entry rule in the Braitenberg map (never both wheels backwards while the way
# ahead is clear), and nothing beyond the goal counts (the speed law's obstacle, the VFH histogram,
# the Braitenberg map's convex hazards).
sub_behaviours: {goal_heading: study, speed: goal_aware, vfh: goal_aware, braitenberg: goal_aware}
# The robust options (robust: section; libibis/control/src/ibis_controller.cpp, water_tank.cpp):
# obstacle memory for the scanner's blind sectors, a stalled drive (body contact anywhere) as a
# bumper event, the DistBug leave rule of the follow behaviours, a deadlock (an overflow with
# nothing ahead) followed on the nearest obstacle's side, the overhang kept inside the
# up-tilted rangefinder's minimum range (backing off instead of turning into it), and route
# guidance: sub-behaviour 1 and the WaterTank steer for a point on the shortest route over the
# controller's own obstacle map (MRPT occupancy grid, wavefront planner; unseen cells free), and the
# footprint guard: a command whose sweep (for the stopping time) meets a perceived or mapped
# obstacle is replaced by the nearest safe share of its speed and turn, a creep straight ahead, or
# a stop.
# The path corridor of the speed law (speed.corridor_half_width_m) and the VFH's enlargement
# (vfh.robot_radius_m + vfh.safety_distance_m) are the body's half-width plus 0.125 m (0.55 m):
# with the study's corridor (0.75 m) and an enlargement of 1.03 m (the former fit) a 1.6 m passage
# reads as closed. While the scanner is failed the corridor stays 0.75 m
# (speed.corridor_half_width_no_scanner_m): the rangefinders' rays see little beside the way.
# The goal ramp keeps 30 % of the speed to the goal (speed.goal_speed_factor_min; the study's
# linear ramp to 0 makes the last metres a crawl that outlasts the time limit beside walls)
# (docs/worlds.md#the-robust-controller).
robust:
  blind_memory_s: 10
  blind_memory_range_m: 3
  blind_memory_merge_m: 0.15
  contact_stop: true
  stall_time_s: 0.5
  stall_ratio: 0.2
  stall_command_mps: 0.2
  follow_leave: best_distance
  deadlock_follow: true
  deadlock_clearance_m: 2
  overhang_keep: true
  overhang_keep_band_m: 0.5
  overhang_sweep_margin_m: 0.15
  overhang_backoff_mps: 0.3
  route_guidance: true
  route: {resolution_m: 0.1, radius_m: 0.75, margin_m: 8, lookahead_m: 2, replan_s: 1}
  footprint_guard: true
  footprint_guard_margin_m: 0.15
  footprint_guard_decel_mps2: 1
  footprint_guard_latency_s: 0.5
  footprint_guard_creep_mps: 0.3
  recovery_after_s: 1
  recovery_hold_s: 2
  recovery_speed_mps: 0.3
