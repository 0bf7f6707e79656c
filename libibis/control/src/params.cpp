#include "ibis/control/params.h"
#include "ibis/core/format.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "ibis/control/sub_behaviour.h"
#include "ibis/io/yaml.h"

namespace ibis::control {
namespace {

constexpr double kInf = io::Node::kInf;

/// Optional number in (0, hi].
double positive(const io::Node& n, const std::string& key, double def, double hi = kInf) {
  const double v = n.getPositive(key, def);
  if (v > hi) n.at(key).fail("must be <= " + std::to_string(hi) + ", got " + std::to_string(v));
  return v;
}

/// Optional angle in degrees in (0, hi_deg].
double positiveAngle(const io::Node& n, const std::string& key_deg, double def_rad, double hi_deg) {
  const double v = n.getAngleDeg(key_deg, def_rad, 0.0, hi_deg);
  if (!(v > 0.0)) n.at(key_deg).fail("must be > 0");
  return v;
}

WeightSet parseWeights(const io::Node& n, const WeightSet& def) {
  n.allowKeys({"c1", "c2", "c3", "c4"});
  WeightSet w;
  w.c1 = n.getDouble("c1", def.c1, 0.0, 2.0);
  w.c2 = n.getDouble("c2", def.c2, 0.0, 2.0);
  w.c3 = n.getDouble("c3", def.c3, 0.0, 2.0);
  w.c4 = n.getDouble("c4", def.c4, 0.0, 2.0);
  return w;
}

void parseHeading(const io::Node& n, HeadingParams& p) {
  n.allowKeys({"gain_per_s", "omega_max_radps"});
  p.gain_per_s = positive(n, "gain_per_s", p.gain_per_s, 100.0);
  p.omega_max_radps = positive(n, "omega_max_radps", p.omega_max_radps, 20.0);
}

void parseSpeed(const io::Node& n, SpeedParams& p) {
  n.allowKeys({"goal_slowdown_distance_m", "obstacle_stop_distance_m", "obstacle_slowdown_distance_m",
               "corridor_half_width_m", "avoid_speed_share", "proximity_slowdown_m", "proximity_speed_min"});
  p.goal_slowdown_distance_m = positive(n, "goal_slowdown_distance_m", p.goal_slowdown_distance_m, 100.0);
  p.obstacle_stop_distance_m = n.getDouble("obstacle_stop_distance_m", p.obstacle_stop_distance_m, 0.0, 100.0);
  p.obstacle_slowdown_distance_m =
      n.getDouble("obstacle_slowdown_distance_m", p.obstacle_slowdown_distance_m, 0.0, 100.0);
  if (!(p.obstacle_slowdown_distance_m > p.obstacle_stop_distance_m))
    (n.has("obstacle_slowdown_distance_m") ? n.at("obstacle_slowdown_distance_m") : n)
        .fail("obstacle_slowdown_distance_m must be > obstacle_stop_distance_m");
  p.corridor_half_width_m = positive(n, "corridor_half_width_m", p.corridor_half_width_m, 10.0);
  p.avoid_speed_share = n.getDouble("avoid_speed_share", p.avoid_speed_share, 0.0, 1.0);
  p.proximity_slowdown_m = positive(n, "proximity_slowdown_m", p.proximity_slowdown_m, 100.0);
  p.proximity_speed_min = n.getDouble("proximity_speed_min", p.proximity_speed_min, 0.0, 1.0);
}

void parseVfh(const io::Node& n, VfhParams& p) {
  n.allowKeys({"sector_width_deg", "span_deg", "robot_radius_m", "safety_distance_m", "threshold_low",
               "threshold_high", "a", "b", "d_max_m", "wide_valley_deg", "mu1", "mu2", "mu3",
               "ground_tolerance_m", "density_stop", "narrow_speed_factor", "heading_gain_per_s",
               "omega_max_radps"});
  p.sector_width_rad = positiveAngle(n, "sector_width_deg", p.sector_width_rad, 30.0);
  p.span_rad = positiveAngle(n, "span_deg", p.span_rad, 180.0);
  const double sectors = 2.0 * p.span_rad / p.sector_width_rad;
  if (std::fabs(sectors - std::round(sectors)) > 1e-6)
    (n.has("span_deg") ? n.at("span_deg") : n.at("sector_width_deg"))
        .fail("2 * span_deg must be a whole multiple of sector_width_deg");
  p.robot_radius_m = positive(n, "robot_radius_m", p.robot_radius_m, 10.0);
  p.safety_distance_m = n.getDouble("safety_distance_m", p.safety_distance_m, 0.0, 10.0);
  p.threshold_low = n.getDouble("threshold_low", p.threshold_low, 0.0);
  p.threshold_high = n.getDouble("threshold_high", p.threshold_high, 0.0);
  if (p.threshold_high < p.threshold_low)
    (n.has("threshold_high") ? n.at("threshold_high") : n.at("threshold_low"))
        .fail("threshold_high must be >= threshold_low");
  p.a = positive(n, "a", p.a);
  p.b = n.getDouble("b", p.b, 0.0);
  p.d_max_m = positive(n, "d_max_m", p.d_max_m, 80.0);
  p.wide_valley_rad = positiveAngle(n, "wide_valley_deg", p.wide_valley_rad, 180.0);
  p.mu1 = n.getDouble("mu1", p.mu1, 0.0);
  p.mu2 = n.getDouble("mu2", p.mu2, 0.0);
  p.mu3 = n.getDouble("mu3", p.mu3, 0.0);
  if (!(p.mu1 > p.mu2 + p.mu3))
    (n.has("mu1") ? n.at("mu1") : n).fail("goal seeking needs mu1 > mu2 + mu3 (VFH+)");
  p.ground_tolerance_m = n.getDouble("ground_tolerance_m", p.ground_tolerance_m, 0.0, 10.0);
  p.density_stop = positive(n, "density_stop", p.density_stop);
  p.narrow_speed_factor = n.getDouble("narrow_speed_factor", p.narrow_speed_factor, 0.0, 1.0);
  p.heading_gain_per_s = positive(n, "heading_gain_per_s", p.heading_gain_per_s, 100.0);
  p.omega_max_radps = positive(n, "omega_max_radps", p.omega_max_radps, 20.0);
}

void parseBraitenberg(const io::Node& n, BraitenbergParams& p) {
  n.allowKeys({"ground_tolerance_m", "overhang_clearance_height_m", "proximity_near_m", "proximity_far_m",
               "hole_proximity", "slow_gain", "turn_gain", "side_weight", "centre_bias", "turn_speed_mps",
               "sensors", "memory_time_s", "memory_range_m", "memory_merge_m"});
  p.memory_time_s = n.getDouble("memory_time_s", p.memory_time_s, 0.0, 1000.0);
  p.memory_range_m = positive(n, "memory_range_m", p.memory_range_m, 100.0);
  p.memory_merge_m = positive(n, "memory_merge_m", p.memory_merge_m, 10.0);
  p.ground_tolerance_m = n.getDouble("ground_tolerance_m", p.ground_tolerance_m, 0.0, 10.0);
  p.overhang_clearance_height_m = positive(n, "overhang_clearance_height_m", p.overhang_clearance_height_m, 10.0);
  p.proximity_near_m = n.getDouble("proximity_near_m", p.proximity_near_m, 0.0, 100.0);
  p.proximity_far_m = n.getDouble("proximity_far_m", p.proximity_far_m, 0.0, 100.0);
  if (!(p.proximity_far_m > p.proximity_near_m))
    (n.has("proximity_far_m") ? n.at("proximity_far_m") : n).fail("proximity_far_m must be > proximity_near_m");
  p.hole_proximity = n.getDouble("hole_proximity", p.hole_proximity, 0.0, 1.0);
  p.slow_gain = n.getDouble("slow_gain", p.slow_gain, 0.0, 10.0);
  p.turn_gain = n.getDouble("turn_gain", p.turn_gain, 0.0, 10.0);
  p.side_weight = n.getDouble("side_weight", p.side_weight, 0.0, 1.0);
  p.centre_bias = n.getDouble("centre_bias", p.centre_bias, 0.0, 10.0);
  p.turn_speed_mps = n.getDouble("turn_speed_mps", p.turn_speed_mps, 0.0, 10.0);
  if (auto s = n.find("sensors")) {
    s->expectMap();
    p.sensors.clear();
    for (const std::string& name : s->keys()) {
      const io::Node w = s->at(name);
      w.allowKeys({"slow", "left", "right"});
      BraitenbergSensorWeights bw;
      bw.name = name;
      bw.slow = w.getDouble("slow", 0.0, -10.0, 10.0);
      bw.left = w.getDouble("left", 0.0, -10.0, 10.0);
      bw.right = w.getDouble("right", 0.0, -10.0, 10.0);
      bw.where = w.where();
      p.sensors.push_back(bw);
    }
  }
}

void parseAlpha(const io::Node& n, AlphaLaw& a) {
  n.allowKeys({"law", "table"});
  const std::string law = n.getChoice("law", toString(a.kind), {"power", "linear", "power_n", "table"});
  if (law == "power") a.kind = AlphaLaw::Kind::Power;
  if (law == "linear") a.kind = AlphaLaw::Kind::Linear;
  if (law == "power_n") a.kind = AlphaLaw::Kind::PowerN;
  if (law == "table") a.kind = AlphaLaw::Kind::Table;
  if (a.kind == AlphaLaw::Kind::Table) {
    const io::Node t = n.at("table");  // required with law: table
    const std::vector<double> v = t.asDoubles();
    if (v.size() != a.table.size()) t.fail("needs exactly 8 values (alpha for n = 0..7), got " + std::to_string(v.size()));
    for (std::size_t i = 0; i < v.size(); ++i) {
      if (v[i] < 0.0 || v[i] > 1.0) t[i].fail("alpha must be in [0, 1]");
      a.table[i] = v[i];
    }
  } else if (n.has("table")) {
    n.at("table").fail("table is only used with law: table");
  }
}

void parseWaterTank(const io::Node& n, WaterTankParams& p) {
  n.allowKeys({"enabled", "capacity_m", "k_exp", "leak_mps", "follow_capacity_factor", "leave_progress_m",
               "front_blocked_distance_m", "leave_max_bearing_deg", "leave_max_bearing_no_scanner_deg",
               "clear_check_distance_m"});
  p.enabled = n.getBool("enabled", p.enabled);
  p.capacity_m = positive(n, "capacity_m", p.capacity_m);
  p.k_exp = n.getDouble("k_exp", p.k_exp, 0.0, 2.0);
  p.leak_mps = n.getDouble("leak_mps", p.leak_mps, 0.0, 10.0);
  p.follow_capacity_factor = n.getDouble("follow_capacity_factor", p.follow_capacity_factor, 1.0, 100.0);
  p.leave_progress_m = n.getDouble("leave_progress_m", p.leave_progress_m, 0.0, 100.0);
  p.front_blocked_distance_m = positive(n, "front_blocked_distance_m", p.front_blocked_distance_m, 100.0);
  p.leave_max_bearing_rad = positiveAngle(n, "leave_max_bearing_deg", p.leave_max_bearing_rad, 180.0);
  p.leave_max_bearing_no_scanner_rad =
      positiveAngle(n, "leave_max_bearing_no_scanner_deg", p.leave_max_bearing_no_scanner_rad, 180.0);
  p.clear_check_distance_m = positive(n, "clear_check_distance_m", p.clear_check_distance_m, 100.0);
}

void parseFollow(const io::Node& n, FollowParams& p) {
  n.allowKeys({"distance_set_m", "gain_rad_per_m", "max_angle_deg", "front_turn_distance_m",
               "front_turn_angle_deg", "search_angle_deg", "look_ahead_m", "look_behind_m", "weights"});
  p.distance_set_m = positive(n, "distance_set_m", p.distance_set_m, 20.0);
  p.gain_rad_per_m = positive(n, "gain_rad_per_m", p.gain_rad_per_m, 100.0);
  p.max_angle_rad = positiveAngle(n, "max_angle_deg", p.max_angle_rad, 90.0);
  p.front_turn_distance_m = positive(n, "front_turn_distance_m", p.front_turn_distance_m, 50.0);
  p.front_turn_angle_rad = positiveAngle(n, "front_turn_angle_deg", p.front_turn_angle_rad, 90.0);
  p.search_angle_rad = n.getAngleDeg("search_angle_deg", p.search_angle_rad, 0.0, 90.0);
  p.look_ahead_m = positive(n, "look_ahead_m", p.look_ahead_m, 50.0);
  p.look_behind_m = n.getDouble("look_behind_m", p.look_behind_m, 0.0, 50.0);
  if (auto w = n.find("weights")) p.weights = parseWeights(*w, p.weights);
}

void parseDetection(const io::Node& n, DetectionParams& p) {
  n.allowKeys({"enabled", "sentinel_m", "sentinel_tolerance_m", "scanner_sentinel_fraction", "silence_timeout_periods",
               "silence_margin_s", "startup_timeout_s", "latch_after_out_of_envelope", "recovery_valid_samples"});
  p.enabled = n.getBool("enabled", p.enabled);
  p.sentinel_m = n.getDouble("sentinel_m", p.sentinel_m, 0.0, 100.0);
  p.sentinel_tolerance_m = n.getDouble("sentinel_tolerance_m", p.sentinel_tolerance_m, 0.0, 1.0);
  p.scanner_sentinel_fraction = positive(n, "scanner_sentinel_fraction", p.scanner_sentinel_fraction, 1.0);
  p.silence_timeout_periods = positive(n, "silence_timeout_periods", p.silence_timeout_periods, 1e6);
  p.silence_margin_s = n.getDouble("silence_margin_s", p.silence_margin_s, 0.0, 100.0);
  p.startup_timeout_s = n.getDouble("startup_timeout_s", p.startup_timeout_s, 0.0, 1e6);
  p.latch_after_out_of_envelope =
      static_cast<int>(n.getInt("latch_after_out_of_envelope", p.latch_after_out_of_envelope, 0, 1000000));
  p.recovery_valid_samples = static_cast<int>(n.getInt("recovery_valid_samples", p.recovery_valid_samples, 0, 1000000));
}

void parseSubBehaviours(const io::Node& n, std::array<std::string, 4>& variants) {
  n.allowKeys({"goal_heading", "speed", "vfh", "braitenberg"});
  for (Slot slot : kSlots) {
    const auto j = static_cast<std::size_t>(slot);
    if (!n.has(toString(slot))) continue;
    const io::Node v = n.at(toString(slot));
    variants[j] = v.asString();
    if (!SubBehaviourRegistry::instance().has(slot, variants[j])) {
      std::string known;
      for (const std::string& k : SubBehaviourRegistry::instance().variants(slot)) known += (known.empty() ? "" : ", ") + k;
      v.fail("unknown " + std::string(toString(slot)) + " variant '" + variants[j] + "'; registered: " + known);
    }
  }
}

void parseReadings(const io::Node& n, ReadingParams& p) {
  n.allowKeys({"failure_speed_factor", "failed_proximity"});
  p.failure_speed_factor = n.getDouble("failure_speed_factor", p.failure_speed_factor, 0.0, 1.0);
  p.failed_proximity = n.getDouble("failed_proximity", p.failed_proximity, 0.0, 1.0);
}

// --- writing back
std::string deg(double rad) { return format::exact(rad2deg(rad)); }

void writeWeights(std::ostringstream& os, const char* indent, const WeightSet& w) {
  os << indent << "c1: " << format::exact(w.c1) << "\n"
     << indent << "c2: " << format::exact(w.c2) << "\n"
     << indent << "c3: " << format::exact(w.c3) << "\n"
     << indent << "c4: " << format::exact(w.c4) << "\n";
}

/// Only when changed: controller files and provenance written before the readings stay as they were.
void writeReadings(std::ostringstream& os, const ReadingParams& r) {
  const ReadingParams r0;
  if (r.failure_speed_factor == r0.failure_speed_factor && r.failed_proximity == r0.failed_proximity) return;
  os << "readings:\n"
     << "  failure_speed_factor: " << format::exact(r.failure_speed_factor) << "\n"
     << "  failed_proximity: " << format::exact(r.failed_proximity) << "\n";
}

}  // namespace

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
  n.allowKeys({"control_rate_hz", "semiautonomy_speed_max_mps", "goal_reach_tolerance_m", "track_eff_factor",
               "operator_abort_t_s", "heading", "speed", "vfh", "braitenberg", "weights", "alpha", "water_tank",
               "follow", "detection", "sub_behaviours", "readings"});
  ControllerParams p = base;
  p.control_rate_hz = positive(n, "control_rate_hz", p.control_rate_hz, 1000.0);
  p.semiautonomy_speed_max_mps = positive(n, "semiautonomy_speed_max_mps", p.semiautonomy_speed_max_mps, 10.0);
  p.goal_reach_tolerance_m = positive(n, "goal_reach_tolerance_m", p.goal_reach_tolerance_m, 100.0);
  p.track_eff_factor = n.getDouble("track_eff_factor", p.track_eff_factor, 1.0, 5.0);
  if (n.has("operator_abort_t_s")) p.operator_abort_t_s = positive(n, "operator_abort_t_s", 1.0);
  if (auto c = n.find("heading")) parseHeading(*c, p.heading);
  if (auto c = n.find("speed")) parseSpeed(*c, p.speed);
  if (auto c = n.find("vfh")) parseVfh(*c, p.vfh);
  if (auto c = n.find("braitenberg")) parseBraitenberg(*c, p.braitenberg);
  if (auto c = n.find("weights")) p.weights = parseWeights(*c, p.weights);
  if (auto c = n.find("alpha")) parseAlpha(*c, p.alpha);
  if (auto c = n.find("water_tank")) parseWaterTank(*c, p.water_tank);
  if (auto c = n.find("follow")) parseFollow(*c, p.follow);
  if (auto c = n.find("detection")) parseDetection(*c, p.detection);
  if (auto c = n.find("sub_behaviours")) parseSubBehaviours(*c, p.sub_behaviours);
  if (auto c = n.find("readings")) parseReadings(*c, p.readings);
  return p;
}

ControllerParams loadControllerParams(const std::string& path) {
  return parseControllerParams(io::Node::loadFile(path));
}

std::string toYaml(const ControllerParams& p) {
  std::ostringstream os;
  os << "control_rate_hz: " << format::exact(p.control_rate_hz) << "\n"
     << "semiautonomy_speed_max_mps: " << format::exact(p.semiautonomy_speed_max_mps) << "\n"
     << "goal_reach_tolerance_m: " << format::exact(p.goal_reach_tolerance_m) << "\n"
     << "track_eff_factor: " << format::exact(p.track_eff_factor) << "\n";
  if (p.operator_abort_t_s) os << "operator_abort_t_s: " << format::exact(*p.operator_abort_t_s) << "\n";
  os << "heading:\n"
     << "  gain_per_s: " << format::exact(p.heading.gain_per_s) << "\n"
     << "  omega_max_radps: " << format::exact(p.heading.omega_max_radps) << "\n";
  const SpeedParams& s = p.speed;
  os << "speed:\n"
     << "  goal_slowdown_distance_m: " << format::exact(s.goal_slowdown_distance_m) << "\n"
     << "  obstacle_stop_distance_m: " << format::exact(s.obstacle_stop_distance_m) << "\n"
     << "  obstacle_slowdown_distance_m: " << format::exact(s.obstacle_slowdown_distance_m) << "\n"
     << "  corridor_half_width_m: " << format::exact(s.corridor_half_width_m) << "\n"
     << "  avoid_speed_share: " << format::exact(s.avoid_speed_share) << "\n"
     << "  proximity_slowdown_m: " << format::exact(s.proximity_slowdown_m) << "\n"
     << "  proximity_speed_min: " << format::exact(s.proximity_speed_min) << "\n";
  const VfhParams& v = p.vfh;
  os << "vfh:\n"
     << "  sector_width_deg: " << deg(v.sector_width_rad) << "\n"
     << "  span_deg: " << deg(v.span_rad) << "\n"
     << "  robot_radius_m: " << format::exact(v.robot_radius_m) << "\n"
     << "  safety_distance_m: " << format::exact(v.safety_distance_m) << "\n"
     << "  threshold_low: " << format::exact(v.threshold_low) << "\n"
     << "  threshold_high: " << format::exact(v.threshold_high) << "\n"
     << "  a: " << format::exact(v.a) << "\n"
     << "  b: " << format::exact(v.b) << "\n"
     << "  d_max_m: " << format::exact(v.d_max_m) << "\n"
     << "  wide_valley_deg: " << deg(v.wide_valley_rad) << "\n"
     << "  mu1: " << format::exact(v.mu1) << "\n"
     << "  mu2: " << format::exact(v.mu2) << "\n"
     << "  mu3: " << format::exact(v.mu3) << "\n"
     << "  ground_tolerance_m: " << format::exact(v.ground_tolerance_m) << "\n"
     << "  density_stop: " << format::exact(v.density_stop) << "\n"
     << "  narrow_speed_factor: " << format::exact(v.narrow_speed_factor) << "\n"
     << "  heading_gain_per_s: " << format::exact(v.heading_gain_per_s) << "\n"
     << "  omega_max_radps: " << format::exact(v.omega_max_radps) << "\n";
  const BraitenbergParams& b = p.braitenberg;
  os << "braitenberg:\n"
     << "  ground_tolerance_m: " << format::exact(b.ground_tolerance_m) << "\n"
     << "  overhang_clearance_height_m: " << format::exact(b.overhang_clearance_height_m) << "\n"
     << "  proximity_near_m: " << format::exact(b.proximity_near_m) << "\n"
     << "  proximity_far_m: " << format::exact(b.proximity_far_m) << "\n"
     << "  hole_proximity: " << format::exact(b.hole_proximity) << "\n"
     << "  slow_gain: " << format::exact(b.slow_gain) << "\n"
     << "  turn_gain: " << format::exact(b.turn_gain) << "\n"
     << "  side_weight: " << format::exact(b.side_weight) << "\n"
     << "  centre_bias: " << format::exact(b.centre_bias) << "\n"
     << "  turn_speed_mps: " << format::exact(b.turn_speed_mps) << "\n"
     << "  memory_time_s: " << format::exact(b.memory_time_s) << "\n"
     << "  memory_range_m: " << format::exact(b.memory_range_m) << "\n"
     << "  memory_merge_m: " << format::exact(b.memory_merge_m) << "\n";
  if (!b.sensors.empty()) {
    os << "  sensors:\n";
    for (const auto& w : b.sensors)
      os << "    \"" << w.name << "\": {slow: " << format::exact(w.slow) << ", left: " << format::exact(w.left)
         << ", right: " << format::exact(w.right) << "}\n";
  }
  os << "weights:\n";
  writeWeights(os, "  ", p.weights);
  os << "alpha:\n  law: " << toString(p.alpha.kind) << "\n";
  if (p.alpha.kind == AlphaLaw::Kind::Table) {
    os << "  table: [";
    for (std::size_t i = 0; i < p.alpha.table.size(); ++i) os << (i ? ", " : "") << format::exact(p.alpha.table[i]);
    os << "]\n";
  }
  const WaterTankParams& w = p.water_tank;
  os << "water_tank:\n"
     << "  enabled: " << (w.enabled ? "true" : "false") << "\n"
     << "  capacity_m: " << format::exact(w.capacity_m) << "\n"
     << "  k_exp: " << format::exact(w.k_exp) << "\n"
     << "  leak_mps: " << format::exact(w.leak_mps) << "\n"
     << "  follow_capacity_factor: " << format::exact(w.follow_capacity_factor) << "\n"
     << "  leave_progress_m: " << format::exact(w.leave_progress_m) << "\n"
     << "  front_blocked_distance_m: " << format::exact(w.front_blocked_distance_m) << "\n"
     << "  leave_max_bearing_deg: " << deg(w.leave_max_bearing_rad) << "\n"
     << "  leave_max_bearing_no_scanner_deg: " << deg(w.leave_max_bearing_no_scanner_rad) << "\n"
     << "  clear_check_distance_m: " << format::exact(w.clear_check_distance_m) << "\n";
  const FollowParams& f = p.follow;
  os << "follow:\n"
     << "  distance_set_m: " << format::exact(f.distance_set_m) << "\n"
     << "  gain_rad_per_m: " << format::exact(f.gain_rad_per_m) << "\n"
     << "  max_angle_deg: " << deg(f.max_angle_rad) << "\n"
     << "  front_turn_distance_m: " << format::exact(f.front_turn_distance_m) << "\n"
     << "  front_turn_angle_deg: " << deg(f.front_turn_angle_rad) << "\n"
     << "  search_angle_deg: " << deg(f.search_angle_rad) << "\n"
     << "  look_ahead_m: " << format::exact(f.look_ahead_m) << "\n"
     << "  look_behind_m: " << format::exact(f.look_behind_m) << "\n"
     << "  weights:\n";
  writeWeights(os, "    ", f.weights);
  const DetectionParams& d = p.detection;
  os << "detection:\n"
     << "  enabled: " << (d.enabled ? "true" : "false") << "\n"
     << "  sentinel_m: " << format::exact(d.sentinel_m) << "\n"
     << "  sentinel_tolerance_m: " << format::exact(d.sentinel_tolerance_m) << "\n"
     << "  scanner_sentinel_fraction: " << format::exact(d.scanner_sentinel_fraction) << "\n"
     << "  silence_timeout_periods: " << format::exact(d.silence_timeout_periods) << "\n"
     << "  silence_margin_s: " << format::exact(d.silence_margin_s) << "\n"
     << "  startup_timeout_s: " << format::exact(d.startup_timeout_s) << "\n"
     << "  latch_after_out_of_envelope: " << d.latch_after_out_of_envelope << "\n"
     << "  recovery_valid_samples: " << d.recovery_valid_samples << "\n";
  os << "sub_behaviours:\n";
  for (Slot slot : kSlots) os << "  " << toString(slot) << ": " << p.sub_behaviours[static_cast<std::size_t>(slot)] << "\n";
  writeReadings(os, p.readings);
  return os.str();
}

}  // namespace ibis::control
