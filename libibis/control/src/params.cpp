#include "ibis/control/params.h"

#include <cmath>

#include "ibis/control/params_table.h"
#include "ibis/control/sub_behaviour.h"
#include "ibis/core/format.h"
#include "ibis/io/yaml.h"

namespace ibis::control {
namespace {

using P = ControllerParams;
using io::Range;
constexpr double kBigS = 1e6;  // generous upper bound of times and counts

// --- the fields that are not one scalar
void parseAlphaLaw(const io::Node& n, P& p) {
  const std::string law = io::detail::readText(*controllerTable().find("alpha.law"), n);
  for (AlphaLaw::Kind k : {AlphaLaw::Kind::Power, AlphaLaw::Kind::Linear, AlphaLaw::Kind::PowerN, AlphaLaw::Kind::Table})
    if (law == toString(k)) p.alpha.kind = k;
}
void emitAlphaLaw(YAML::Emitter& e, const P& p, bool) { e << toString(p.alpha.kind); }

void parseAlphaTable(const io::Node& t, P& p) {
  const std::vector<double> v = t.asDoubles();
  if (v.size() != p.alpha.table.size()) t.fail("needs exactly 8 values (alpha for n = 0..7), got " + std::to_string(v.size()));
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (v[i] < 0.0 || v[i] > 1.0) t[i].fail("alpha must be in [0, 1]");
    p.alpha.table[i] = v[i];
  }
}
void emitAlphaTable(YAML::Emitter& e, const P& p, bool) {
  e << YAML::Flow << YAML::BeginSeq;
  for (double a : p.alpha.table) e << io::detail::number(a);
  e << YAML::EndSeq;
}
bool alphaTablePresent(const P& p) { return p.alpha.kind == AlphaLaw::Kind::Table; }

void parseSensorWeights(const io::Node& s, P& p) {
  s.expectMap();
  p.braitenberg.sensors.clear();
  for (const std::string& name : s.keys()) {
    const io::Node w = s.at(name);
    w.allowKeys({"slow", "left", "right"});
    BraitenbergSensorWeights bw;
    bw.name = name;
    bw.slow = w.getDouble("slow", 0.0, -10.0, 10.0);
    bw.left = w.getDouble("left", 0.0, -10.0, 10.0);
    bw.right = w.getDouble("right", 0.0, -10.0, 10.0);
    bw.where = w.where();
    p.braitenberg.sensors.push_back(bw);
  }
}
void emitSensorWeights(YAML::Emitter& e, const P& p, bool) {
  e << YAML::BeginMap;
  for (const auto& w : p.braitenberg.sensors)
    e << YAML::Key << w.name << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "slow" << YAML::Value
      << io::detail::number(w.slow) << YAML::Key << "left" << YAML::Value << io::detail::number(w.left) << YAML::Key
      << "right" << YAML::Value << io::detail::number(w.right) << YAML::EndMap;
  e << YAML::EndMap;
}
bool sensorWeightsPresent(const P& p) { return !p.braitenberg.sensors.empty(); }

std::string& variant(P& p, Slot s) { return p.sub_behaviours[static_cast<std::size_t>(s)]; }

/// The weights c1..c4 under `prefix` ("weights" or "follow.weights").
#define IBIS_WEIGHTS(prefix, member)                                                                         \
  io::section<P>(#prefix, "weights c1..c4 of the composite behaviour"),                                      \
      io::real<P>(#prefix ".c1", IBIS_MEMBER(P, member.c1), "", Range::closed(0, 2), "goal heading"),        \
      io::real<P>(#prefix ".c2", IBIS_MEMBER(P, member.c2), "", Range::closed(0, 2), "speed"),               \
      io::real<P>(#prefix ".c3", IBIS_MEMBER(P, member.c3), "", Range::closed(0, 2), "VFH (scanner); 0 when the scanner has failed"), \
      io::real<P>(#prefix ".c4", IBIS_MEMBER(P, member.c4), "", Range::closed(0, 2), "Braitenberg (rangefinders); times alpha(n)")

using io::angle, io::boolean, io::integer, io::real, io::section, io::text;
const Range pos = Range::above(0, 100), dist = Range::closed(0, 100), share = Range::closed(0, 1), gain = Range::closed(0, 10);

/// The rows, in file order: the top level and sub-behaviours 1-3 ...
std::vector<io::Field<P>> motionRows() {
  return {
      real<P>(IBIS_FIELD(P, control_rate_hz), "Hz", Range::above(0, 1000), "control steps per second"),
      real<P>(IBIS_FIELD(P, semiautonomy_speed_max_mps), "m/s", Range::above(0, 10), "cap on each wheel command in semiautonomy (the study's run peaks at 1.34 m/s)").calib(1.0, 1.6),
      real<P>(IBIS_FIELD(P, goal_reach_tolerance_m), "m", pos, "goal reached when e <= this (paper: 0.5 m)"),
      real<P>(IBIS_FIELD(P, track_eff_factor), "", Range::closed(1, 5), "effective (slip-corrected) track / geometric track"),
      io::optionalReal<P>(IBIS_FIELD(P, operator_abort_t_s), "s", Range::above(0, kBigS), "the operator aborts at this time (absent: never)"),
      section<P>("heading", "sub-behaviour 1: turn toward the goal bearing"),
      real<P>(IBIS_FIELD(P, heading.gain_per_s), "1/s", pos, "K_psi: omega = K_psi * heading error (vfh.heading_gain_per_s = K_psi / c3 follows in calibration)").calib(0.4, 2.0),
      real<P>(IBIS_FIELD(P, heading.omega_max_radps), "rad/s", Range::above(0, 20), "saturation of omega (was 0.8: turn back to the goal line between obstacles)"),
      section<P>("speed", "sub-behaviour 2: common speed V(goal distance, nearest obstacle)"),
      real<P>(IBIS_FIELD(P, speed.goal_slowdown_distance_m), "m", pos, "V ramps down linearly inside this goal distance").calib(1.0, 8.0),
      real<P>(IBIS_FIELD(P, speed.goal_speed_factor_min), "", share, "... but the goal factor is at least this (0: down to 0 at the goal)"),
      real<P>(IBIS_FIELD(P, speed.obstacle_stop_distance_m), "m", dist, "V = 0 when the nearest obstacle ahead is this close (from the body origin)"),
      real<P>(IBIS_FIELD(P, speed.obstacle_slowdown_distance_m), "m", dist, "V ramps down inside this distance (was 6: brake before the VFH swerves); > obstacle_stop_distance_m").calib(3.0, 12.0),
      real<P>(IBIS_FIELD(P, speed.corridor_half_width_m), "m", Range::above(0, 10), "half width of the path corridor (robot half width 0.425 + margin)"),
      real<P>(IBIS_FIELD(P, speed.corridor_half_width_no_scanner_m), "m", Range::closed(0, 10), "... while the scanner is failed (0: the same)"),
      real<P>(IBIS_FIELD(P, speed.avoid_speed_share), "", share, "share sigma of V carried by sub-behaviours 3 and 4").calib(0.3, 0.9),
      real<P>(IBIS_FIELD(P, speed.proximity_slowdown_m), "m", pos, "footprint clearance below which V ramps down (obstacles beside the path)").calib(1.0, 8.0),
      real<P>(IBIS_FIELD(P, speed.proximity_speed_min), "", share, "share of V kept right beside an obstacle").calib(0.1, 0.8),
      real<P>(IBIS_FIELD(P, speed.passage_side_gap_m), "m", Range::closed(0, 5), "obstacles beside the body on both sides within this of its sides: a passage, no proximity factor (0: off)"),
      section<P>("vfh", "sub-behaviour 3: modified VFH+ on the scanner beams"),
      angle<P>("vfh.sector_width_deg", IBIS_MEMBER(P, vfh.sector_width_rad), Range::above(0, 30), "histogram sector width"),
      angle<P>("vfh.span_deg", IBIS_MEMBER(P, vfh.span_rad), Range::above(0, 180), "histogram covers body directions [-span, +span]; 2 span a multiple of the sector"),
      real<P>(IBIS_FIELD(P, vfh.robot_radius_m), "m", Range::above(0, 10), "robot radius of the obstacle enlargement (r_rs = radius + safety)"),
      real<P>(IBIS_FIELD(P, vfh.safety_distance_m), "m", gain, "safety distance of the obstacle enlargement").calib(0.0, 0.6),
      real<P>(IBIS_FIELD(P, vfh.threshold_low), "", Range::closed(0, 1000), "binary histogram hysteresis: free below"),
      real<P>(IBIS_FIELD(P, vfh.threshold_high), "", Range::closed(0, 1000), "blocked above (>= threshold_low); in between: previous state"),
      real<P>(IBIS_FIELD(P, vfh.a), "", Range::above(0, 1000), "magnitude m = a - b d^2 (clipped >= 0)"),
      real<P>(IBIS_FIELD(P, vfh.b), "1/m^2", Range::closed(0, 1000), "a - b d_max^2 = 0"),
      real<P>(IBIS_FIELD(P, vfh.d_max_m), "m", Range::above(0, 80), "beams farther than this are ignored (was 8: react to the next obstacle)"),
      angle<P>("vfh.wide_valley_deg", IBIS_MEMBER(P, vfh.wide_valley_rad), Range::above(0, 180), "s_max: wider valleys are wide; the candidate sits s_max/2 inside the border").calib(8.0, 40.0),
      real<P>(IBIS_FIELD(P, vfh.mu1), "", Range::closed(0, 1000), "cost weight of the target direction (mu1 > mu2 + mu3)"),
      real<P>(IBIS_FIELD(P, vfh.mu2), "", Range::closed(0, 1000), "cost weight of the current heading"),
      real<P>(IBIS_FIELD(P, vfh.mu3), "", Range::closed(0, 1000), "cost weight of the previous direction"),
      real<P>(IBIS_FIELD(P, vfh.ground_tolerance_m), "m", gain, "a beam is an obstacle when shorter than its ground range - this"),
      real<P>(IBIS_FIELD(P, vfh.density_stop), "", Range::above(0, 1000), "h_m: polar density ahead that stops the VFH speed"),
      real<P>(IBIS_FIELD(P, vfh.narrow_speed_factor), "", share, "speed factor in a narrow valley"),
      real<P>(IBIS_FIELD(P, vfh.heading_gain_per_s), "1/s", pos, "K3 = heading.gain_per_s / c3"),
      real<P>(IBIS_FIELD(P, vfh.omega_max_radps), "rad/s", Range::above(0, 20), "heading.omega_max_radps / c3"),
  };
}

/// ... sub-behaviour 4, the weights, alpha, WaterTank, follow, detection and the variants.
std::vector<io::Field<P>> behaviourRows() {
  return {
      section<P>("braitenberg", "sub-behaviour 4: rangefinders -> wheels (Braitenberg 3b, crossed inhibition)"),
      real<P>(IBIS_FIELD(P, braitenberg.ground_tolerance_m), "m", gain, "|reading - expected ground range| within this: ground"),
      real<P>(IBIS_FIELD(P, braitenberg.overhang_clearance_height_m), "m", Range::above(0, 10), "robot height 0.95 + margin 0.1"),
      real<P>(IBIS_FIELD(P, braitenberg.proximity_near_m), "m", dist, "proximity 1 at this horizontal distance"),
      real<P>(IBIS_FIELD(P, braitenberg.proximity_far_m), "m", dist, "proximity 0 beyond this (> proximity_near_m)"),
      real<P>(IBIS_FIELD(P, braitenberg.hole_proximity), "", share, "proximity of a detected hole"),
      real<P>(IBIS_FIELD(P, braitenberg.slow_gain), "", gain, "default slow weight = slow_gain * max(0, cos yaw)"),
      real<P>(IBIS_FIELD(P, braitenberg.turn_gain), "", gain, "default crossed weight = turn_gain * max(0, -/+ sin yaw) * max(cos yaw, side_weight)").calib(0.5, 3.0),
      real<P>(IBIS_FIELD(P, braitenberg.side_weight), "", share, "floor of the cos yaw factor of the crossed weight"),
      real<P>(IBIS_FIELD(P, braitenberg.centre_bias), "", gain, "centre sensors also inhibit the left wheels (turn left on ties)"),
      real<P>(IBIS_FIELD(P, braitenberg.turn_speed_mps), "m/s", gain, "wheel speed scale of the crossed inhibition (was 2)"),
      real<P>(IBIS_FIELD(P, braitenberg.memory_time_s), "s", Range::closed(0, 1000), "memory of holes and overhangs seen by the rangefinders (0: none)"),
      real<P>(IBIS_FIELD(P, braitenberg.memory_range_m), "m", pos, "forget hazards farther than this from the robot"),
      real<P>(IBIS_FIELD(P, braitenberg.memory_merge_m), "m", Range::above(0, 10), "a new hazard this close to a remembered one refreshes it"),
      io::custom<P>("braitenberg.sensors", parseSensorWeights, emitSensorWeights, sensorWeightsPresent, "",
                    "per-rangefinder overrides {name: {slow, left, right}}, each in [-10, 10]"),
      IBIS_WEIGHTS(weights, weights),
      section<P>("alpha", "credibility coefficient alpha(n) of the rangefinders, n = failed units"),
      io::custom<P>("alpha.law", parseAlphaLaw, emitAlphaLaw, nullptr, "", "the law of alpha(n)", {"power", "linear", "power_n", "table"}),
      io::custom<P>("alpha.table", parseAlphaTable, emitAlphaTable, alphaTablePresent, "", "alpha(0..7) with law: table (8 values in [0, 1])"),
      section<P>("water_tank", "WaterTank behaviour switching"),
      boolean<P>(IBIS_FIELD(P, water_tank.enabled), "false: never switch to a follow behaviour"),
      real<P>(IBIS_FIELD(P, water_tank.capacity_m), "m", Range::above(0, 1000), "overflow level (metres of lost progress)").calib(1.0, 8.0),
      real<P>(IBIS_FIELD(P, water_tank.k_exp), "", Range::closed(0, 2), "expected progress = k_exp * v_ref * dt"),
      real<P>(IBIS_FIELD(P, water_tank.leak_mps), "m/s", gain, "leak of the tank"),
      real<P>(IBIS_FIELD(P, water_tank.follow_capacity_factor), "", Range::closed(1, 100), "capacity multiplier while following an obstacle"),
      real<P>(IBIS_FIELD(P, water_tank.leave_progress_m), "m", dist, "leave follow when e < e_at_switch - this and the goal is clear"),
      real<P>(IBIS_FIELD(P, water_tank.front_blocked_distance_m), "m", pos, "obstacle ahead: nearest corridor obstacle closer than this (was 3)"),
      angle<P>("water_tank.leave_max_bearing_deg", IBIS_MEMBER(P, water_tank.leave_max_bearing_rad), Range::above(0, 180), "goal bearing within this to be judged clear"),
      angle<P>("water_tank.leave_max_bearing_no_scanner_deg", IBIS_MEMBER(P, water_tank.leave_max_bearing_no_scanner_rad), Range::above(0, 180), "the same with the scanner failed (only the front rangefinders look there)"),
      real<P>(IBIS_FIELD(P, water_tank.clear_check_distance_m), "m", pos, "corridor toward the goal checked up to this distance"),
      section<P>("follow", "follow-obstacle behaviours (left/right, at a set lateral distance)"),
      real<P>(IBIS_FIELD(P, follow.distance_set_m), "m", Range::above(0, 20), "lateral distance from the body axis to the obstacle"),
      real<P>(IBIS_FIELD(P, follow.gain_rad_per_m), "rad/m", pos, "heading correction per metre of lateral error"),
      angle<P>("follow.max_angle_deg", IBIS_MEMBER(P, follow.max_angle_rad), Range::above(0, 90), "largest heading correction"),
      real<P>(IBIS_FIELD(P, follow.front_turn_distance_m), "m", Range::above(0, 50), "obstacle ahead closer than this: turn away from it (was 2.5)"),
      angle<P>("follow.front_turn_angle_deg", IBIS_MEMBER(P, follow.front_turn_angle_rad), Range::above(0, 90), "turn away by this angle"),
      angle<P>("follow.search_angle_deg", IBIS_MEMBER(P, follow.search_angle_rad), Range::closed(0, 90), "obstacle lost: arc toward its side"),
      real<P>(IBIS_FIELD(P, follow.look_ahead_m), "m", Range::above(0, 50), "side window along x_B, ahead"),
      real<P>(IBIS_FIELD(P, follow.look_behind_m), "m", Range::closed(0, 50), "side window along x_B, behind"),
      IBIS_WEIGHTS(follow.weights, follow.weights),
      section<P>("detection", "failure detection of the environment sensors"),
      boolean<P>(IBIS_FIELD(P, detection.enabled), "false: only externally forced health flags count"),
      real<P>(IBIS_FIELD(P, detection.sentinel_m), "m", dist, "the interface's failure flag in the data path (type 1)"),
      real<P>(IBIS_FIELD(P, detection.sentinel_tolerance_m), "m", share, "a reading this close to the sentinel is the sentinel"),
      real<P>(IBIS_FIELD(P, detection.scanner_sentinel_fraction), "", Range::above(0, 1), "scanner failed when at least this fraction of beams reads the sentinel"),
      real<P>(IBIS_FIELD(P, detection.silence_timeout_periods), "", Range::above(0, kBigS), "failed after this many sensor periods without a sample ..."),
      real<P>(IBIS_FIELD(P, detection.silence_margin_s), "s", dist, "... plus this margin"),
      real<P>(IBIS_FIELD(P, detection.startup_timeout_s), "s", Range::closed(0, kBigS), "a sensor that never reported is failed after this (0: never)"),
      integer<P>(IBIS_FIELD(P, detection.latch_after_out_of_envelope), "", Range::closed(0, kBigS), "consecutive out-of-envelope samples that flag a sensor (0: never)"),
      integer<P>(IBIS_FIELD(P, detection.recovery_valid_samples), "", Range::closed(0, kBigS), "consecutive valid samples that clear a failure (0: never, the study)"),
      section<P>("sub_behaviours", "the registered variant in each sub-behaviour slot (study: the reconstruction)"),
      text<P>("sub_behaviours.goal_heading", [](P& p) -> std::string& { return variant(p, Slot::GoalHeading); }, "variant of sub-behaviour 1"),
      text<P>("sub_behaviours.speed", [](P& p) -> std::string& { return variant(p, Slot::Speed); }, "variant of sub-behaviour 2"),
      text<P>("sub_behaviours.vfh", [](P& p) -> std::string& { return variant(p, Slot::Vfh); }, "variant of sub-behaviour 3"),
      text<P>("sub_behaviours.braitenberg", [](P& p) -> std::string& { return variant(p, Slot::Braitenberg); }, "variant of sub-behaviour 4"),
      section<P>("readings", "parameters of the candidate readings of the study's unpublished laws (docs/readings.md)"),
      real<P>(IBIS_FIELD(P, readings.failure_speed_factor), "", Range::closed(0, 1), "speed variants failure_cap(_rf): V times this while a failure is detected"),
      real<P>(IBIS_FIELD(P, readings.failed_proximity), "", Range::closed(0, 1), "Braitenberg variant failed_max_proximity: the proximity a failed rangefinder reads as"),
  };
}

/// ... and the options beyond the study (all off by default: the study).
std::vector<io::Field<P>> robustRows() {
  return {
      section<P>("robust", "options beyond the study (docs/worlds.md#the-robust-controller); the defaults are the study"),
      real<P>(IBIS_FIELD(P, robust.blind_memory_s), "s", Range::closed(0, 1000), "keep scanner obstacle points that left its field of view this long (0: off)"),
      real<P>(IBIS_FIELD(P, robust.blind_memory_range_m), "m", pos, "only scanner points this close to the robot are kept"),
      real<P>(IBIS_FIELD(P, robust.blind_memory_merge_m), "m", Range::above(0, 10), "a point this close to a kept one refreshes it"),
      boolean<P>(IBIS_FIELD(P, robust.contact_stop), "a stalled drive (body contact anywhere) is a bumper event: emergency stop"),
      real<P>(IBIS_FIELD(P, robust.stall_time_s), "s", Range::above(0, 100), "the drive is stalled after this long ..."),
      real<P>(IBIS_FIELD(P, robust.stall_ratio), "", share, "... with a wheel's encoder speed below this share of its command ..."),
      real<P>(IBIS_FIELD(P, robust.stall_command_mps), "m/s", Range::above(0, 10), "... and the command at least this"),
      text<P>(IBIS_FIELD(P, robust.follow_leave), "leave rule of the follow behaviours: study (below the switch distance) or best_distance (DistBug)", {"study", "best_distance"}),
      boolean<P>(IBIS_FIELD(P, robust.overhang_keep), "keep an overhang lost inside the up-tilted rangefinder's minimum range; back off instead of turning into it"),
      real<P>(IBIS_FIELD(P, robust.overhang_keep_band_m), "m", dist, "an overhang seen within this of the minimum range and then lost is inside it"),
      real<P>(IBIS_FIELD(P, robust.overhang_sweep_margin_m), "m", dist, "a kept overhang within half-diagonal + this, ahead: no turning"),
      real<P>(IBIS_FIELD(P, robust.overhang_backoff_mps), "m/s", Range::closed(0, 2), "backing-off speed while a kept overhang is in the turning sweep"),
      boolean<P>(IBIS_FIELD(P, robust.deadlock_follow), "an overflow with nothing ahead follows the nearest obstacle on its side (the study stays in goal-seeking)"),
      real<P>(IBIS_FIELD(P, robust.deadlock_clearance_m), "m", Range::above(0, 100), "... if one is within this of the footprint"),
      boolean<P>(IBIS_FIELD(P, robust.route_guidance), "steer for a point on the shortest route over the controller's own obstacle map (MRPT grid and wavefront planner), not straight for the goal"),
      boolean<P>(IBIS_FIELD(P, robust.footprint_guard), "sweep the body along each command for its stopping time; a command that touches a perceived obstacle is replaced by the nearest safe share of its speed and turn (else a creep ahead, a backward share, a stop)"),
      real<P>(IBIS_FIELD(P, robust.footprint_guard_margin_m), "m", Range::closed(0, 2), "... the body grown by this"),
      real<P>(IBIS_FIELD(P, robust.footprint_guard_decel_mps2), "m/s2", Range::above(0, 20), "... the braking assumed for the stopping time"),
      real<P>(IBIS_FIELD(P, robust.footprint_guard_latency_s), "s", Range::closed(0, 10), "... plus this (and at least this)"),
      real<P>(IBIS_FIELD(P, robust.footprint_guard_creep_mps), "m/s", Range::closed(0, 1), "... creeping straight ahead at this when no forward share is safe; 0: no"),
      real<P>(IBIS_FIELD(P, robust.recovery_after_s), "s", Range::closed(0, 1000), "not moved for this long in semiautonomy: drive the first safe recovery move (0: off)"),
      real<P>(IBIS_FIELD(P, robust.recovery_hold_s), "s", Range::above(0, 100), "... for this long"),
      real<P>(IBIS_FIELD(P, robust.recovery_speed_mps), "m/s", Range::above(0, 2), "... at this wheel speed"),
      section<P>("robust.route", "the route guidance's map and planner"),
      real<P>(IBIS_FIELD(P, robust.route.resolution_m), "m", Range::closed(0.02, 1), "grid cell size"),
      real<P>(IBIS_FIELD(P, robust.route.radius_m), "m", Range::closed(0, 5), "obstacles are grown by this disc before planning"),
      real<P>(IBIS_FIELD(P, robust.route.margin_m), "m", Range::closed(1, 100), "the grid covers the box of the start and the goal grown by this"),
      real<P>(IBIS_FIELD(P, robust.route.lookahead_m), "m", Range::closed(0.1, 50), "sub-behaviour 1 steers for the route point this far along it"),
      real<P>(IBIS_FIELD(P, robust.route.replan_s), "s", Range::closed(0, 100), "a new route at least this often (sooner when a new obstacle lies on it)"),
  };
}
#undef IBIS_WEIGHTS

std::vector<io::Field<P>> rows() {
  std::vector<io::Field<P>> r = motionRows(), b = behaviourRows(), o = robustRows();
  r.insert(r.end(), b.begin(), b.end());
  r.insert(r.end(), o.begin(), o.end());
  return r;
}

/// The node of `key` when the file gives it, else `fallback` (for errors about two keys).
io::Node keyOr(const io::Node& section, const std::string& key, const io::Node& fallback) {
  return section.has(key) ? section.at(key) : fallback;
}

/// What one row cannot say: constraints between two keys, registered variants.
void checkCrossFields(const io::Node& root, const P& p) {
  const auto sec = [&](const char* name) { return root.has(name) ? root.at(name) : root; };
  const io::Node speed = sec("speed"), vfh = sec("vfh"), br = sec("braitenberg"), alpha = sec("alpha");
  if (!(p.speed.obstacle_slowdown_distance_m > p.speed.obstacle_stop_distance_m))
    keyOr(speed, "obstacle_slowdown_distance_m", speed).fail("obstacle_slowdown_distance_m must be > obstacle_stop_distance_m");
  const double sectors = 2.0 * p.vfh.span_rad / p.vfh.sector_width_rad;
  if (std::fabs(sectors - std::round(sectors)) > 1e-6)
    keyOr(vfh, "span_deg", keyOr(vfh, "sector_width_deg", vfh)).fail("2 * span_deg must be a whole multiple of sector_width_deg");
  if (p.vfh.threshold_high < p.vfh.threshold_low)
    keyOr(vfh, "threshold_high", keyOr(vfh, "threshold_low", vfh)).fail("threshold_high must be >= threshold_low");
  if (!(p.vfh.mu1 > p.vfh.mu2 + p.vfh.mu3)) keyOr(vfh, "mu1", vfh).fail("goal seeking needs mu1 > mu2 + mu3 (VFH+)");
  if (!(p.braitenberg.proximity_far_m > p.braitenberg.proximity_near_m))
    keyOr(br, "proximity_far_m", br).fail("proximity_far_m must be > proximity_near_m");
  if (p.alpha.kind == AlphaLaw::Kind::Table && !alpha.has("table")) (void)root.at("alpha").at("table");
  if (p.alpha.kind != AlphaLaw::Kind::Table && alpha.has("table") && root.has("alpha"))
    alpha.at("table").fail("table is only used with law: table");
  if (!root.has("sub_behaviours")) return;
  const io::Node sb = root.at("sub_behaviours");
  for (Slot slot : kSlots) {
    const std::string& v = p.sub_behaviours[static_cast<std::size_t>(slot)];
    if (!sb.has(toString(slot)) || SubBehaviourRegistry::instance().has(slot, v)) continue;
    std::string known;
    for (const std::string& k : SubBehaviourRegistry::instance().variants(slot)) known += (known.empty() ? "" : ", ") + k;
    sb.at(toString(slot)).fail("unknown " + std::string(toString(slot)) + " variant '" + v + "'; registered: " + known);
  }
}

}  // namespace

const io::FieldTable<ControllerParams>& controllerTable() {
  static const io::FieldTable<ControllerParams> table(rows());
  return table;
}

const std::vector<std::string>& controllerFileHeader() {
  static const std::vector<std::string> h = {
      "IBIS semiautonomy controller: the default gains (written by `ibis defaults controller`;",
      "a test checks that this file is exactly what it prints). Each key: its meaning, unit and range.",
      "The study fixes only the weights and alpha(n) (docs/study.md#3-the-semiautonomy-algorithm-as-published);",
      "every other gain is a reimplementation choice, documented in docs/parameters.md."};
  return h;
}

const char* toString(AlphaLaw::Kind k) {
  switch (k) {
    case AlphaLaw::Kind::Power: return "power";
    case AlphaLaw::Kind::Linear: return "linear";
    case AlphaLaw::Kind::PowerN: return "power_n";
    case AlphaLaw::Kind::Table: return "table";
  }
  return "?";
}

ControllerParams parseControllerParams(const io::Node& n) { return parseControllerParams(n, ControllerParams{}); }

ControllerParams parseControllerParams(const io::Node& n, const ControllerParams& base) {
  ControllerParams p = base;
  controllerTable().read(n, p);
  checkCrossFields(n, p);
  return p;
}

ControllerParams loadControllerParams(const std::string& path) {
  return parseControllerParams(io::Node::loadFile(path));
}

std::string toYaml(const ControllerParams& p, bool docs) {
  return controllerTable().toYaml(p, docs ? controllerFileHeader() : std::vector<std::string>{}, docs);
}

std::string controllerMarkdown() { return controllerTable().markdown(ControllerParams{}); }

}  // namespace ibis::control
