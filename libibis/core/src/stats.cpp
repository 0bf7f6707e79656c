#include "ibis/core/stats.h"

#include <boost/math/distributions/students_t.hpp>

#include <algorithm>
#include <cmath>

namespace ibis::stats {

double MeanCi::mean() const { return n_ ? sum_ / static_cast<double>(n_) : std::nan(""); }

double MeanCi::ci95() const {
  if (n_ < 2) return std::nan("");
  const double n = static_cast<double>(n_);
  const double var = std::max(0.0, (sum_sq_ - sum_ * sum_ / n) / (n - 1.0));
  const boost::math::students_t t(n - 1.0);
  return boost::math::quantile(boost::math::complement(t, 0.025)) * std::sqrt(var / n);
}

double quantile(std::vector<double>& values, double q) {
  if (values.empty()) return std::nan("");
  std::sort(values.begin(), values.end());
  const double h = (static_cast<double>(values.size()) - 1.0) * std::clamp(q, 0.0, 1.0);
  const auto lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, values.size() - 1);
  return values[lo] + (h - static_cast<double>(lo)) * (values[hi] - values[lo]);
}

}  // namespace ibis::stats
