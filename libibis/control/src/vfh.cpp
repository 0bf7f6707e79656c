#include "ibis/control/vfh.h"

#include <algorithm>
#include <cmath>

namespace ibis::control {

Vfh::Vfh(const VfhParams& params, const ScannerSpec& scanner)
    : params_(params), geometry_(scanner), r_rs_m_(params.robot_radius_m + params.safety_distance_m) {
  const int k = static_cast<int>(std::lround(2.0 * params_.span_rad / params_.sector_width_rad));
  IBIS_CHECK(k >= 1, "VFH needs at least one sector");
  primary_.assign(static_cast<std::size_t>(k), 0.0);
  binary_.assign(static_cast<std::size_t>(k), 0);
  valleys_.reserve(static_cast<std::size_t>(k));
  points_.reserve(static_cast<std::size_t>(scanner.beams));
}

void Vfh::reset() {
  std::fill(binary_.begin(), binary_.end(), 0);
  std::fill(primary_.begin(), primary_.end(), 0.0);
  has_prev_ = false;
  result_ = VfhResult{};
}

double Vfh::sectorCentre(int k) const { return -params_.span_rad + (k + 0.5) * params_.sector_width_rad; }

int Vfh::sectorOf(double a) const {
  const int k = static_cast<int>(std::floor((a + params_.span_rad) / params_.sector_width_rad));
  return std::clamp(k, 0, sectors() - 1);
}

bool Vfh::isFree(double a) const {
  if (std::fabs(a) > params_.span_rad) return false;
  return binary_[static_cast<std::size_t>(sectorOf(a))] == 0;
}

const VfhResult& Vfh::update(const ScanReading& scan, double target_rad, double yaw_rad) {
  points_.clear();
  if (!scan.range_m.empty()) {
    IBIS_CHECK(static_cast<int>(scan.range_m.size()) == geometry_.beams() && scan.valid.size() == scan.range_m.size(),
               "scan size does not match the scanner spec");
    for (int i = 0; i < geometry_.beams(); ++i) {
      const auto ui = static_cast<std::size_t>(i);
      if (geometry_.isObstacle(i, scan.range_m[ui], scan.valid[ui] != 0, params_.ground_tolerance_m))
        points_.push_back(geometry_.ray(i).pointB(scan.range_m[ui]));
    }
  }
  return updatePoints(points_.data(), points_.size(), target_rad, yaw_rad);
}

const VfhResult& Vfh::updatePoints(const Vec2* pts, std::size_t n, double target_rad, double yaw_rad) {
  const double alpha = params_.sector_width_rad, span = params_.span_rad;
  const int K = sectors();
  std::fill(primary_.begin(), primary_.end(), 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    const double d = pts[i].norm();
    if (!(d < params_.d_max_m) || d <= 0.0) continue;
    const double m = params_.a - params_.b * d * d;
    if (m <= 0.0) continue;
    const double beta = std::atan2(pts[i].y(), pts[i].x());
    const double gamma = std::asin(std::min(1.0, r_rs_m_ / d));
    const int lo = std::max(0, static_cast<int>(std::ceil((beta - gamma + span) / alpha - 0.5)));
    const int hi = std::min(K - 1, static_cast<int>(std::floor((beta + gamma + span) / alpha - 0.5)));
    for (int k = lo; k <= hi; ++k) primary_[static_cast<std::size_t>(k)] += m;
  }
  for (int k = 0; k < K; ++k) {
    const auto uk = static_cast<std::size_t>(k);
    if (primary_[uk] > params_.threshold_high) binary_[uk] = 1;
    else if (primary_[uk] < params_.threshold_low) binary_[uk] = 0;
    // in between: keep the previous state (hysteresis)
  }
  choose(target_rad, yaw_rad);
  return result_;
}

void Vfh::choose(double target_rad, double yaw_rad) {
  const double alpha = params_.sector_width_rad, span = params_.span_rad, smax = params_.wide_valley_rad;
  const int K = sectors();
  VfhResult r;
  r.target_rad = std::clamp(wrapAngle(target_rad), -span, span);
  for (int k = 0; k < K; ++k)
    if (std::fabs(sectorCentre(k)) <= alpha) r.density_ahead = std::max(r.density_ahead, primary_[static_cast<std::size_t>(k)]);

  valleys_.clear();
  for (int k = 0; k < K;) {
    if (binary_[static_cast<std::size_t>(k)] != 0) {
      ++k;
      continue;
    }
    int e = k;
    while (e + 1 < K && binary_[static_cast<std::size_t>(e + 1)] == 0) ++e;
    valleys_.emplace_back(k, e);
    k = e + 1;
  }
  r.valleys = static_cast<int>(valleys_.size());

  if (valleys_.empty()) {
    // Everything blocked: stop the VFH speed and turn in place toward the freer side.
    double left = 0.0, right = 0.0;
    for (int k = 0; k < K; ++k) (sectorCentre(k) > 0.0 ? left : right) += primary_[static_cast<std::size_t>(k)];
    // A target well off the heading (a follow behaviour's turn, a goal behind) names the side;
    // otherwise the freer side.
    const double side = std::fabs(r.target_rad) > params_.sector_width_rad
                            ? (r.target_rad > 0.0 ? 1.0 : -1.0)
                            : (left < right ? 1.0 : (right < left ? -1.0 : (r.target_rad >= 0.0 ? 1.0 : -1.0)));
    r.blocked = true;
    r.direction_rad = side * span;
    r.speed_factor = 0.0;
    r.omega_radps = side * params_.omega_max_radps;
    has_prev_ = false;
    result_ = r;
    return;
  }

  const double prev = has_prev_ ? wrapAngle(prev_dir_W_rad_ - yaw_rad) : r.target_rad;
  double best_cost = 0.0;
  bool have = false;
  auto consider = [&](double c, bool narrow) {
    const double g = params_.mu1 * std::fabs(wrapAngle(c - r.target_rad)) + params_.mu2 * std::fabs(c) +
                     params_.mu3 * std::fabs(wrapAngle(c - prev));
    if (!have || g < best_cost) {
      have = true;
      best_cost = g;
      r.direction_rad = c;
      r.narrow = narrow;
    }
  };
  for (const auto& [kr, kl] : valleys_) {
    const double right_edge = -span + kr * alpha, left_edge = -span + (kl + 1) * alpha;
    if (left_edge - right_edge <= smax + 1e-12) {
      consider(0.5 * (right_edge + left_edge), true);
    } else {
      // The span limits are not obstacle borders: no s_max/2 offset there.
      const double cr = kr == 0 ? right_edge : right_edge + 0.5 * smax;
      const double cl = kl == K - 1 ? left_edge : left_edge - 0.5 * smax;
      consider(cr, false);
      consider(cl, false);
      if (r.target_rad >= cr && r.target_rad <= cl) consider(r.target_rad, false);
    }
  }
  const double hm = params_.density_stop;
  r.speed_factor = (1.0 - std::min(r.density_ahead, hm) / hm) * (r.narrow ? params_.narrow_speed_factor : 1.0);
  r.omega_radps = std::clamp(params_.heading_gain_per_s * wrapAngle(r.direction_rad - r.target_rad),
                             -params_.omega_max_radps, params_.omega_max_radps);
  has_prev_ = true;
  prev_dir_W_rad_ = wrapAngle(yaw_rad + r.direction_rad);
  result_ = r;
}

WheelSpeeds vfhWheels(const VfhResult& r, double v_share_mps, double track_eff_m) {
  const double v = v_share_mps * r.speed_factor, half = 0.5 * r.omega_radps * track_eff_m;
  return {v - half, v + half};
}

}  // namespace ibis::control
