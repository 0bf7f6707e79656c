#pragma once
/// The footprint guard (robust.footprint_guard; docs/worlds.md#the-robust-controller): the last
/// check of a command before it goes to the wheels. The body, grown by a margin, is swept along
/// the commanded arc for the time the robot needs to stop; a command that would bring it onto a
/// perceived obstacle point is replaced by the nearest safe command with a share of its forward
/// speed and of its turn, else by creeping straight ahead, else by a stop. Geometry only: the
/// points are whatever the controller perceives.
#include <vector>

#include "ibis/control/params.h"
#include "ibis/core/geometry.h"
#include "ibis/core/sensor_specs.h"
#include "ibis/core/wheel_speeds.h"

namespace ibis::control {

class FootprintGuard {
 public:
  /// track_eff_m: the effective (slip-corrected) track that turns wheel speeds into a turn rate.
  FootprintGuard(const RobustParams& params, const BodySpec& body, double track_eff_m);

  /// The grown body meets one of points_B (body frame) within the stopping time of u.
  [[nodiscard]] bool touches(const std::vector<Vec2>& points_B, const WheelSpeeds& u) const;
  /// u when it is safe, else the nearest safe forward (or standing) command with 75/50/25/0 % of
  /// its forward speed and of its turn, else creeping straight ahead
  /// (RobustParams::footprint_guard_creep_mps), else the nearest safe backward share, else a stop.
  [[nodiscard]] WheelSpeeds guard(const std::vector<Vec2>& points_B, const WheelSpeeds& u) const;
  /// How far from the body centre a point can matter at forward speed v_max_mps.
  [[nodiscard]] double reach_m(double v_max_mps) const;

 private:
  double margin_m_, decel_mps2_, latency_s_;
  double half_length_m_, half_width_m_, half_diagonal_m_, track_eff_m_, creep_mps_;
};

}  // namespace ibis::control
