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
}

IbisController::IbisController(const ControllerParams& params, const SensorSuiteSpec& robot_build)
    : params_(params),
      build_(robot_build),
      track_eff_m_(params.track_eff_factor * robot_build.body.track_m),
      vfh_(params.vfh, robot_build.scanner),
      braitenberg_(params.braitenberg, robot_build.rangefinders),
      tank_(params.water_tank),
      detector_(params.detection, robot_build) {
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
                  kMemoryCapacity);
  memory_.reserve(kMemoryCapacity);
  teleop_reason_.reserve(64);
}

IbisController::~IbisController() = default;

void IbisController::reset() {
  vfh_.reset();
  for (auto& sb : sub_) sb->reset();
  tank_.reset();
  points_.clear();
  memory_.clear();
  mode_ = Mode::Semiautonomy;
  teleop_reason_.clear();
  has_last_t_ = false;
  deflect_side_ = 0;
  detector_.reset();
  health_.scanner_failed = false;
  std::fill(health_.rangefinder_failed.begin(), health_.rangefinder_failed.end(), false);
  std::fill(excluded_.begin(), excluded_.end(), false);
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
}

bool IbisController::bearingClear(double bearing_rad, double e_m, bool scanner_ok) const {
  // The bearing can only be judged clear where the working sensors look.
  const WaterTankParams& wt = params_.water_tank;
  if (std::fabs(bearing_rad) > (scanner_ok ? wt.leave_max_bearing_rad : wt.leave_max_bearing_no_scanner_rad))
    return false;
  const Vec2 u(std::cos(bearing_rad), std::sin(bearing_rad));
  const double reach = std::min(e_m, params_.water_tank.clear_check_distance_m);
  for (const Vec2& p : points_) {
    const double along = p.dot(u), lateral = std::fabs(u.x() * p.y() - u.y() * p.x());
    if (along > 0.0 && along < reach && lateral <= params_.speed.corridor_half_width_m) return false;
  }
  return true;
}

double IbisController::rangefinderTarget(double bearing_rad, double e_m) {
  // Without the scanner there is no VFH to bend the goal heading round an obstacle: sub-behaviour 1
  // steers straight at the goal while sub-behaviour 4 (weight c4 alpha < c1) turns away, and the two
  // cancel into a standstill in front of the obstacle. Steer instead for the free direction nearest
  // the goal bearing, judged on the rangefinder hazards seen and remembered; keep turning to the side
  // chosen before so that the robot does not swing between the two sides of one obstacle.
  const double reach = std::min(e_m, params_.water_tank.clear_check_distance_m);
  auto clear = [&](double a) {
    const Vec2 u(std::cos(a), std::sin(a));
    for (const Vec2& p : points_) {
      const double along = p.dot(u), lateral = std::fabs(u.x() * p.y() - u.y() * p.x());
      if (along > 0.0 && along < reach && lateral <= params_.speed.corridor_half_width_m) return false;
    }
    return true;
  };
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
    const Vec2 p_W = X_WB.transformPoint(braitenberg_.hazard(k).point_B);
    auto near = std::find_if(memory_.begin(), memory_.end(), [&](const RememberedHazard& m) {
      return (m.p_W - p_W).squaredNorm() <= bp.memory_merge_m * bp.memory_merge_m;
    });
    if (near != memory_.end()) {
      near->t_s = t_s;  // keep the position: a hole's point moves with the ground spot
    } else if (memory_.size() < kMemoryCapacity) {
      memory_.push_back({p_W, t_s});
    } else {  // full: replace the oldest
      *std::min_element(memory_.begin(), memory_.end(),
                        [](const RememberedHazard& a, const RememberedHazard& b) { return a.t_s < b.t_s; }) = {p_W, t_s};
    }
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
  n_scan_ = points_.size();
  rememberHazards(in.X_WB_estimate, in.t_s, !scanner_ok);
  n_vfh_ = n_scan_ + memory_.size();  // scanner beams + remembered holes/overhangs
}

int IbisController::nearestHazardSide() const {
  // The rangefinder-only robot may have stalled beside an obstacle the goal lies behind (a side
  // echo): the goal bearing then names the wrong side to follow it on. Use the nearest hazard's side.
  const double hl = build_.body.halfLength_m(), hw = build_.body.halfWidth_m();
  double best = std::numeric_limits<double>::infinity();
  int side = 0;
  for (const Vec2& p : points_) {
    if (p.x() < -hl) continue;
    const double c = std::hypot(std::max(0.0, std::fabs(p.x()) - hl), std::max(0.0, std::fabs(p.y()) - hw));
    if (c < best) {
      best = c;
      side = p.y() >= 0.0 ? 1 : -1;
    }
  }
  return side;
}

void IbisController::decideBehaviour(const ControllerInput& in, StepContext& ctx, ControllerOutput& out) {
  Situation s;
  s.obstacle_ahead = ctx.nearest_obstacle_m < params_.water_tank.front_blocked_distance_m;
  s.goal_bearing_rad = ctx.goal_bearing_rad;
  s.goal_bearing_clear = bearingClear(ctx.goal_bearing_rad, ctx.goal_distance_m, ctx.scanner_ok);
  s.speed_mps = in.speed_mps;
  if (!ctx.scanner_ok) s.obstacle_side = nearestHazardSide();
  const Behaviour beh =
      tank_.update(ctx.goal_distance_m, ctx.v_cap_mps * goalSpeedFactor(ctx.goal_distance_m, params_.speed), ctx.dt_s, s);
  out.behaviour = beh;
  out.water_tank_level = tank_.level();
  out.weights = weights(health_, params_, beh);
  ctx.behaviour = beh;
  ctx.target_rad = ctx.goal_bearing_rad;
  if (beh != Behaviour::GoToGoalAvoid)
    ctx.target_rad = followDirection(followSide(beh), points_.data(), points_.size(), params_.follow,
                                     params_.speed.corridor_half_width_m)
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

ControllerOutput IbisController::step(const ControllerInput& in) {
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
  ctx.scanner_ok = scanner_ok;
  ctx.v_cap_mps = params_.semiautonomy_speed_max_mps;
  ctx.track_eff_m = track_eff_m_;
  for (auto& sb : sub_) sb->prepare(ctx);  // the speed law V (sub-behaviour 2) before the WaterTank
  out.nearest_obstacle_m = ctx.nearest_obstacle_m;
  out.speed_law_mps = ctx.speed_mps;
  decideBehaviour(in, ctx, out);
  for (std::size_t j = 0; j < sub_.size(); ++j) out.sub_behaviour[j] = sub_[j]->wheels(ctx, out);
  out.command = weightedSum(out);
  return out;
}

}  // namespace ibis::control
