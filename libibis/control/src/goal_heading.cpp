#include "ibis/control/goal_heading.h"

#include <algorithm>
#include <cmath>

namespace ibis::control {

double goalHeadingError(const Pose2& X_WB, const Vec2& goal_W) {
  const Vec2 d = goal_W - X_WB.position();
  return wrapAngle(std::atan2(d.y(), d.x()) - X_WB.yaw_rad);
}

double headingOmega(double err_rad, const HeadingParams& p) {
  return std::clamp(p.gain_per_s * err_rad, -p.omega_max_radps, p.omega_max_radps);
}

WheelSpeeds turnWheels(double omega_radps, double track_eff_m) {
  const double half = 0.5 * omega_radps * track_eff_m;
  return {-half, half};
}

WheelSpeeds goalHeadingWheels(double err_rad, const HeadingParams& p, double track_eff_m) {
  return turnWheels(headingOmega(err_rad, p), track_eff_m);
}

}  // namespace ibis::control
