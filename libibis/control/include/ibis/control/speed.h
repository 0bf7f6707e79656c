#pragma once
/// Sub-behaviour 2: the common speed (docs/study.md#4-the-reconstruction-in-ibis). The speed law
///   V = V_cap * g(e) * h(d),  g = clip(e / goal_slowdown, goal_speed_factor_min (0), 1),
///   h = clip((d - stop) / (slowdown - stop), 0, 1)   (h = 1 when nothing is in range)
/// gives the full cap far from the goal with no obstacle in sensor range, and ramps down near the
/// goal and near obstacles. d is the nearest obstacle in the robot's path corridor (scanner
/// obstacle beams and rangefinder hazards), measured along x_B from the body origin.
///
/// Speed convention of the weighted sum u_i = sum_j c_j u_ij (see ibis_controller.h): the forward
/// speed V is shared between sub-behaviour 2 and the avoidance sub-behaviours,
///   u_L2 = u_R2 = (1 - sigma) V,  forward parts of u_3, u_4 = sigma V f_3, sigma V f_4,
/// with sigma = avoid_speed_share and f_j in [0, 1] their own clearance factors. With the nominal
/// weights (c2 = 1, c3 + c4 = 1) and a clear field the sum is V = V_cap; a failed sensor lowers
/// c3 + c4 and so the top speed, as the study intends.
#include <algorithm>
#include <cmath>
#include <cstddef>

#include "ibis/control/controller.h"
#include "ibis/control/params.h"

namespace ibis::control {

[[nodiscard]] double goalSpeedFactor(double goal_distance_m, const SpeedParams& p);
/// nearest_obstacle_m = +inf when nothing is seen.
[[nodiscard]] double obstacleSpeedFactor(double nearest_obstacle_m, const SpeedParams& p);
/// V in [0, v_cap].
[[nodiscard]] double speedLaw(double goal_distance_m, double nearest_obstacle_m, double v_cap_mps,
                              const SpeedParams& p);
/// m + (1 - m) clip(c / proximity_slowdown_m, 0, 1): c = footprint clearance of the nearest
/// obstacle beside or ahead of the robot (+inf: none), m = proximity_speed_min.
[[nodiscard]] double proximitySpeedFactor(double clearance_m, const SpeedParams& p);
/// V = V_cap g(e) min(h(d), proximitySpeedFactor(c)).
[[nodiscard]] double speedLaw(double goal_distance_m, double nearest_obstacle_m, double nearest_clearance_m,
                              double v_cap_mps, const SpeedParams& p);
/// u_L2 = u_R2 = (1 - sigma) V.
[[nodiscard]] WheelSpeeds speedWheels(double v_mps, const SpeedParams& p);

/// Smallest distance from the footprint rectangle [-hl, hl] x [-hw, hw] (body frame) to a point
/// with x_B >= 0 (beside or ahead; points behind the centre do not slow the robot); +inf if none.
/// Distance from p_B (body frame) to the body rectangle half_length_m x half_width_m (0 inside).
[[nodiscard]] inline double footprintGap_m(const Vec2& p_B, double half_length_m, double half_width_m) {
  return std::hypot(std::max(0.0, std::fabs(p_B.x()) - half_length_m), std::max(0.0, std::fabs(p_B.y()) - half_width_m));
}
[[nodiscard]] double nearestClearance(const Vec2* points_B, std::size_t n, double half_length_m, double half_width_m);
/// A passage: points beside the body (|x_B| <= half_length) on its left and on its right, each
/// within side_gap_m of that side.
[[nodiscard]] bool inPassage(const Vec2* points_B, std::size_t n, double half_length_m, double half_width_m,
                             double side_gap_m);
/// Nearest obstacle ahead in the corridor |y_B| <= half_width, x_B > 0: min x_B (+inf if none).
[[nodiscard]] double nearestInCorridor(const Vec2* points_B, std::size_t n, double half_width_m);

}  // namespace ibis::control
