#include "ibis/control/ibis_controller.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "ibis/control/goal_heading.h"
#include "ibis/core/error.h"
#include "ibis/control/speed.h"
#include "ibis/control/sub_behaviour.h"
#include "ibis/control/weights.h"

namespace ibis::control {
namespace {
constexpr std::size_t kMemoryCapacity = 256;
constexpr std::size_t kBlindCapacity = 512;  ///< robust.blind_memory_s: kept scanner points

LeaveRule leaveRule(const RobustParams& r) {
  return r.follow_leave == "best_distance" ? LeaveRule::BestDistance : LeaveRule::Study;
}
}  // namespace

IbisController::IbisController(const ControllerParams& params, const SensorSuiteSpec& robot_build)
    : params_(params),
      build_(robot_build),
      track_eff_m_(params.track_eff_factor * robot_build.body.track_m),
      vfh_(params.vfh, robot_build.scanner),
      braitenberg_(params.braitenberg, robot_build.rangefinders),
      tank_(params.water_tank, leaveRule(params.robust)),
      detector_(params.detection, robot_build),
      route_(params.robust.route),
      guard_(params.robust, robot_build.body, track_eff_m_) {
  const SubBehaviourResources resources{params_, build_, vfh_, braitenberg_};
  for (Slot slot : kSlots) {
    const auto j = static_cast<std::size_t>(slot);
    sub_[j] = SubBehaviourRegistry::instance().make(slot, params_.sub_behaviours[j], resources);
  }
  IBIS_CHECK(robot_build.body.track_m > 0.0, "track must be > 0");
  IBIS_CHECK(robot_build.rangefinders.size() <= 64, "at most 64 rangefinders (HealthSummary bits)");
  health_.rangefinder_failed.assign(robot_build.rangefinders.size(), false);
  excluded_.assign(robot_build.rangefinders.size(), false);
  points_.reserve(static_cast<std::size_t>(robot_build.scanner.beams) + robot_build.rangefinders.size() +
                  kMemoryCapacity + kBlindCapacity);
  memory_.reserve(kMemoryCapacity);
  blind_.reserve(kBlindCapacity);
  overhang_near_.assign(robot_build.rangefinders.size(), 0);
  teleop_reason_.reserve(64);
}

IbisController::~IbisController() = default;

void IbisController::reset() {
  vfh_.reset();
  for (auto& sb : sub_) sb->reset();
  tank_.reset();
  points_.clear();
  memory_.clear();
  blind_.clear();
  std::fill(overhang_near_.begin(), overhang_near_.end(), 0);
  last_command_ = WheelSpeeds{};
  stall_since_s_ = -1.0;
  still_since_s_ = -1.0;
  recovery_until_s_ = -1.0;
  backing_off_ = false;
  route_.reset();
  mode_ = Mode::Semiautonomy;
  teleop_reason_.clear();
  has_last_t_ = false;
  deflect_side_ = 0;
  detector_.reset();
  health_.scanner_failed = false;
  std::fill(health_.rangefinder_failed.begin(), health_.rangefinder_failed.end(), false);
  std::fill(excluded_.begin(), excluded_.end(), false);
}

void IbisController::setOperatingArea(const Vec2& min_W, const Vec2& max_W) {
  // The route keeps the centre this far inside: the footprint's corners stay in the area when the
  // robot passes the grown border at the route's disc.
  constexpr double kAreaMargin_m = 0.1;
  route_.setArea(min_W, max_W, std::max(0.0, build_.body.halfDiagonal_m() - params_.robust.route.radius_m) + kAreaMargin_m);
}

void IbisController::mergeHealth(const SensorHealth& forced) {
  const bool det = params_.detection.enabled;
  const SensorHealth& d = detector_.health();
  health_.scanner_failed = forced.scanner_failed || (det && d.scanner_failed);
  for (std::size_t k = 0; k < health_.rangefinder_failed.size(); ++k) {
    const bool f = (k < forced.rangefinder_failed.size() && forced.rangefinder_failed[k]) ||
                   (det && d.rangefinder_failed[k]);
    health_.rangefinder_failed[k] = f;
    excluded_[k] = f || (det && detector_.rangefinderExcluded()[k]);
  }
}

bool IbisController::latched() const {
  return mode_ == Mode::EmergencyStop || mode_ == Mode::Aborted || mode_ == Mode::GoalReached;
}

void IbisController::requestTeleoperation(const std::string& reason) {
  if (latched()) return;
  mode_ = Mode::Teleoperation;
  teleop_reason_ = reason;
}

void IbisController::requestSemiautonomy() {
  if (latched()) return;
  mode_ = Mode::Semiautonomy;
  teleop_reason_.clear();
  vfh_.reset();
  tank_.reset();
  still_since_s_ = -1.0;  // the recovery's clock starts again: standing under teleoperation does not count
  recovery_until_s_ = -1.0;
}

bool IbisController::bearingClear(double bearing_rad, double e_m, bool scanner_ok) const {
  // The bearing can only be judged clear where the working sensors look.
  const WaterTankParams& wt = params_.water_tank;
  if (std::fabs(bearing_rad) > (scanner_ok ? wt.leave_max_bearing_rad : wt.leave_max_bearing_no_scanner_rad))
    return false;
  const double reach = std::min(e_m, params_.water_tank.clear_check_distance_m);
  return freeAlong(bearing_rad, reach) >= reach;
}

double IbisController::rangefinderTarget(double bearing_rad, double e_m) {
  // Without the scanner there is no VFH to bend the goal heading round an obstacle: sub-behaviour 1
  // steers straight at the goal while sub-behaviour 4 (weight c4 alpha < c1) turns away, and the two
  // cancel into a standstill in front of the obstacle. Steer instead for the free direction nearest
  // the goal bearing, judged on the rangefinder hazards seen and remembered; keep turning to the side
  // chosen before so that the robot does not swing between the two sides of one obstacle.
  const double reach = std::min(e_m, params_.water_tank.clear_check_distance_m);
  auto clear = [&](double a) { return freeAlong(a, reach) >= reach; };
  if (clear(bearing_rad)) {
    deflect_side_ = 0;
    return bearing_rad;
  }
  constexpr double kStep = 5.0 * kPi / 180.0;
  constexpr int kSteps = 36;  // up to 180 deg either way
  const int first = deflect_side_ != 0 ? deflect_side_ : 1;
  for (int i = 1; i <= kSteps; ++i)
    for (int side : {first, -first}) {
      const double a = bearing_rad + side * i * kStep;
      if (clear(a)) {
        deflect_side_ = side;
        return wrapAngle(a);
      }
    }
  return bearing_rad;  // boxed in: sub-behaviour 4 alone decides
}

void IbisController::rememberHazards(const Pose2& X_WB, double t_s, bool remember_convex) {
  const BraitenbergParams& bp = params_.braitenberg;
  if (!(bp.memory_time_s > 0.0)) {  // no memory: this step's hazards only
    for (int k = 0; k < braitenberg_.sensors(); ++k)
      if (braitenberg_.hazard(k).kind != HazardKind::None) points_.push_back(braitenberg_.hazard(k).point_B);
    return;
  }
  for (int k = 0; k < braitenberg_.sensors(); ++k) {
    const HazardKind kind = braitenberg_.hazard(k).kind;
    if (kind == HazardKind::None) continue;
    // With the scanner working a convex obstacle stays in its view as it comes closer: not
    // remembered. Without it the narrow rangefinder beams lose the obstacle as soon as the robot
    // turns away (the 55 deg gap between FL/FR and SL/SR), and the robot then turns its corner
    // into it: remember it too.
    if (kind == HazardKind::Convex && !remember_convex) continue;
    rememberAt(X_WB.transformPoint(braitenberg_.hazard(k).point_B), t_s, kind == HazardKind::Overhang);
  }
  const Vec2 here = X_WB.position();
  memory_.erase(std::remove_if(memory_.begin(), memory_.end(),
                               [&](const RememberedHazard& m) {
                                 return m.t_s < t_s - bp.memory_time_s || (m.p_W - here).norm() > bp.memory_range_m;
                               }),
                memory_.end());
  for (const RememberedHazard& m : memory_) points_.push_back(X_WB.inverseTransformPoint(m.p_W));
  for (int k = 0; k < braitenberg_.sensors(); ++k)
    if (braitenberg_.hazard(k).kind == HazardKind::Convex) points_.push_back(braitenberg_.hazard(k).point_B);
}

void IbisController::rememberAt(const Vec2& p_W, double t_s, bool overhang, bool move) {
  const double merge = params_.braitenberg.memory_merge_m;
  auto near = std::find_if(memory_.begin(), memory_.end(), [&](const RememberedHazard& m) {
    return (m.p_W - p_W).squaredNorm() <= merge * merge;
  });
  if (near != memory_.end()) {
    near->t_s = t_s;  // keep the position: a hole's point moves with the ground spot
    near->overhang = near->overhang || overhang;
    if (move) near->p_W = p_W;
  } else if (memory_.size() < kMemoryCapacity) {
    memory_.push_back({p_W, t_s, overhang});
  } else {  // full: replace the oldest
    *std::min_element(memory_.begin(), memory_.end(), [](const RememberedHazard& a, const RememberedHazard& b) {
      return a.t_s < b.t_s;
    }) = {p_W, t_s, overhang};
  }
}

std::size_t IbisController::rememberedOverhangs() const {
  return static_cast<std::size_t>(
      std::count_if(memory_.begin(), memory_.end(), [](const RememberedHazard& m) { return m.overhang; }));
}

bool IbisController::inScannerView(const Vec2& p_B) const {
  const ScannerSpec& sc = build_.scanner;
  const Vec2 d = p_B - Vec2(sc.mount.x_m, sc.mount.y_m);
  const double half_fov = 0.5 * sc.fov_rad;
  return std::fabs(wrapAngle(std::atan2(d.y(), d.x()) - sc.mount.yaw_rad)) <= half_fov && d.norm() > sc.range_min_m;
}

void IbisController::rememberBlindSectors(const Pose2& X_WB, double t_s) {
  // Kept scanner points leave the memory when old, far, or back in the field of view (the live
  // scan speaks for them there); the others join this step's obstacle points.
  const RobustParams& rp = params_.robust;
  const Vec2 here = X_WB.position();
  const std::size_t n_live = points_.size();
  blind_.erase(std::remove_if(blind_.begin(), blind_.end(),
                              [&](const RememberedHazard& m) {
                                return m.t_s < t_s - rp.blind_memory_s || (m.p_W - here).norm() > rp.blind_memory_range_m ||
                                       inScannerView(X_WB.inverseTransformPoint(m.p_W));
                              }),
               blind_.end());
  for (const RememberedHazard& m : blind_) points_.push_back(X_WB.inverseTransformPoint(m.p_W));
  const double merge2 = rp.blind_memory_merge_m * rp.blind_memory_merge_m;
  for (std::size_t i = 0; i < n_live; ++i) {
    if (points_[i].norm() > rp.blind_memory_range_m) continue;
    const Vec2 p_W = X_WB.transformPoint(points_[i]);
    auto near = std::find_if(blind_.begin(), blind_.end(),
                             [&](const RememberedHazard& m) { return (m.p_W - p_W).squaredNorm() <= merge2; });
    if (near != blind_.end()) {
      near->t_s = t_s;
    } else if (blind_.size() < kBlindCapacity) {
      blind_.push_back({p_W, t_s, false});
    } else {
      *std::min_element(blind_.begin(), blind_.end(), [](const RememberedHazard& a, const RememberedHazard& b) {
        return a.t_s < b.t_s;
      }) = {p_W, t_s, false};
    }
  }
}

void IbisController::keepOverhangsInsideMinRange(const Pose2& X_WB, double t_s, const SensorFrame* frame) {
  if (frame == nullptr || frame->ranges.size() != overhang_near_.size()) return;
  const RobustParams& rp = params_.robust;
  for (int k = 0; k < braitenberg_.sensors(); ++k) {
    const auto uk = static_cast<std::size_t>(k);
    const RangefinderGeometry& g = braitenberg_.geometry(k);
    if (!g.upTilted() || excluded_[uk]) {
      overhang_near_[uk] = 0;
      continue;
    }
    const RangeReading& r = frame->ranges[uk];
    const double r_min = g.spec().range_min_m;
    const HazardKind kind = braitenberg_.hazard(k).kind;
    const bool lost = kind == HazardKind::None && (!r.echo || r.range_m < r_min);
    // The overhang came closer than the minimum range: it lies between the unit and that range.
    if (overhang_near_[uk] != 0 && lost) rememberAt(X_WB.transformPoint(g.ray().pointB(0.5 * r_min)), t_s, true, true);
    overhang_near_[uk] = kind == HazardKind::Overhang && r.range_m < r_min + rp.overhang_keep_band_m ? 1 : 0;
  }
}

bool IbisController::overhangInSweep(const Pose2& X_WB) const {
  const double reach = build_.body.halfDiagonal_m() +
                       params_.robust.overhang_sweep_margin_m;
  for (const RememberedHazard& m : memory_) {
    if (!m.overhang) continue;
    const Vec2 p = X_WB.inverseTransformPoint(m.p_W);
    if (p.x() > 0.0 && p.norm() < reach) return true;
  }
  return false;
}

WheelSpeeds IbisController::backOff() const {
  const double hl = build_.body.halfLength_m(), hw = build_.body.halfWidth_m();
  constexpr double kRearClearance_m = 0.3;
  for (const Vec2& p : points_)
    if (p.x() < 0.0 && footprintGap_m(p, hl, hw) < kRearClearance_m)
      return {};
  const double v = params_.robust.overhang_backoff_mps;
  return {-v, -v};
}

const std::vector<Vec2>& IbisController::guardedPoints(const Pose2& X_WB) {
  // This step's points, and with route guidance every cell of the map within reach (the
  // blind-sector memory forgets; a wall beside a robot that dithered there does not go away).
  if (!params_.robust.route_guidance) return points_;
  guarded_.assign(points_.begin(), points_.end());
  route_.occupiedNear(X_WB, guard_.reach_m(params_.semiautonomy_speed_max_mps), guarded_);
  return guarded_;
}

WheelSpeeds IbisController::recover(const ControllerInput& in, double target_rad, const WheelSpeeds& u,
                                    const std::vector<Vec2>& guarded_B) {
  const RobustParams& rp = params_.robust;
  constexpr double kStillWheel_mps = 0.05;
  if (in.t_s >= recovery_until_s_) {
    const bool still = in.sensors != nullptr && in.sensors->odometry.t_s >= 0.0 &&
                       std::fabs(in.sensors->odometry.left_wheel_mps) < kStillWheel_mps &&
                       std::fabs(in.sensors->odometry.right_wheel_mps) < kStillWheel_mps;
    if (!still) {
      still_since_s_ = -1.0;
      return u;
    }
    if (still_since_s_ < 0.0) still_since_s_ = in.t_s;
    if (in.t_s - still_since_s_ < rp.recovery_after_s) return u;
    recovery_until_s_ = in.t_s + rp.recovery_hold_s;
    still_since_s_ = -1.0;
  }
  // Toward the target's side first (s = +1: left, a turn with u_R > u_L), then the turning moves
  // away from it (the straight ones have been tried).
  const double e = rp.recovery_speed_mps, s = target_rad >= 0.0 ? 1.0 : -1.0;
  auto sided = [](double side, double a, double b) { return side > 0.0 ? WheelSpeeds{a, b} : WheelSpeeds{b, a}; };
  const WheelSpeeds moves[] = {sided(s, 0.0, e),  sided(s, -e, e),  {e, e},           sided(s, -e, 0.0),
                               {-e, -e},          sided(-s, 0.0, e), sided(-s, -e, e), sided(-s, -e, 0.0)};
  for (const WheelSpeeds& m : moves)
    if (!guard_.touches(guarded_B, m)) return m;
  return {};
}

bool IbisController::driveStalled(const ControllerInput& in) {
  const RobustParams& rp = params_.robust;
  if (in.sensors == nullptr || in.sensors->odometry.t_s < 0.0) return false;
  const OdometryReading& od = in.sensors->odometry;
  auto stalled = [&](double cmd, double wheel) {
    return std::fabs(cmd) >= rp.stall_command_mps && std::fabs(wheel) < rp.stall_ratio * std::fabs(cmd);
  };
  if (!stalled(last_command_.left_mps, od.left_wheel_mps) && !stalled(last_command_.right_mps, od.right_wheel_mps)) {
    stall_since_s_ = -1.0;
    return false;
  }
  if (stall_since_s_ < 0.0) stall_since_s_ = in.t_s;
  return in.t_s - stall_since_s_ >= rp.stall_time_s;
}

double IbisController::freeAlong(double bearing_rad, double cap_m) const {
  const Vec2 u(std::cos(bearing_rad), std::sin(bearing_rad));
  double free_m = cap_m;
  const double corridor_m = params_.speed.corridorHalfWidth_m(!health_.scanner_failed);
  for (const Vec2& p : points_) {
    const double along = p.dot(u), lateral = std::fabs(u.x() * p.y() - u.y() * p.x());
    if (along > 0.0 && along < free_m && lateral <= corridor_m) free_m = along;
  }
  return free_m;
}

namespace {

/// NaN guard: a non-finite estimate or command would be turned into wheel speeds. Stop the run.
void requireFiniteInput(const ControllerInput& in) {
  const double v[] = {in.t_s, in.X_WB_estimate.x_m, in.X_WB_estimate.y_m, in.X_WB_estimate.yaw_rad, in.speed_mps,
                      in.goal_W.x(), in.goal_W.y(), in.operator_command.left_mps, in.operator_command.right_mps};
  for (double x : v)
    if (!std::isfinite(x))
      throw RunError("controller: non-finite input at t = " + std::to_string(in.t_s) +
                     " s (pose estimate, speed, goal or operator command); the run cannot go on");
}

}  // namespace

const SensorFrame* IbisController::detectFailures(const ControllerInput& in) {
  // Failure detection (paper §3.5) on the delivered readings; the sub-behaviours then see the
  // filtered frame. Runs in every mode so the flags stay current.
  const SensorFrame* frame = in.sensors;
  if (params_.detection.enabled && in.sensors != nullptr) {
    detector_.update(*in.sensors, in.t_s);
    frame = &detector_.filtered();
  }
  mergeHealth(in.health);
  return frame;
}

bool IbisController::updateMode(const ControllerInput& in, double e_m, ControllerOutput& out) {
  if (in.sensors != nullptr)
    for (const BumperReading& b : in.sensors->bumpers)
      if (b.contact) mode_ = Mode::EmergencyStop;
  if (params_.robust.contact_stop && !latched() && driveStalled(in)) mode_ = Mode::EmergencyStop;
  if (!latched() && params_.operator_abort_t_s && in.t_s >= *params_.operator_abort_t_s) mode_ = Mode::Aborted;
  if (!latched() && e_m <= params_.goal_reach_tolerance_m) mode_ = Mode::GoalReached;
  out.mode = mode_;
  if (latched()) return true;  // command 0
  if (mode_ == Mode::Teleoperation) {
    out.command = in.operator_command;
    return true;
  }
  return false;
}

void IbisController::perceive(const ControllerInput& in, const SensorFrame* frame, bool scanner_ok) {
  // Obstacle points in B: scanner obstacle beams, then the remembered rangefinder hazards, then
  // this step's convex rangefinder hazards.
  points_.clear();
  static const std::vector<RangeReading> kNoRanges;
  const ScanReading* scan = frame != nullptr ? &frame->scan : nullptr;
  if (scanner_ok && scan != nullptr && !scan->range_m.empty()) {
    const ScannerGeometry& g = vfh_.geometry();
    IBIS_CHECK(static_cast<int>(scan->range_m.size()) == g.beams() && scan->valid.size() == scan->range_m.size(),
               "scan size does not match the scanner spec");
    for (int i = 0; i < g.beams(); ++i) {
      const auto ui = static_cast<std::size_t>(i);
      if (g.isObstacle(i, scan->range_m[ui], scan->valid[ui] != 0, params_.vfh.ground_tolerance_m))
        points_.push_back(g.ray(i).pointB(scan->range_m[ui]));
    }
  }
  braitenberg_.classify(frame != nullptr ? frame->ranges : kNoRanges, excluded_);
  if (params_.robust.blind_memory_s > 0.0 && scanner_ok) rememberBlindSectors(in.X_WB_estimate, in.t_s);
  n_scan_ = points_.size();  // the live beams, then the kept blind-sector points
  if (params_.robust.overhang_keep) keepOverhangsInsideMinRange(in.X_WB_estimate, in.t_s, frame);
  rememberHazards(in.X_WB_estimate, in.t_s, !scanner_ok);
  n_vfh_ = n_scan_ + memory_.size();  // scanner beams + remembered holes/overhangs
}

int IbisController::nearestHazardSide(double* clearance_m) const {
  // The rangefinder-only robot may have stalled beside an obstacle the goal lies behind (a side
  // echo): the goal bearing then names the wrong side to follow it on. Use the nearest hazard's side.
  const double hl = build_.body.halfLength_m(), hw = build_.body.halfWidth_m();
  double best = std::numeric_limits<double>::infinity();
  int side = 0;
  for (const Vec2& p : points_) {
    if (p.x() < -hl) continue;
    const double c = footprintGap_m(p, hl, hw);
    if (c < best) {
      best = c;
      side = p.y() >= 0.0 ? 1 : -1;
    }
  }
  if (clearance_m != nullptr) *clearance_m = best;
  return side;
}

void IbisController::decideBehaviour(const ControllerInput& in, StepContext& ctx, ControllerOutput& out) {
  Situation s;
  s.obstacle_ahead = ctx.nearest_obstacle_m < params_.water_tank.front_blocked_distance_m;
  s.goal_bearing_rad = ctx.goal_bearing_rad;
  s.goal_bearing_clear = bearingClear(ctx.goal_bearing_rad, ctx.goal_distance_m, ctx.scanner_ok);
  s.speed_mps = in.speed_mps;
  if (!ctx.scanner_ok) s.obstacle_side = nearestHazardSide();
  // A route around what was seen is the way out of a local minimum: while one exists, an overflow
  // does not hand over to a follow behaviour (it would leave the route for the wall).
  if (ctx.routed) s.obstacle_ahead = false;
  if (params_.robust.deadlock_follow && !s.obstacle_ahead && !ctx.routed) {
    double clearance_m = 0.0;
    const int side = nearestHazardSide(&clearance_m);
    if (clearance_m < params_.robust.deadlock_clearance_m) {  // something to follow beside the robot
      s.obstacle_ahead = true;
      s.obstacle_side = side;
    }
  }
  // The free distance toward the goal counts only where the scanner looks: beside the robot (the
  // goal abeam of a followed wall) nothing is seen, and "nothing seen" is not "free".
  if (params_.robust.follow_leave != "study" && ctx.scanner_ok &&
      std::fabs(wrapAngle(ctx.goal_bearing_rad - build_.scanner.mount.yaw_rad)) <= 0.5 * build_.scanner.fov_rad)
    s.goal_free_m = freeAlong(ctx.goal_bearing_rad, std::min(ctx.goal_distance_m, params_.water_tank.clear_check_distance_m));
  const Behaviour beh =
      tank_.update(ctx.goal_distance_m, ctx.v_cap_mps * goalSpeedFactor(ctx.goal_distance_m, params_.speed), ctx.dt_s, s);
  out.behaviour = beh;
  out.water_tank_level = tank_.level();
  out.weights = weights(health_, params_, beh);
  ctx.behaviour = beh;
  ctx.target_rad = ctx.goal_bearing_rad;
  if (beh != Behaviour::GoToGoalAvoid)
    ctx.target_rad = followDirection(followSide(beh), points_.data(), points_.size(), params_.follow,
                                     params_.speed.corridorHalfWidth_m(ctx.scanner_ok))
                         .direction_rad;
  else if (!ctx.scanner_ok)
    ctx.target_rad = rangefinderTarget(ctx.goal_bearing_rad, ctx.goal_distance_m);
}

WheelSpeeds IbisController::weightedSum(const ControllerOutput& out) const {
  double ul = 0.0, ur = 0.0;
  for (std::size_t j = 0; j < 4; ++j) {
    ul += out.weights[j] * out.sub_behaviour[j].left_mps;
    ur += out.weights[j] * out.sub_behaviour[j].right_mps;
  }
  // Each wheel within the cap, both scaled together so that the turn is kept.
  const double v_cap = params_.semiautonomy_speed_max_mps;
  const double peak = std::max(std::fabs(ul), std::fabs(ur));
  if (peak > v_cap) {
    ul *= v_cap / peak;
    ur *= v_cap / peak;
  }
  return {ul, ur};
}

void IbisController::guideByRoute(const ControllerInput& in, StepContext& ctx) {
  // Every perceived obstacle point marks the map (the live scan, the kept points, the
  // rangefinder hazards); the sub-behaviours and the WaterTank then see the carrot as their goal
  // and the route's remaining length as the goal distance. No route: the study's straight line.
  route_.observe(in.X_WB_estimate, in.goal_W, points_.data(), points_.size());
  const std::optional<RouteGuide::Guidance> g = route_.guide(in.X_WB_estimate, in.goal_W, in.t_s);
  if (route_.distanceJump_m() != 0.0) tank_.shiftDistance(route_.distanceJump_m());
  if (!g) return;
  ctx.routed = true;
  ctx.goal_bearing_rad = goalHeadingError(in.X_WB_estimate, g->carrot_W);
  ctx.goal_distance_m = std::max(ctx.goal_distance_m, g->remaining_m);
  ctx.target_distance_m = (g->carrot_W - in.X_WB_estimate.position()).norm();
}

ControllerOutput IbisController::step(const ControllerInput& in) {
  const ControllerOutput out = decide(in);
  last_command_ = out.command;
  return out;
}

ControllerOutput IbisController::decide(const ControllerInput& in) {
  requireFiniteInput(in);
  ControllerOutput out;
  const double dt = has_last_t_ && in.t_s > last_t_s_ ? in.t_s - last_t_s_ : 1.0 / params_.control_rate_hz;
  has_last_t_ = true;
  last_t_s_ = in.t_s;

  const SensorFrame* frame = detectFailures(in);
  out.health = summarize(health_);
  const double e = (in.goal_W - in.X_WB_estimate.position()).norm();
  const double bearing = goalHeadingError(in.X_WB_estimate, in.goal_W);
  out.goal_distance_m = e;
  out.goal_heading_error_rad = bearing;
  out.nearest_obstacle_m = std::numeric_limits<double>::infinity();
  out.water_tank_level = tank_.level();
  out.behaviour = tank_.behaviour();
  out.weights = weights(health_, params_, tank_.behaviour());
  if (updateMode(in, e, out)) return out;

  const bool scanner_ok = !health_.scanner_failed;
  perceive(in, frame, scanner_ok);
  StepContext ctx{in, frame, health_, points_};
  ctx.n_scan = n_scan_;
  ctx.n_vfh = n_vfh_;
  ctx.dt_s = dt;
  ctx.goal_distance_m = e;
  ctx.goal_bearing_rad = bearing;
  ctx.target_distance_m = e;
  ctx.scanner_ok = scanner_ok;
  ctx.v_cap_mps = params_.semiautonomy_speed_max_mps;
  ctx.track_eff_m = track_eff_m_;
  if (params_.robust.route_guidance) guideByRoute(in, ctx);
  for (auto& sb : sub_) sb->prepare(ctx);  // the speed law V (sub-behaviour 2) before the WaterTank
  out.nearest_obstacle_m = ctx.nearest_obstacle_m;
  out.speed_law_mps = ctx.speed_mps;
  decideBehaviour(in, ctx, out);
  for (std::size_t j = 0; j < sub_.size(); ++j) out.sub_behaviour[j] = sub_[j]->wheels(ctx, out);
  out.command = weightedSum(out);
  const bool recovery = params_.robust.recovery_after_s > 0.0;
  // The guard's points (with route guidance: the mapped cells in reach), gathered once per step.
  const std::vector<Vec2>* guarded = params_.robust.footprint_guard || recovery ? &guardedPoints(in.X_WB_estimate) : nullptr;
  if (params_.robust.footprint_guard) out.command = guard_.guard(*guarded, out.command);
  backing_off_ = params_.robust.overhang_keep && overhangInSweep(in.X_WB_estimate);
  if (backing_off_) out.command = backOff();
  if (recovery) out.command = recover(in, ctx.target_rad, out.command, *guarded);
  return out;
}

}  // namespace ibis::control
