#include "ibis/control/ibis_controller.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "ibis/control/goal_heading.h"
#include "ibis/control/speed.h"
#include "ibis/control/weights.h"

namespace ibis::control {

IbisController::IbisController(const ControllerParams& params, const SensorSuiteSpec& robot_build, double track_m)
    : params_(params),
      build_(robot_build),
      track_eff_m_(params.track_eff_factor * track_m),
      vfh_(params.vfh, robot_build.scanner),
      braitenberg_(params.braitenberg, robot_build.rangefinders),
      tank_(params.water_tank) {
  IBIS_CHECK(track_m > 0.0, "track must be > 0");
  points_.reserve(static_cast<std::size_t>(robot_build.scanner.beams) + robot_build.rangefinders.size());
  teleop_reason_.reserve(64);
}

void IbisController::reset() {
  vfh_.reset();
  tank_.reset();
  points_.clear();
  mode_ = Mode::Semiautonomy;
  teleop_reason_.clear();
  has_last_t_ = false;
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

ControllerOutput IbisController::step(const ControllerInput& in) {
  ControllerOutput out;
  const double dt = has_last_t_ && in.t_s > last_t_s_ ? in.t_s - last_t_s_ : 1.0 / params_.control_rate_hz;
  has_last_t_ = true;
  last_t_s_ = in.t_s;

  const double e = (in.goal_W - in.X_WB_estimate.position()).norm();
  const double bearing = goalHeadingError(in.X_WB_estimate, in.goal_W);
  out.goal_distance_m = e;
  out.goal_heading_error_rad = bearing;
  out.nearest_obstacle_m = std::numeric_limits<double>::infinity();
  out.water_tank_level = tank_.level();
  out.behaviour = tank_.behaviour();
  out.weights = weights(in.health, params_, tank_.behaviour());

  if (in.sensors != nullptr)
    for (const BumperReading& b : in.sensors->bumpers)
      if (b.contact) mode_ = Mode::EmergencyStop;
  if (!latched() && params_.operator_abort_t_s && in.t_s >= *params_.operator_abort_t_s) mode_ = Mode::Aborted;
  if (!latched() && e <= params_.goal_reach_tolerance_m) mode_ = Mode::GoalReached;
  out.mode = mode_;
  if (latched()) return out;  // command 0
  if (mode_ == Mode::Teleoperation) {
    out.command = in.operator_command;
    return out;
  }

  // --- perception: obstacle points in B (scanner obstacle beams, then rangefinder hazards)
  points_.clear();
  const bool scanner_ok = !in.health.scanner_failed;
  static const std::vector<RangeReading> kNoRanges;
  const ScanReading* scan = in.sensors != nullptr ? &in.sensors->scan : nullptr;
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
  const std::size_t n_scan = points_.size();
  braitenberg_.classify(in.sensors != nullptr ? in.sensors->ranges : kNoRanges, in.health.rangefinder_failed);
  for (int k = 0; k < braitenberg_.sensors(); ++k)
    if (braitenberg_.hazard(k).kind != HazardKind::None) points_.push_back(braitenberg_.hazard(k).point_B);

  // --- sub-behaviour 2: speed
  const SpeedParams& sp = params_.speed;
  const double v_cap = params_.semiautonomy_speed_max_mps;
  const double d_obs = nearestInCorridor(points_.data(), points_.size(), sp.corridor_half_width_m);
  const double V = speedLaw(e, d_obs, v_cap, sp);
  out.nearest_obstacle_m = d_obs;
  out.speed_law_mps = V;

  // --- WaterTank: which composite behaviour
  Situation s;
  s.obstacle_ahead = d_obs < params_.water_tank.front_blocked_distance_m;
  s.goal_bearing_rad = bearing;
  s.goal_bearing_clear = bearingClear(bearing, e, scanner_ok);
  const Behaviour beh = tank_.update(e, v_cap * goalSpeedFactor(e, sp), dt, s);
  out.behaviour = beh;
  out.water_tank_level = tank_.level();
  out.weights = weights(in.health, params_, beh);

  double target = bearing;
  if (beh != Behaviour::GoToGoalAvoid)
    target = followDirection(followSide(beh), points_.data(), points_.size(), params_.follow, sp.corridor_half_width_m)
                 .direction_rad;

  // --- sub-behaviours
  const double v_share = sp.avoid_speed_share * V;
  out.sub_behaviour[0] = goalHeadingWheels(target, params_.heading, track_eff_m_);
  out.sub_behaviour[1] = speedWheels(V, sp);
  if (scanner_ok) {
    const VfhResult& r = vfh_.updatePoints(points_.data(), n_scan, target, in.X_WB_estimate.yaw_rad);
    out.sub_behaviour[2] = vfhWheels(r, v_share, track_eff_m_);
    out.vfh_direction_rad = r.direction_rad;
    out.vfh_blocked = r.blocked;
  }
  out.sub_behaviour[3] = braitenberg_.wheels(v_share).u;

  double ul = 0.0, ur = 0.0;
  for (std::size_t j = 0; j < 4; ++j) {
    ul += out.weights[j] * out.sub_behaviour[j].left_mps;
    ur += out.weights[j] * out.sub_behaviour[j].right_mps;
  }
  const double peak = std::max(std::fabs(ul), std::fabs(ur));
  if (peak > v_cap) {
    ul *= v_cap / peak;
    ur *= v_cap / peak;
  }
  out.command = {ul, ur};
  return out;
}

}  // namespace ibis::control
