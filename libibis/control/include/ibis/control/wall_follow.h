#pragma once
/// Steering of the follow-obstacle behaviours: wall following at a set lateral distance from
/// body-frame obstacle points (scanner obstacle beams and rangefinder hazards on that side).
/// side = +1: FollowObstacleLeft (obstacle kept on the robot's LEFT), -1: FollowObstacleRight.
///   obstacle ahead in the corridor closer than front_turn_distance -> turn away: -side * front_turn_angle
///   obstacle seen on that side (x_B in [-look_behind, look_ahead]) at lateral distance d
///       -> side * clip(gain (d - distance_set), +-max_angle)   (too far: toward it, too close: away)
///   obstacle lost -> side * search_angle (arc around its end)
/// The returned direction replaces the goal bearing as the target of sub-behaviours 1 and 3;
/// the behaviour's own weight set is params.follow.weights.
#include <cstddef>

#include "ibis/control/controller.h"
#include "ibis/control/params.h"

namespace ibis::control {

struct FollowResult {
  double direction_rad{0.0};  ///< body frame, positive left
  bool wall_seen{false};
  bool front_blocked{false};
  double side_distance_m{0.0};   ///< +inf when not seen
  double front_distance_m{0.0};  ///< +inf when not seen
};

[[nodiscard]] int followSide(Behaviour b);  ///< +1 left, -1 right, 0 for GoToGoalAvoid

[[nodiscard]] FollowResult followDirection(int side, const Vec2* points_B, std::size_t n, const FollowParams& p,
                                           double corridor_half_width_m);

}  // namespace ibis::control
