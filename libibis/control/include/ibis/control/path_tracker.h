#pragma once
/// Path tracking for the planned baselines: regulated pure pursuit on wheel speeds.
///
///  - Progress: the closest point of the path, searched forward from the previous one in a
///    window (so a path that passes near itself does not make the tracker jump).
///  - Lookahead point: the first point beyond the closest one at distance lookahead_m from the
///    robot (the path end when it is nearer). In the body frame (x, y): curvature
///    kappa = 2 y / (x^2 + y^2) (the arc through the robot, tangent to its heading).
///  - Speed: v = min(speed_max, speed_max * R / regulated_radius_m) with R = 1 / |kappa| (slow on
///    tight turns), times remaining / goal_slowdown_distance_m near the end, floored at
///    min_speed_mps, raised by at most accel_max_mps2 * dt per step.
///  - Rotate in place (the skid steer turns on the spot) while the lookahead bearing is more than
///    rotate_enter_rad off the heading, until it is within rotate_exit_rad.
///  - Wheels: u_L,R = v -+ omega B / 2 with omega = v kappa and B = track_eff_factor * track_m
///    (the slip-corrected track the IBIS controller uses too); each wheel is capped at
///    +-speed_max_mps by scaling both together, so the curvature is kept.
///  - finished(): within goal_tolerance_m of the path end (and near the end along the path);
///    latched, the command is then zero.
/// No allocation per step except when a new path arrives (its cumulative lengths are stored).
#include <cstddef>
#include <vector>

#include "ibis/control/controller.h"
#include "ibis/control/params.h"
#include "ibis/core/geometry.h"

namespace ibis::control {

struct PathTrackerParams {
  double lookahead_m{1.5};
  double speed_max_mps{1.4};            ///< same cap as ControllerParams::semiautonomy_speed_max_mps
  double min_speed_mps{0.15};           ///< floor of the regulated forward speed (no stalling)
  double accel_max_mps2{1.0};           ///< forward-speed ramp (braking is immediate)
  double regulated_radius_m{2.0};       ///< turns tighter than this slow down proportionally
  double goal_slowdown_distance_m{3.0}; ///< as SpeedParams::goal_slowdown_distance_m
  double goal_tolerance_m{0.5};         ///< as ControllerParams::goal_reach_tolerance_m
  double rotate_enter_rad{deg2rad(60.0)};
  double rotate_exit_rad{deg2rad(15.0)};
  double rotate_gain_per_s{1.5};        ///< omega = gain * bearing while rotating in place
  double rotate_omega_max_radps{0.8};
  double track_eff_factor{1.4};         ///< as ControllerParams::track_eff_factor
};

/// The tracker parameters that mirror the IBIS controller's (speed cap, goal tolerance, goal
/// slowdown, effective track), so both baselines drive under the same limits.
[[nodiscard]] PathTrackerParams pathTrackerParamsFrom(const ControllerParams& controller);

class PathTracker {
 public:
  PathTracker(const PathTrackerParams& params, double track_m);

  /// One control step: wheel commands for the pose estimate X_WB following `path` (W frame,
  /// first point = start). A different path (other data or size) restarts the progress search.
  WheelSpeeds step(const Pose2& X_WB, const std::vector<Vec2>& path, double dt_s);
  [[nodiscard]] bool finished() const { return finished_; }
  void reset();

  // Diagnostics of the last step.
  [[nodiscard]] double crossTrackError() const { return cross_track_m_; }  ///< distance to the closest path point
  [[nodiscard]] double remaining() const { return remaining_m_; }          ///< path length left from the closest point
  [[nodiscard]] bool rotatingInPlace() const { return rotating_; }
  [[nodiscard]] const Vec2& lookaheadPoint() const { return lookahead_W_; }
  [[nodiscard]] double curvature() const { return kappa_; }
  [[nodiscard]] const PathTrackerParams& params() const { return params_; }

 private:
  void newPath(const std::vector<Vec2>& path, const Vec2& p);
  [[nodiscard]] WheelSpeeds wheels(double v_mps, double omega_radps) const;

  PathTrackerParams params_;
  double track_eff_m_;
  const Vec2* path_data_{nullptr};
  std::size_t path_size_{0};
  std::vector<double> cumulative_m_;  ///< arc length at each vertex
  std::size_t segment_{0};            ///< segment of the closest point
  double segment_t_{0.0};
  bool finished_{false};
  bool rotating_{false};
  double v_prev_mps_{0.0};
  double cross_track_m_{0.0};
  double remaining_m_{0.0};
  double kappa_{0.0};
  Vec2 lookahead_W_{0.0, 0.0};
};

}  // namespace ibis::control
