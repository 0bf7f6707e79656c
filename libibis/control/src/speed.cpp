#include "ibis/control/speed.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ibis::control {

double goalSpeedFactor(double e_m, const SpeedParams& p) {
  return std::clamp(e_m / p.goal_slowdown_distance_m, p.goal_speed_factor_min, 1.0);
}

double obstacleSpeedFactor(double d_m, const SpeedParams& p) {
  if (!std::isfinite(d_m)) return 1.0;
  return std::clamp((d_m - p.obstacle_stop_distance_m) / (p.obstacle_slowdown_distance_m - p.obstacle_stop_distance_m),
                    0.0, 1.0);
}

double speedLaw(double e_m, double d_m, double v_cap_mps, const SpeedParams& p) {
  return v_cap_mps * goalSpeedFactor(e_m, p) * obstacleSpeedFactor(d_m, p);
}

double proximitySpeedFactor(double c_m, const SpeedParams& p) {
  if (!std::isfinite(c_m)) return 1.0;
  return p.proximity_speed_min + (1.0 - p.proximity_speed_min) * std::clamp(c_m / p.proximity_slowdown_m, 0.0, 1.0);
}

double speedLaw(double e_m, double d_m, double c_m, double v_cap_mps, const SpeedParams& p) {
  return v_cap_mps * goalSpeedFactor(e_m, p) * std::min(obstacleSpeedFactor(d_m, p), proximitySpeedFactor(c_m, p));
}

double nearestClearance(const Vec2* pts, std::size_t n, double hl_m, double hw_m) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < n; ++i) {
    if (pts[i].x() < 0.0) continue;
    best = std::min(best, footprintGap_m(pts[i], hl_m, hw_m));
  }
  return best;
}

WheelSpeeds speedWheels(double v_mps, const SpeedParams& p) {
  const double u = (1.0 - p.avoid_speed_share) * v_mps;
  return {u, u};
}

bool inPassage(const Vec2* pts, std::size_t n, double hl_m, double hw_m, double side_gap_m) {
  bool left = false, right = false;
  for (std::size_t i = 0; i < n && !(left && right); ++i) {
    const Vec2& p = pts[i];
    if (std::fabs(p.x()) > hl_m) continue;
    left = left || (p.y() > hw_m && p.y() - hw_m <= side_gap_m);
    right = right || (p.y() < -hw_m && -p.y() - hw_m <= side_gap_m);
  }
  return left && right;
}

double nearestInCorridor(const Vec2* pts, std::size_t n, double half_width_m) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < n; ++i)
    if (pts[i].x() > 0.0 && std::fabs(pts[i].y()) <= half_width_m) best = std::min(best, pts[i].x());
  return best;
}

}  // namespace ibis::control
