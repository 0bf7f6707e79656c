#include "ibis/control/water_tank.h"

#include <algorithm>
#include <cmath>

namespace ibis::control {

Behaviour WaterTank::select(const Situation& s) {
  if (!s.obstacle_ahead) return Behaviour::GoToGoalAvoid;
  // Keep a known obstacle on its own side: following it from the other side turns the robot into it.
  if (s.obstacle_side != 0) return s.obstacle_side > 0 ? Behaviour::FollowObstacleLeft : Behaviour::FollowObstacleRight;
  return s.goal_bearing_rad <= 0.0 ? Behaviour::FollowObstacleLeft : Behaviour::FollowObstacleRight;
}

double WaterTank::capacity() const {
  return params_.capacity_m * (behaviour_ == Behaviour::GoToGoalAvoid ? 1.0 : params_.follow_capacity_factor);
}

void WaterTank::reset() {
  level_ = 0.0;
  behaviour_ = Behaviour::GoToGoalAvoid;
  has_prev_ = false;
  prev_e_m_ = e_switch_m_ = e_best_m_ = 0.0;
  switched_ = false;
}

void WaterTank::shiftDistance(double d_m) {
  prev_e_m_ += d_m;
  e_switch_m_ += d_m;
  e_best_m_ += d_m;
}

void WaterTank::setBehaviour(Behaviour b, double e_m) {
  switched_ = b != behaviour_;
  behaviour_ = b;
  level_ = 0.0;
  e_switch_m_ = e_best_m_ = e_m;
}

bool WaterTank::leaveFollow(double e_m, const Situation& s) const {
  if (behaviour_ == Behaviour::GoToGoalAvoid || !s.goal_bearing_clear) return false;
  if (rule_ == LeaveRule::BestDistance) return e_m - s.goal_free_m < e_best_m_ - params_.leave_progress_m;
  return e_m < e_switch_m_ - params_.leave_progress_m;
}

Behaviour WaterTank::update(double e_m, double v_ref_mps, double dt_s, const Situation& s) {
  switched_ = false;
  if (!has_prev_) {
    has_prev_ = true;
    prev_e_m_ = e_m;
    e_switch_m_ = e_best_m_ = e_m;
    return behaviour_;
  }
  const double progress =
      behaviour_ == Behaviour::GoToGoalAvoid ? prev_e_m_ - e_m : std::fabs(s.speed_mps) * dt_s;
  prev_e_m_ = e_m;
  const double expected = params_.k_exp * v_ref_mps * dt_s;
  level_ = std::max(0.0, level_ + std::max(0.0, expected - progress) - params_.leak_mps * dt_s);
  if (!params_.enabled) return behaviour_;

  if (leaveFollow(e_m, s)) {
    setBehaviour(Behaviour::GoToGoalAvoid, e_m);
    return behaviour_;
  }
  e_best_m_ = std::min(e_best_m_, e_m);
  if (level_ >= capacity()) {
    const Behaviour next = behaviour_ == Behaviour::GoToGoalAvoid ? select(s) : Behaviour::GoToGoalAvoid;
    setBehaviour(next, e_m);  // empties the tank even when the behaviour stays
  }
  return behaviour_;
}

}  // namespace ibis::control
