#pragma once
/// Per-run localisation metrics: estimate vs ground truth (RMSE, max), the first handover to
/// teleoperation, and the distance driven under teleoperation (ground truth path length).
#include <algorithm>
#include <cmath>
#include <limits>

#include "ibis/core/geometry.h"

namespace ibis::localisation {

struct LocalisationSummary {
  long samples{0};
  double loc_rmse_m{0.0};       ///< sqrt(mean |p_est - p_true|^2) over the samples
  double loc_max_error_m{0.0};
  double loc_yaw_rmse_rad{0.0};
  double handover_t_s{std::numeric_limits<double>::quiet_NaN()};  ///< first handover (NaN: none)
  double teleop_time_s{0.0};
  double teleop_distance_m{0.0};
};

class LocalisationMetrics {
 public:
  /// One sample (e.g. every control step). `teleoperation`: mode at this sample; the distance
  /// from the previous sample is counted as teleoperated when this sample is in teleoperation.
  void add(double t_s, const Pose2& X_WB_estimate, const Pose2& X_WB_truth, bool teleoperation) {
    const double ex = X_WB_estimate.x_m - X_WB_truth.x_m, ey = X_WB_estimate.y_m - X_WB_truth.y_m;
    const double e2 = ex * ex + ey * ey;
    const double eyaw = wrapAngle(X_WB_estimate.yaw_rad - X_WB_truth.yaw_rad);
    sum_e2_ += e2;
    sum_yaw2_ += eyaw * eyaw;
    max_e2_ = std::max(max_e2_, e2);
    ++n_;
    if (teleoperation && std::isnan(handover_t_s_)) handover_t_s_ = t_s;
    if (has_prev_ && teleoperation) {
      teleop_distance_m_ += std::hypot(X_WB_truth.x_m - prev_truth_.x_m, X_WB_truth.y_m - prev_truth_.y_m);
      teleop_time_s_ += t_s - prev_t_s_;
    }
    prev_truth_ = X_WB_truth;
    prev_t_s_ = t_s;
    has_prev_ = true;
  }

  [[nodiscard]] LocalisationSummary summary() const {
    LocalisationSummary s;
    s.samples = n_;
    if (n_ > 0) {
      s.loc_rmse_m = std::sqrt(sum_e2_ / static_cast<double>(n_));
      s.loc_yaw_rmse_rad = std::sqrt(sum_yaw2_ / static_cast<double>(n_));
      s.loc_max_error_m = std::sqrt(max_e2_);
    }
    s.handover_t_s = handover_t_s_;
    s.teleop_time_s = teleop_time_s_;
    s.teleop_distance_m = teleop_distance_m_;
    return s;
  }

 private:
  long n_{0};
  double sum_e2_{0.0}, sum_yaw2_{0.0}, max_e2_{0.0};
  double handover_t_s_{std::numeric_limits<double>::quiet_NaN()};
  double teleop_distance_m_{0.0}, teleop_time_s_{0.0};
  bool has_prev_{false};
  Pose2 prev_truth_;
  double prev_t_s_{0.0};
};

}  // namespace ibis::localisation
