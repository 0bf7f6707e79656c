#include "ibis/metrics/indices.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "ibis/core/error.h"

namespace ibis::metrics {
namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
}  // namespace

IndexAccumulator::IndexAccumulator(double dt_s, double failure_t_s, double goal_tolerance_m, double t_max_s)
    : dt_s_(dt_s), t0_s_(failure_t_s), tol_m_(goal_tolerance_m), tmax_s_(t_max_s), vmax_(-kInf), t_last_s_(-kInf) {
  IBIS_CHECK(dt_s > 0.0, "dt must be > 0");
}

void IndexAccumulator::add(const RunSample& s) {
  IBIS_CHECK(s.t_s >= t_last_s_, "samples must come in time order");
  t_last_s_ = s.t_s;
  if (done()) return;
  if (s.t_s > tmax_s_) {
    past_tmax_ = true;
    return;
  }
  ++n_;
  sum_e2_ += s.goal_distance_m * s.goal_distance_m;
  sum_v_ += s.speed_mps;
  const double delta = s.speed_mps - mean_v_;
  mean_v_ += delta / static_cast<double>(n_);
  m2_v_ += delta * (s.speed_mps - mean_v_);
  if (s.t_s >= t0_s_) vmax_ = std::max(vmax_, s.speed_mps);
  if (s.goal_distance_m <= tol_m_) {
    reached_ = true;
    t_reach_s_ = s.t_s;
  }
}

QualityIndices IndexAccumulator::finish() const {
  QualityIndices q;
  q.n_samples = n_;
  q.reached = reached_;
  q.E_m2s = sum_e2_ * dt_s_;
  q.vmean_mps = n_ > 0 ? mean_v_ : kNaN;
  q.S_mps = n_ > 1 ? std::sqrt(std::max(0.0, m2_v_) / static_cast<double>(n_ - 1)) : kNaN;
  q.s_m = reached_ ? sum_v_ * dt_s_ : kInf;
  q.T_s = reached_ ? t_reach_s_ : kInf;
  q.vmax_mps = std::isfinite(vmax_) ? vmax_ : kNaN;
  return q;
}

QualityIndices computeIndices(const std::vector<RunSample>& samples, double dt_s, double failure_t_s,
                              double goal_tolerance_m, double t_max_s) {
  IndexAccumulator acc(dt_s, failure_t_s, goal_tolerance_m, t_max_s);
  for (const RunSample& s : samples) {
    if (acc.done()) break;
    acc.add(s);
  }
  return acc.finish();
}

}  // namespace ibis::metrics
