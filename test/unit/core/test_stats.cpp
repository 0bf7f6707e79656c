#include "ibis/core/stats.h"

#include <gtest/gtest.h>

#include <cmath>

namespace ibis::stats {
namespace {

TEST(Stats, MeanAndStudentTInterval) {
  MeanCi m;
  EXPECT_TRUE(std::isnan(m.mean()));
  for (double v : {1.0, 2.0, 3.0, 4.0}) m.add(v);
  EXPECT_EQ(m.n(), 4);
  EXPECT_DOUBLE_EQ(m.mean(), 2.5);
  // s = sqrt(5/3), t(0.975, 3) = 3.182446305; half width = t s / sqrt(4)
  EXPECT_NEAR(m.ci95(), 3.182446305 * std::sqrt(5.0 / 3.0) / 2.0, 1e-8);
  MeanCi one;
  one.add(7.0);
  EXPECT_TRUE(std::isnan(one.ci95()));
}

TEST(Stats, QuantilesInterpolateLikeNumPy) {
  std::vector<double> v{4.0, 1.0, 3.0, 2.0};  // unsorted on purpose
  EXPECT_DOUBLE_EQ(quantile(v, 0.5), 2.5);
  EXPECT_DOUBLE_EQ(quantile(v, 0.25), 1.75);  // numpy.quantile([1,2,3,4], 0.25)
  EXPECT_DOUBLE_EQ(quantile(v, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(quantile(v, 1.0), 4.0);
  std::vector<double> none;
  EXPECT_TRUE(std::isnan(quantile(none, 0.5)));
}

}  // namespace
}  // namespace ibis::stats
