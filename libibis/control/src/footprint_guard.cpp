#include "ibis/control/footprint_guard.h"

#include <cmath>

#include "ibis/core/error.h"

namespace ibis::control {

FootprintGuard::FootprintGuard(const RobustParams& params, const BodySpec& body, double track_eff_m)
    : margin_m_(params.footprint_guard_margin_m),
      decel_mps2_(params.footprint_guard_decel_mps2),
      latency_s_(params.footprint_guard_latency_s),
      half_length_m_(body.halfLength_m()),
      half_width_m_(body.halfWidth_m()),
      half_diagonal_m_(body.halfDiagonal_m()),
      track_eff_m_(track_eff_m) {
  IBIS_CHECK(decel_mps2_ > 0.0 && track_eff_m_ > 0.0, "footprint guard: the braking and the track must be > 0");
}

double FootprintGuard::reach_m(double v_max_mps) const {
  return half_diagonal_m_ + margin_m_ + v_max_mps * (v_max_mps / decel_mps2_ + latency_s_);
}

bool FootprintGuard::touches(const std::vector<Vec2>& points_B, const WheelSpeeds& u) const {
  // Constant (v, omega) from the present pose; the grown rectangle at every 0.05 s of the
  // stopping time (v / decel + latency). A point already inside the margin (a wall the robot
  // stands beside) is checked against the body itself, so that it does not veto every motion;
  // one already inside the body (a contact) cannot be helped and is left out.
  const double v = 0.5 * (u.left_mps + u.right_mps), omega = (u.right_mps - u.left_mps) / track_eff_m_;
  const double horizon_s = std::fabs(v) / decel_mps2_ + latency_s_;
  const bool turning = std::fabs(omega) > 1e-9;
  auto inside = [](const Vec2& q, double hl, double hw) { return std::fabs(q.x()) <= hl && std::fabs(q.y()) <= hw; };
  constexpr double kStep_s = 0.05;
  for (const Vec2& p : points_B) {
    if (inside(p, half_length_m_, half_width_m_)) continue;
    const double m = inside(p, half_length_m_ + margin_m_, half_width_m_ + margin_m_) ? 0.0 : margin_m_;
    for (double t = kStep_s; t <= horizon_s + 1e-9; t += kStep_s) {
      const double th = omega * t;
      const Pose2 X_BT{turning ? v / omega * std::sin(th) : v * t, turning ? v / omega * (1.0 - std::cos(th)) : 0.0, th};
      if (inside(X_BT.inverseTransformPoint(p), half_length_m_ + m, half_width_m_ + m)) return true;
    }
  }
  return false;
}

WheelSpeeds FootprintGuard::guard(const std::vector<Vec2>& points_B, const WheelSpeeds& u) const {
  if (!touches(points_B, u)) return u;
  const double v = 0.5 * (u.left_mps + u.right_mps), w = 0.5 * (u.right_mps - u.left_mps);
  const WheelSpeeds half{0.5 * v - w, 0.5 * v + w}, spot{-w, w};
  if (!touches(points_B, half)) return half;
  if (!touches(points_B, spot)) return spot;
  return {};
}

}  // namespace ibis::control
