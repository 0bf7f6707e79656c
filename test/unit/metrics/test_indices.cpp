#include <gtest/gtest.h>

#include <cmath>

#include "ibis/metrics/indices.h"

using namespace ibis::metrics;

namespace {
// t = 0..4 s (dt 1 s), e = 4, 3, 2, 1, 0.4 (reached at the last), v = 1, 2, 3, 2, 1
std::vector<RunSample> fiveSamples() {
  return {{0, 4.0, 1.0}, {1, 3.0, 2.0}, {2, 2.0, 3.0}, {3, 1.0, 2.0}, {4, 0.4, 1.0}};
}
}  // namespace

TEST(Indices, HandComputedReachedRun) {
  const QualityIndices q = computeIndices(fiveSamples(), 1.0, 0.0);
  EXPECT_TRUE(q.reached);
  EXPECT_EQ(q.n_samples, 5u);
  EXPECT_NEAR(q.E_m2s, 16 + 9 + 4 + 1 + 0.16, 1e-12);
  EXPECT_NEAR(q.vmean_mps, 1.8, 1e-12);
  // deviations -0.8, 0.2, 1.2, 0.2, -0.8: squares sum 2.8, / (n - 1) = 0.7
  EXPECT_NEAR(q.S_mps, std::sqrt(0.7), 1e-12);
  EXPECT_NEAR(q.s_m, 9.0, 1e-12);
  EXPECT_DOUBLE_EQ(q.T_s, 4.0);
  EXPECT_DOUBLE_EQ(q.vmax_mps, 3.0);
}

TEST(Indices, DtScalesEAndS) {
  std::vector<RunSample> s = fiveSamples();
  for (auto& x : s) x.t_s *= 0.5;
  const QualityIndices q = computeIndices(s, 0.5, 0.0);
  EXPECT_NEAR(q.E_m2s, 0.5 * 30.16, 1e-12);
  EXPECT_NEAR(q.s_m, 4.5, 1e-12);
  EXPECT_DOUBLE_EQ(q.T_s, 2.0);
  EXPECT_NEAR(q.S_mps, std::sqrt(0.7), 1e-12);  // independent of dt
}

TEST(Indices, VmaxWindowExcludesPreFailureMaxima) {
  const QualityIndices q = computeIndices(fiveSamples(), 1.0, 2.5);  // failure at 2.5 s
  EXPECT_DOUBLE_EQ(q.vmax_mps, 2.0);  // the 3 m/s at t = 2 s is before the failure
  EXPECT_NEAR(q.vmean_mps, 1.8, 1e-12);  // the mean still covers [0, T]
}

TEST(Indices, SamplesAfterReachingAreIgnored) {
  std::vector<RunSample> s = fiveSamples();
  s.push_back({5, 0.2, 10.0});
  s.push_back({6, 3.0, 10.0});
  const QualityIndices q = computeIndices(s, 1.0, 0.0);
  EXPECT_EQ(q.n_samples, 5u);
  EXPECT_DOUBLE_EQ(q.T_s, 4.0);
  EXPECT_DOUBLE_EQ(q.vmax_mps, 3.0);
}

TEST(Indices, NotReachedGivesInfiniteSAndT) {
  const std::vector<RunSample> s = {{0, 4.0, 1.0}, {1, 3.0, 2.0}, {2, 2.0, 1.0}, {3, 1.0, 2.0}, {4, 0.9, 5.0}};
  const QualityIndices q = computeIndices(s, 1.0, 0.0, 0.5, 3.0);  // Tmax = 3 s: 4 samples
  EXPECT_FALSE(q.reached);
  EXPECT_EQ(q.n_samples, 4u);
  EXPECT_TRUE(std::isinf(q.s_m));
  EXPECT_TRUE(std::isinf(q.T_s));
  EXPECT_NEAR(q.E_m2s, 30.0, 1e-12);
  EXPECT_NEAR(q.vmean_mps, 1.5, 1e-12);
  EXPECT_NEAR(q.S_mps, std::sqrt(1.0 / 3.0), 1e-12);  // squares 0.25 * 4 = 1, / (n - 1) = 3
  EXPECT_DOUBLE_EQ(q.vmax_mps, 2.0);  // the 5 m/s after Tmax does not count
  // a goal reached only after Tmax is not reached
  std::vector<RunSample> late = s;
  late.push_back({5, 0.3, 1.0});
  EXPECT_FALSE(computeIndices(late, 1.0, 0.0, 0.5, 3.0).reached);
}

TEST(Indices, SampleStdUsesNMinusOne) {
  const QualityIndices q = computeIndices({{0, 2.0, 0.0}, {1, 0.1, 2.0}}, 1.0, 0.0);
  EXPECT_NEAR(q.S_mps, std::sqrt(2.0), 1e-12);  // population std would be 1
  EXPECT_TRUE(std::isnan(computeIndices({{0, 0.1, 1.0}}, 1.0, 0.0).S_mps));  // n = 1: undefined
}

TEST(Indices, StreamingAccumulatorMatchesTheVector) {
  const std::vector<RunSample> s = fiveSamples();
  IndexAccumulator acc(1.0, 0.0);
  for (const RunSample& x : s) acc.add(x);
  EXPECT_TRUE(acc.done());
  const QualityIndices a = acc.finish(), b = computeIndices(s, 1.0, 0.0);
  EXPECT_DOUBLE_EQ(a.E_m2s, b.E_m2s);
  EXPECT_DOUBLE_EQ(a.S_mps, b.S_mps);
  EXPECT_DOUBLE_EQ(a.s_m, b.s_m);
  EXPECT_DOUBLE_EQ(a.T_s, b.T_s);
  acc.add({5, 0.1, 100.0});  // ignored once done
  EXPECT_DOUBLE_EQ(acc.finish().vmax_mps, 3.0);
  EXPECT_DOUBLE_EQ(acc.finish().T_s, 4.0);
  EXPECT_THROW(acc.add({1, 1.0, 1.0}), std::logic_error);  // out of time order
}
