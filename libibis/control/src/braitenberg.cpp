#include "ibis/control/braitenberg.h"

#include <algorithm>
#include <cmath>

namespace ibis::control {

Braitenberg::Braitenberg(const BraitenbergParams& params, const std::vector<RangefinderSpec>& rangefinders)
    : params_(params), classify_{params.ground_tolerance_m, params.overhang_clearance_height_m} {
  for (const auto& spec : rangefinders) {
    geometry_.emplace_back(spec);
    const double th = geometry_.back().ray().yaw_B_rad;
    const double c = std::cos(th), s = std::sin(th), lateral = std::max(c, params.side_weight);
    slow_.push_back(params.slow_gain * std::max(0.0, c));
    left_.push_back(params.turn_gain * std::max(0.0, -s) * lateral + (std::fabs(s) < 0.1 && c > 0.0 ? params.centre_bias : 0.0));
    right_.push_back(params.turn_gain * std::max(0.0, s) * lateral);
  }
  for (const auto& o : params.sensors) {
    std::size_t k = 0;
    while (k < rangefinders.size() && rangefinders[k].name != o.name) ++k;
    if (k == rangefinders.size()) throw ConfigError(o.where, "no rangefinder named '" + o.name + "' on this robot");
    slow_[k] = o.slow;
    left_[k] = o.left;
    right_[k] = o.right;
  }
  proximity_.assign(geometry_.size(), 0.0);
  hazards_.assign(geometry_.size(), RangeHazard{});
}

const BraitenbergResult& Braitenberg::update(const std::vector<RangeReading>& readings,
                                             const std::vector<bool>& failed, double v_share_mps) {
  classify(readings, failed);
  return wheels(v_share_mps);
}

void Braitenberg::classify(const std::vector<RangeReading>& readings, const std::vector<bool>& failed) {
  const std::size_t n = geometry_.size();
  IBIS_CHECK(readings.empty() || readings.size() == n, "rangefinder readings do not match the robot's rangefinders");
  IBIS_CHECK(failed.empty() || failed.size() == n, "rangefinder health flags do not match the robot's rangefinders");
  BraitenbergResult r;
  sum_slow_ = sum_left_ = sum_right_ = 0.0;
  const double span = params_.proximity_far_m - params_.proximity_near_m;
  for (std::size_t k = 0; k < n; ++k) {
    hazards_[k] = RangeHazard{};
    proximity_[k] = 0.0;
    if (readings.empty() || (!failed.empty() && failed[k])) continue;
    hazards_[k] = geometry_[k].classify(readings[k], classify_);
    double p = 0.0;
    switch (hazards_[k].kind) {
      case HazardKind::None: break;
      case HazardKind::Concave: p = params_.hole_proximity; break;
      case HazardKind::Convex:
      case HazardKind::Overhang:
        p = std::clamp((params_.proximity_far_m - hazards_[k].horizontal_m) / span, 0.0, 1.0);
        break;
    }
    if (hazards_[k].kind != HazardKind::None) ++r.hazards;
    proximity_[k] = p;
    r.max_proximity = std::max(r.max_proximity, p);
    sum_slow_ += slow_[k] * p;
    sum_left_ += left_[k] * p;
    sum_right_ += right_[k] * p;
  }
  r.speed_factor = std::max(0.0, 1.0 - sum_slow_);
  result_ = r;
}

WheelSpeeds Braitenberg::law(double v_share_mps, double slow, double left, double right) const {
  const double v = v_share_mps * std::max(0.0, 1.0 - slow);
  return {v - params_.turn_speed_mps * std::min(1.0, left), v - params_.turn_speed_mps * std::min(1.0, right)};
}

const BraitenbergResult& Braitenberg::wheels(double v_share_mps) {
  result_.u = law(v_share_mps, sum_slow_, sum_left_, sum_right_);
  return result_;
}

WheelSpeeds Braitenberg::wheelsWithin(double v_share_mps, double max_horizontal_m) const {
  double slow = 0.0, left = 0.0, right = 0.0;
  for (std::size_t k = 0; k < geometry_.size(); ++k) {
    if (hazards_[k].kind == HazardKind::Convex && hazards_[k].horizontal_m > max_horizontal_m) continue;
    slow += slow_[k] * proximity_[k];
    left += left_[k] * proximity_[k];
    right += right_[k] * proximity_[k];
  }
  return law(v_share_mps, slow, left, right);
}

}  // namespace ibis::control
