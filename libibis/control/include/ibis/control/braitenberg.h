#pragma once
/// Sub-behaviour 4: Braitenberg-style map from the rangefinders to the wheels (docs/study.md#45-sub-behaviour-4-braitenberg-map-of-the-rangefinders,
/// §10.4), type 3b "explorer" (crossed inhibition). Each rangefinder reading is first read
/// against the robot's build (RangefinderGeometry::classify): convex obstacle, hole, overhang or
/// nothing. A hazard gets a proximity p in [0, 1]:
///   convex / overhang: p = clip((far - d) / (far - near), 0, 1), d = horizontal distance;
///   hole: p = hole_proximity (a hole is only ever seen at the ground range).
/// Each sensor k has a forward weight s_k and crossed weights w_Lk, w_Rk:
///   u_L4 = sigma V f_4 - v_turn min(1, sum_k w_Lk p_k)
///   u_R4 = sigma V f_4 - v_turn min(1, sum_k w_Rk p_k),   f_4 = max(0, 1 - sum_k s_k p_k).
/// Default weights from the mount yaw theta (positive left):
///   s = slow_gain max(0, cos theta),
///   w_L = turn_gain max(0, -sin theta) max(cos theta, side_weight)  (right-side sensors slow the LEFT wheels)
///   w_R = turn_gain max(0, +sin theta) max(cos theta, side_weight),
/// plus centre_bias on w_L for centre sensors (|sin theta| < 0.1) so a dead-ahead obstacle turns
/// the robot left instead of stalling. So a front-right hazard slows the left wheels and the robot
/// turns LEFT, away from it; a centre hazard slows both; rear sensors do nothing going forward.
/// A failed rangefinder (health flag) contributes nothing.
#include <vector>

#include "ibis/control/controller.h"
#include "ibis/control/params.h"
#include "ibis/control/sensor_geometry.h"

namespace ibis::control {

struct BraitenbergResult {
  WheelSpeeds u;
  double speed_factor{1.0};   ///< f_4
  double max_proximity{0.0};
  int hazards{0};
};

class Braitenberg {
 public:
  /// ConfigError when a weight override names a rangefinder the robot does not have.
  Braitenberg(const BraitenbergParams& params, const std::vector<RangefinderSpec>& rangefinders);

  /// readings: one per rangefinder (or empty: nothing seen); failed: one per rangefinder or empty.
  /// v_share_mps = sigma V.
  const BraitenbergResult& update(const std::vector<RangeReading>& readings, const std::vector<bool>& failed,
                                  double v_share_mps);
  /// The two halves of update(): classify the readings (hazards, proximities), then form the
  /// wheel speeds for the forward speed sigma V (the controller needs the hazards to find V).
  void classify(const std::vector<RangeReading>& readings, const std::vector<bool>& failed);
  const BraitenbergResult& wheels(double v_share_mps);
  /// The same map over the hazards of the last classify() without the convex ones farther than
  /// max_horizontal_m (holes and overhangs always count); result() is not changed.
  [[nodiscard]] WheelSpeeds wheelsWithin(double v_share_mps, double max_horizontal_m) const;

  [[nodiscard]] const BraitenbergResult& result() const { return result_; }
  [[nodiscard]] int sensors() const { return static_cast<int>(geometry_.size()); }
  [[nodiscard]] const RangefinderGeometry& geometry(int k) const { return geometry_[static_cast<std::size_t>(k)]; }
  /// Hazard and proximity of sensor k in the last update.
  [[nodiscard]] const RangeHazard& hazard(int k) const { return hazards_[static_cast<std::size_t>(k)]; }
  [[nodiscard]] double proximity(int k) const { return proximity_[static_cast<std::size_t>(k)]; }
  [[nodiscard]] double slowWeight(int k) const { return slow_[static_cast<std::size_t>(k)]; }
  [[nodiscard]] double leftWeight(int k) const { return left_[static_cast<std::size_t>(k)]; }
  [[nodiscard]] double rightWeight(int k) const { return right_[static_cast<std::size_t>(k)]; }

 private:
  /// u_L = sigma V max(0, 1 - slow) - turn_speed min(1, left); u_R likewise with right.
  [[nodiscard]] WheelSpeeds law(double v_share_mps, double slow, double left, double right) const;

  BraitenbergParams params_;
  RangeClassifyParams classify_;
  std::vector<RangefinderGeometry> geometry_;
  std::vector<double> slow_, left_, right_, proximity_;
  std::vector<RangeHazard> hazards_;
  double sum_slow_{0.0}, sum_left_{0.0}, sum_right_{0.0};
  BraitenbergResult result_;
};

}  // namespace ibis::control
