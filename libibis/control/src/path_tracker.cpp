#include "ibis/control/path_tracker.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "ibis/core/error.h"

namespace ibis::control {
namespace {

/// Closest point parameter t in [0, 1] of segment a-b to p.
double closestT(const Vec2& a, const Vec2& b, const Vec2& p) {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  return len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
}

}  // namespace

PathTrackerParams pathTrackerParamsFrom(const ControllerParams& c) {
  PathTrackerParams p;
  p.speed_max_mps = c.semiautonomy_speed_max_mps;
  p.goal_tolerance_m = c.goal_reach_tolerance_m;
  p.goal_slowdown_distance_m = c.speed.goal_slowdown_distance_m;
  p.track_eff_factor = c.track_eff_factor;
  return p;
}

PathTracker::PathTracker(const PathTrackerParams& params, double track_m)
    : params_(params), track_eff_m_(params.track_eff_factor * track_m) {
  IBIS_CHECK(track_m > 0.0, "track must be positive");
  IBIS_CHECK(params.lookahead_m > 0.0 && params.speed_max_mps > 0.0 && params.regulated_radius_m > 0.0 &&
                 params.goal_slowdown_distance_m > 0.0 && params.rotate_exit_rad <= params.rotate_enter_rad,
             "inconsistent path tracker parameters");
}

void PathTracker::reset() {
  path_data_ = nullptr;
  path_size_ = 0;
  segment_ = 0;
  segment_t_ = 0.0;
  finished_ = false;
  rotating_ = false;
  v_prev_mps_ = 0.0;
}

void PathTracker::newPath(const std::vector<Vec2>& path, const Vec2& p) {
  path_data_ = path.data();
  path_size_ = path.size();
  finished_ = false;
  cumulative_m_.assign(path.size(), 0.0);
  for (std::size_t i = 1; i < path.size(); ++i) cumulative_m_[i] = cumulative_m_[i - 1] + (path[i] - path[i - 1]).norm();
  // A new path: the globally closest segment (ties: the earliest).
  double best = std::numeric_limits<double>::infinity();
  segment_ = 0;
  segment_t_ = 0.0;
  for (std::size_t k = 0; k + 1 < path.size(); ++k) {
    const double t = closestT(path[k], path[k + 1], p);
    const double d = (path[k] + t * (path[k + 1] - path[k]) - p).norm();
    if (d < best - 1e-12) best = d, segment_ = k, segment_t_ = t;
  }
}

WheelSpeeds PathTracker::wheels(double v, double omega) const {
  WheelSpeeds u{v - 0.5 * omega * track_eff_m_, v + 0.5 * omega * track_eff_m_};
  const double m = std::max(std::abs(u.left_mps), std::abs(u.right_mps));
  if (m > params_.speed_max_mps) {
    const double s = params_.speed_max_mps / m;
    u.left_mps *= s;
    u.right_mps *= s;
  }
  return u;
}

WheelSpeeds PathTracker::step(const Pose2& X_WB, const std::vector<Vec2>& path, double dt_s) {
  const Vec2 p = X_WB.position();
  if (path.empty()) {
    finished_ = true;
    v_prev_mps_ = 0.0;
    return {};
  }
  if (path.data() != path_data_ || path.size() != path_size_) newPath(path, p);
  if (finished_) return {};
  const double Ld = params_.lookahead_m;

  // Progress: the closest point within a window ahead of the previous one (never backwards).
  if (path.size() >= 2) {
    const double window = cumulative_m_[segment_] + 2.0 * Ld + cross_track_m_ + 1.0;
    double best = std::numeric_limits<double>::infinity();
    std::size_t best_k = segment_;
    double best_t = segment_t_;
    for (std::size_t k = segment_; k + 1 < path.size() && cumulative_m_[k] <= window; ++k) {
      double t = closestT(path[k], path[k + 1], p);
      if (k == segment_) t = std::max(t, segment_t_);
      const double d = (path[k] + t * (path[k + 1] - path[k]) - p).norm();
      if (d < best - 1e-12) best = d, best_k = k, best_t = t;
    }
    segment_ = best_k;
    segment_t_ = best_t;
    cross_track_m_ = best;
    const double seg_len = cumulative_m_[segment_ + 1] - cumulative_m_[segment_];
    remaining_m_ = cumulative_m_.back() - cumulative_m_[segment_] - segment_t_ * seg_len;
  } else {
    cross_track_m_ = (path[0] - p).norm();
    remaining_m_ = cross_track_m_;  // a lone goal point: drive straight to it
  }

  const double goal_distance = (path.back() - p).norm();
  if (goal_distance <= params_.goal_tolerance_m && remaining_m_ <= params_.goal_tolerance_m + Ld) {
    finished_ = true;
    v_prev_mps_ = 0.0;
    return {};
  }

  // Lookahead: the first crossing of the circle |q - p| = Ld beyond the closest point.
  lookahead_W_ = path.back();
  for (std::size_t k = segment_; k + 1 < path.size(); ++k) {
    const Vec2 a = path[k], d = path[k + 1] - a;
    const double A = d.squaredNorm();
    if (A <= 0.0) continue;
    const Vec2 f = a - p;
    const double B = 2.0 * f.dot(d), C = f.squaredNorm() - Ld * Ld;
    const double disc = B * B - 4.0 * A * C;
    if (disc < 0.0) continue;
    const double t = (-B + std::sqrt(disc)) / (2.0 * A);  // the exit crossing (farther along)
    const double t_min = k == segment_ ? segment_t_ : 0.0;
    if (t >= t_min && t <= 1.0) {
      lookahead_W_ = a + t * d;
      break;
    }
  }

  const Vec2 q = X_WB.inverseTransformPoint(lookahead_W_);
  const double dist2 = q.squaredNorm();
  const double bearing = dist2 > 1e-12 ? std::atan2(q.y(), q.x()) : 0.0;
  if (rotating_ ? std::abs(bearing) > params_.rotate_exit_rad : std::abs(bearing) > params_.rotate_enter_rad) {
    rotating_ = true;
    v_prev_mps_ = 0.0;
    kappa_ = 0.0;
    const double omega =
        std::copysign(std::min(params_.rotate_omega_max_radps, params_.rotate_gain_per_s * std::abs(bearing)), bearing);
    return wheels(0.0, omega);
  }
  rotating_ = false;

  kappa_ = dist2 > 1e-12 ? 2.0 * q.y() / dist2 : 0.0;
  double v = params_.speed_max_mps;
  if (std::abs(kappa_) * params_.regulated_radius_m > 1.0) v /= std::abs(kappa_) * params_.regulated_radius_m;
  v *= std::min(1.0, remaining_m_ / params_.goal_slowdown_distance_m);
  v = std::max(v, params_.min_speed_mps);
  v = std::min(v, v_prev_mps_ + params_.accel_max_mps2 * std::max(dt_s, 0.0));
  const WheelSpeeds u = wheels(v, v * kappa_);
  v_prev_mps_ = 0.5 * (u.left_mps + u.right_mps);  // after the cap
  return u;
}

}  // namespace ibis::control
