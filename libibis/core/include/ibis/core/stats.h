#pragma once
/// Summary statistics used by every aggregate table (sweeps, suites, calibration reports).
#include <cstddef>
#include <vector>

namespace ibis::stats {

/// Running mean and the half width of its 95 % confidence interval (Student t, n - 1 degrees of freedom).
class MeanCi {
 public:
  void add(double v) {
    ++n_;
    sum_ += v;
    sum_sq_ += v * v;
  }
  [[nodiscard]] long n() const { return n_; }
  [[nodiscard]] double mean() const;  ///< NaN when empty
  [[nodiscard]] double ci95() const;  ///< NaN for fewer than two values

 private:
  long n_{0};
  double sum_{0.0}, sum_sq_{0.0};
};

/// The q-quantile (0 <= q <= 1) of `values` by linear interpolation between order statistics
/// (Hyndman & Fan type 7, the default of R and NumPy). NaN when empty. Sorts `values`.
[[nodiscard]] double quantile(std::vector<double>& values, double q);

}  // namespace ibis::stats
