#pragma once
/// The study's quality indices (docs/indices.md, Eqs. 5-7), computed exactly as its reference:
///   n  = samples up to and including the first with e <= goal_tolerance (and t <= Tmax), or all
///        samples with t <= Tmax when the goal is not reached;
///   E  = sum_{i<=n} e_i^2 dt            [m^2 s]
///   S  = sqrt(sum (v_i - vbar)^2 / (n - 1))   (sample std, NaN for n < 2)
///   s  = sum v_i dt,  T = t_n            (both +inf when the goal is not reached)
///   vmax = max v_i over samples with t_i >= t0 (t0 = failure time, 0 if none) within the n
///        (NaN when there is none), vbar = mean v_i over the n samples.
#include <cstddef>
#include <vector>

namespace ibis::metrics {

struct RunSample {
  double t_s{0.0};
  double goal_distance_m{0.0};
  double speed_mps{0.0};
};

struct QualityIndices {
  double E_m2s{0.0};
  double S_mps{0.0};
  double s_m{0.0};
  double T_s{0.0};
  double vmax_mps{0.0};
  double vmean_mps{0.0};
  bool reached{false};
  std::size_t n_samples{0};  ///< n
};

/// Streaming form: add samples in time order; samples after the goal is reached or after Tmax
/// are ignored. Constant memory.
class IndexAccumulator {
 public:
  IndexAccumulator(double dt_s, double failure_t_s = 0.0, double goal_tolerance_m = 0.5, double t_max_s = 100.0);
  void add(const RunSample& s);
  /// True once the goal was reached or Tmax passed (further samples are ignored).
  [[nodiscard]] bool done() const { return reached_ || past_tmax_; }
  [[nodiscard]] QualityIndices finish() const;

 private:
  double dt_s_, t0_s_, tol_m_, tmax_s_;
  std::size_t n_{0};
  double sum_e2_{0.0}, sum_v_{0.0};
  double mean_v_{0.0}, m2_v_{0.0};  // Welford
  double vmax_;
  double t_last_s_;
  double t_reach_s_{0.0};
  bool reached_{false}, past_tmax_{false};
};

[[nodiscard]] QualityIndices computeIndices(const std::vector<RunSample>& samples, double dt_s,
                                            double failure_t_s /*0 if none*/, double goal_tolerance_m = 0.5,
                                            double t_max_s = 100.0);

}  // namespace ibis::metrics
