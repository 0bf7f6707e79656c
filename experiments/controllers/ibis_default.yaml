# IBIS semiautonomy controller: the default gains (written by `ibis defaults controller`;
# a test checks that this file is exactly what it prints). Each key: its meaning, unit and range.
# The study fixes only the weights and alpha(n) (docs/study.md#3-the-semiautonomy-algorithm-as-published);
# every other gain is a reimplementation choice, documented in docs/parameters.md.

control_rate_hz: 20  # control steps per second; Hz in (0, 1000]
semiautonomy_speed_max_mps: 1.4  # cap on each wheel command in semiautonomy (the study's run peaks at 1.34 m/s); m/s in (0, 10]
goal_reach_tolerance_m: 0.5  # goal reached when e <= this (paper: 0.5 m); m in (0, 100]
track_eff_factor: 1.4  # effective (slip-corrected) track / geometric track; in [1, 5]
heading:  # sub-behaviour 1: turn toward the goal bearing
  gain_per_s: 1  # K_psi: omega = K_psi * heading error (vfh.heading_gain_per_s = K_psi / c3 follows in calibration); 1/s in (0, 100]
  omega_max_radps: 1  # saturation of omega (was 0.8: turn back to the goal line between obstacles); rad/s in (0, 20]
speed:  # sub-behaviour 2: common speed V(goal distance, nearest obstacle)
  goal_slowdown_distance_m: 3  # V ramps down linearly inside this goal distance; m in (0, 100]
  goal_speed_factor_min: 0  # ... but the goal factor is at least this (0: down to 0 at the goal); in [0, 1]
  obstacle_stop_distance_m: 1.2  # V = 0 when the nearest obstacle ahead is this close (from the body origin); m in [0, 100]
  obstacle_slowdown_distance_m: 8  # V ramps down inside this distance (was 6: brake before the VFH swerves); > obstacle_stop_distance_m; m in [0, 100]
  corridor_half_width_m: 0.75  # half width of the path corridor (robot half width 0.425 + margin); m in (0, 10]
  corridor_half_width_no_scanner_m: 0  # ... while the scanner is failed (0: the same); m in [0, 10]
  avoid_speed_share: 0.6  # share sigma of V carried by sub-behaviours 3 and 4; in [0, 1]
  proximity_slowdown_m: 4  # footprint clearance below which V ramps down (obstacles beside the path); m in (0, 100]
  proximity_speed_min: 0.3  # share of V kept right beside an obstacle; in [0, 1]
  passage_side_gap_m: 0  # obstacles beside the body on both sides within this of its sides: a passage, no proximity factor (0: off); m in [0, 5]
vfh:  # sub-behaviour 3: modified VFH+ on the scanner beams
  sector_width_deg: 5  # histogram sector width; deg in (0, 30]
  span_deg: 90  # histogram covers body directions [-span, +span]; 2 span a multiple of the sector; deg in (0, 180]
  robot_radius_m: 0.6  # robot radius of the obstacle enlargement (r_rs = radius + safety); m in (0, 10]
  safety_distance_m: 0.2  # safety distance of the obstacle enlargement; m in [0, 10]
  threshold_low: 1  # binary histogram hysteresis: free below; in [0, 1000]
  threshold_high: 2  # blocked above (>= threshold_low); in between: previous state; in [0, 1000]
  a: 1  # magnitude m = a - b d^2 (clipped >= 0); in (0, 1000]
  b: 0.027777777777777776  # a - b d_max^2 = 0; 1/m^2 in [0, 1000]
  d_max_m: 6  # beams farther than this are ignored (was 8: react to the next obstacle); m in (0, 80]
  wide_valley_deg: 15  # s_max: wider valleys are wide; the candidate sits s_max/2 inside the border; deg in (0, 180]
  mu1: 5  # cost weight of the target direction (mu1 > mu2 + mu3); in [0, 1000]
  mu2: 2  # cost weight of the current heading; in [0, 1000]
  mu3: 2  # cost weight of the previous direction; in [0, 1000]
  ground_tolerance_m: 0.5  # a beam is an obstacle when shorter than its ground range - this; m in [0, 10]
  density_stop: 6  # h_m: polar density ahead that stops the VFH speed; in (0, 1000]
  narrow_speed_factor: 0.5  # speed factor in a narrow valley; in [0, 1]
  heading_gain_per_s: 1.6666666666666667  # K3 = heading.gain_per_s / c3; 1/s in (0, 100]
  omega_max_radps: 1.6666666666666667  # heading.omega_max_radps / c3; rad/s in (0, 20]
braitenberg:  # sub-behaviour 4: rangefinders -> wheels (Braitenberg 3b, crossed inhibition)
  ground_tolerance_m: 0.4  # |reading - expected ground range| within this: ground; m in [0, 10]
  overhang_clearance_height_m: 1.05  # robot height 0.95 + margin 0.1; m in (0, 10]
  proximity_near_m: 0.5  # proximity 1 at this horizontal distance; m in [0, 100]
  proximity_far_m: 4  # proximity 0 beyond this (> proximity_near_m); m in [0, 100]
  hole_proximity: 0.8  # proximity of a detected hole; in [0, 1]
  slow_gain: 1  # default slow weight = slow_gain * max(0, cos yaw); in [0, 10]
  turn_gain: 1.5  # default crossed weight = turn_gain * max(0, -/+ sin yaw) * max(cos yaw, side_weight); in [0, 10]
  side_weight: 0.3  # floor of the cos yaw factor of the crossed weight; in [0, 1]
  centre_bias: 0.6  # centre sensors also inhibit the left wheels (turn left on ties); in [0, 10]
  turn_speed_mps: 1.5  # wheel speed scale of the crossed inhibition (was 2); m/s in [0, 10]
  memory_time_s: 20  # memory of holes and overhangs seen by the rangefinders (0: none); s in [0, 1000]
  memory_range_m: 8  # forget hazards farther than this from the robot; m in (0, 100]
  memory_merge_m: 0.25  # a new hazard this close to a remembered one refreshes it; m in (0, 10]
weights:  # weights c1..c4 of the composite behaviour
  c1: 1  # goal heading; in [0, 2]
  c2: 1  # speed; in [0, 2]
  c3: 0.6  # VFH (scanner); 0 when the scanner has failed; in [0, 2]
  c4: 0.4  # Braitenberg (rangefinders); times alpha(n); in [0, 2]
alpha:  # credibility coefficient alpha(n) of the rangefinders, n = failed units
  law: power  # the law of alpha(n); one of: power, linear, power_n, table
water_tank:  # WaterTank behaviour switching
  enabled: true  # false: never switch to a follow behaviour
  capacity_m: 3  # overflow level (metres of lost progress); m in (0, 1000]
  k_exp: 0.5  # expected progress = k_exp * v_ref * dt; in [0, 2]
  leak_mps: 0.1  # leak of the tank; m/s in [0, 10]
  follow_capacity_factor: 2  # capacity multiplier while following an obstacle; in [1, 100]
  leave_progress_m: 0.5  # leave follow when e < e_at_switch - this and the goal is clear; m in [0, 100]
  front_blocked_distance_m: 5  # obstacle ahead: nearest corridor obstacle closer than this (was 3); m in (0, 100]
  leave_max_bearing_deg: 90  # goal bearing within this to be judged clear; deg in (0, 180]
  leave_max_bearing_no_scanner_deg: 30  # the same with the scanner failed (only the front rangefinders look there); deg in (0, 180]
  clear_check_distance_m: 5  # corridor toward the goal checked up to this distance; m in (0, 100]
follow:  # follow-obstacle behaviours (left/right, at a set lateral distance)
  distance_set_m: 1.3  # lateral distance from the body axis to the obstacle; m in (0, 20]
  gain_rad_per_m: 0.6  # heading correction per metre of lateral error; rad/m in (0, 100]
  max_angle_deg: 45  # largest heading correction; deg in (0, 90]
  front_turn_distance_m: 4.5  # obstacle ahead closer than this: turn away from it (was 2.5); m in (0, 50]
  front_turn_angle_deg: 60  # turn away by this angle; deg in (0, 90]
  search_angle_deg: 30  # obstacle lost: arc toward its side; deg in [0, 90]
  look_ahead_m: 3  # side window along x_B, ahead; m in (0, 50]
  look_behind_m: 1  # side window along x_B, behind; m in [0, 50]
  weights:  # weights c1..c4 of the composite behaviour
    c1: 1  # goal heading; in [0, 2]
    c2: 0.7  # speed; in [0, 2]
    c3: 0.6  # VFH (scanner); 0 when the scanner has failed; in [0, 2]
    c4: 0.4  # Braitenberg (rangefinders); times alpha(n); in [0, 2]
detection:  # failure detection of the environment sensors
  enabled: true  # false: only externally forced health flags count
  sentinel_m: 0.01  # the interface's failure flag in the data path (type 1); m in [0, 100]
  sentinel_tolerance_m: 1e-06  # a reading this close to the sentinel is the sentinel; m in [0, 1]
  scanner_sentinel_fraction: 0.5  # scanner failed when at least this fraction of beams reads the sentinel; in (0, 1]
  silence_timeout_periods: 5  # failed after this many sensor periods without a sample ...; in (0, 1e+06]
  silence_margin_s: 0.02  # ... plus this margin; s in [0, 100]
  startup_timeout_s: 0  # a sensor that never reported is failed after this (0: never); s in [0, 1e+06]
  latch_after_out_of_envelope: 0  # consecutive out-of-envelope samples that flag a sensor (0: never); in [0, 1e+06]
  recovery_valid_samples: 0  # consecutive valid samples that clear a failure (0: never, the study); in [0, 1e+06]
sub_behaviours:  # the registered variant in each sub-behaviour slot (study: the reconstruction)
  goal_heading: study  # variant of sub-behaviour 1
  speed: study  # variant of sub-behaviour 2
  vfh: study  # variant of sub-behaviour 3
  braitenberg: study  # variant of sub-behaviour 4
readings:  # parameters of the candidate readings of the study's unpublished laws (docs/readings.md)
  failure_speed_factor: 0.5  # speed variants failure_cap(_rf): V times this while a failure is detected; in [0, 1]
  failed_proximity: 1  # Braitenberg variant failed_max_proximity: the proximity a failed rangefinder reads as; in [0, 1]
robust:  # options beyond the study (docs/worlds.md#the-robust-controller); the defaults are the study
  blind_memory_s: 0  # keep scanner obstacle points that left its field of view this long (0: off); s in [0, 1000]
  blind_memory_range_m: 3  # only scanner points this close to the robot are kept; m in (0, 100]
  blind_memory_merge_m: 0.15  # a point this close to a kept one refreshes it; m in (0, 10]
  contact_stop: false  # a stalled drive (body contact anywhere) is a bumper event: emergency stop
  stall_time_s: 0.5  # the drive is stalled after this long ...; s in (0, 100]
  stall_ratio: 0.2  # ... with a wheel's encoder speed below this share of its command ...; in [0, 1]
  stall_command_mps: 0.2  # ... and the command at least this; m/s in (0, 10]
  follow_leave: study  # leave rule of the follow behaviours: study (below the switch distance) or best_distance (DistBug); one of: study, best_distance
  overhang_keep: false  # keep an overhang lost inside the up-tilted rangefinder's minimum range; back off instead of turning into it
  overhang_keep_band_m: 0.5  # an overhang seen within this of the minimum range and then lost is inside it; m in [0, 100]
  overhang_sweep_margin_m: 0.15  # a kept overhang within half-diagonal + this, ahead: no turning; m in [0, 100]
  overhang_backoff_mps: 0.3  # backing-off speed while a kept overhang is in the turning sweep; m/s in [0, 2]
  deadlock_follow: false  # an overflow with nothing ahead follows the nearest obstacle on its side (the study stays in goal-seeking)
  deadlock_clearance_m: 2  # ... if one is within this of the footprint; m in (0, 100]
  route_guidance: false  # steer for a point on the shortest route over the controller's own obstacle map (MRPT grid and wavefront planner), not straight for the goal
  footprint_guard: false  # sweep the body along each command for its stopping time; a command that touches a perceived obstacle is replaced by the nearest safe share of its speed and turn (else a creep ahead, a backward share, a stop)
  footprint_guard_margin_m: 0.1  # ... the body grown by this; m in [0, 2]
  footprint_guard_decel_mps2: 1  # ... the braking assumed for the stopping time; m/s2 in (0, 20]
  footprint_guard_latency_s: 0.5  # ... plus this (and at least this); s in [0, 10]
  footprint_guard_creep_mps: 0  # ... creeping straight ahead at this when no forward share is safe; 0: no; m/s in [0, 1]
  recovery_after_s: 0  # not moved for this long in semiautonomy: drive the first safe recovery move (0: off); s in [0, 1000]
  recovery_hold_s: 2  # ... for this long; s in (0, 100]
  recovery_speed_mps: 0.3  # ... at this wheel speed; m/s in (0, 2]
  route:  # the route guidance's map and planner
    resolution_m: 0.1  # grid cell size; m in [0.02, 1]
    radius_m: 0.75  # obstacles are grown by this disc before planning; m in [0, 5]
    margin_m: 8  # the grid covers the box of the start and the goal grown by this; m in [1, 100]
    lookahead_m: 2  # sub-behaviour 1 steers for the route point this far along it; m in [0.1, 50]
    replan_s: 1  # a new route at least this often (sooner when a new obstacle lies on it); s in [0, 100]
