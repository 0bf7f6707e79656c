#include "ibis/control/footprint_guard.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "ibis/control/speed.h"
#include "ibis/core/error.h"

namespace ibis::control {

FootprintGuard::FootprintGuard(const RobustParams& params, const BodySpec& body, double track_eff_m)
    : margin_m_(params.footprint_guard_margin_m),
      decel_mps2_(params.footprint_guard_decel_mps2),
      latency_s_(params.footprint_guard_latency_s),
      half_length_m_(body.halfLength_m()),
      half_width_m_(body.halfWidth_m()),
      half_diagonal_m_(body.halfDiagonal_m()),
      track_eff_m_(track_eff_m),
      creep_mps_(params.footprint_guard_creep_mps) {
  IBIS_CHECK(decel_mps2_ > 0.0 && track_eff_m_ > 0.0, "footprint guard: the braking and the track must be > 0");
}

double FootprintGuard::reach_m(double v_max_mps) const {
  return half_diagonal_m_ + margin_m_ + v_max_mps * (v_max_mps / decel_mps2_ + latency_s_);
}

bool FootprintGuard::touches(const std::vector<Vec2>& points_B, const WheelSpeeds& u) const {
  // Constant (v, omega) from the present pose; the grown rectangle at every 0.05 s of the
  // stopping time (v / decel + latency). A point already inside the margin (a wall the robot
  // stands beside) may not come any closer to the body, so that it does not veto driving along
  // it or away from it, and the robot does not creep onto it either (the map's points carry the
  // pose estimate's error); one already inside the body (a contact) cannot be helped and is left
  // out.
  const double v = 0.5 * (u.left_mps + u.right_mps), omega = (u.right_mps - u.left_mps) / track_eff_m_;
  const double horizon_s = std::fabs(v) / decel_mps2_ + latency_s_;
  const bool turning = std::fabs(omega) > 1e-9;
  auto inside = [](const Vec2& q, double hl, double hw) { return std::fabs(q.x()) <= hl && std::fabs(q.y()) <= hw; };
  auto gap = [&](const Vec2& q) { return footprintGap_m(q, half_length_m_, half_width_m_); };
  constexpr double kStep_s = 0.05;
  constexpr double kCloserTolerance_m = 0.005;  // the sweep's arc steps, not a motion toward the point
  for (const Vec2& p : points_B) {
    if (inside(p, half_length_m_, half_width_m_)) continue;
    const bool within_margin = inside(p, half_length_m_ + margin_m_, half_width_m_ + margin_m_);
    const double gap0_m = within_margin ? gap(p) : 0.0;
    for (double t = kStep_s; t <= horizon_s + 1e-9; t += kStep_s) {
      const double th = omega * t;
      const Pose2 X_BT{turning ? v / omega * std::sin(th) : v * t, turning ? v / omega * (1.0 - std::cos(th)) : 0.0, th};
      const Vec2 q = X_BT.inverseTransformPoint(p);
      if (within_margin ? gap(q) < gap0_m - kCloserTolerance_m : inside(q, half_length_m_ + margin_m_, half_width_m_ + margin_m_))
        return true;
    }
  }
  return false;
}

WheelSpeeds FootprintGuard::guard(const std::vector<Vec2>& points_B, const WheelSpeeds& u) const {
  if (!touches(points_B, u)) return u;
  // The safe command nearest the asked one (wheel-speed distance) on a grid of its forward share
  // and its turn, each from 100 % down to 0: in a passage the asked turn is often the unsafe part,
  // and driving on straight is safe. Forward (or standing) commands first; then creeping straight
  // ahead (a turn that the walls beside the body block is often free a little further on, at a
  // junction or where the passage widens); then the asked command's backward shares; nothing
  // safe: stop.
  const double v = 0.5 * (u.left_mps + u.right_mps), w = 0.5 * (u.right_mps - u.left_mps);
  constexpr double kShares[] = {1.0, 0.75, 0.5, 0.25, 0.0};
  auto nearest = [&](bool backward, WheelSpeeds& best) {
    double best_cost = std::numeric_limits<double>::infinity();
    for (double fv : kShares)
      for (double fw : kShares) {
        if ((fv == 1.0 && fw == 1.0) || (fv * v < 0.0) != backward) continue;  // u itself touches
        const WheelSpeeds c{fv * v - fw * w, fv * v + fw * w};
        if (c.left_mps == 0.0 && c.right_mps == 0.0) continue;  // a stop is the last resort
        const double cost = (1.0 - fv) * (1.0 - fv) * v * v + (1.0 - fw) * (1.0 - fw) * w * w;
        if (cost < best_cost && !touches(points_B, c)) {
          best = c;
          best_cost = cost;
        }
      }
    return best_cost < std::numeric_limits<double>::infinity();
  };
  WheelSpeeds c{};
  if (nearest(false, c)) return c;
  const WheelSpeeds creep{creep_mps_, creep_mps_};
  if (creep_mps_ > 0.0 && !touches(points_B, creep)) return creep;
  if (nearest(true, c)) return c;
  return {};
}

}  // namespace ibis::control
