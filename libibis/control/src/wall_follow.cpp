#include "ibis/control/wall_follow.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "ibis/control/speed.h"

namespace ibis::control {

int followSide(Behaviour b) {
  switch (b) {
    case Behaviour::FollowObstacleLeft: return 1;
    case Behaviour::FollowObstacleRight: return -1;
    case Behaviour::GoToGoalAvoid: return 0;
  }
  return 0;
}

FollowResult followDirection(int side, const Vec2* pts, std::size_t n, const FollowParams& p, double hw_m) {
  IBIS_CHECK(side == 1 || side == -1, "follow side must be +1 or -1");
  FollowResult r;
  r.front_distance_m = nearestInCorridor(pts, n, hw_m);
  r.side_distance_m = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < n; ++i) {
    const double lateral = side * pts[i].y();
    if (lateral > 0.0 && pts[i].x() >= -p.look_behind_m && pts[i].x() <= p.look_ahead_m)
      r.side_distance_m = std::min(r.side_distance_m, lateral);
  }
  r.wall_seen = std::isfinite(r.side_distance_m);
  r.front_blocked = r.front_distance_m < p.front_turn_distance_m;
  if (r.front_blocked) {
    r.direction_rad = -side * p.front_turn_angle_rad;
  } else if (r.wall_seen) {
    r.direction_rad =
        side * std::clamp(p.gain_rad_per_m * (r.side_distance_m - p.distance_set_m), -p.max_angle_rad, p.max_angle_rad);
  } else {
    r.direction_rad = side * p.search_angle_rad;
  }
  return r;
}

}  // namespace ibis::control
