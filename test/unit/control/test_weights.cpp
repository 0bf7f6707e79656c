#include <gtest/gtest.h>

#include "ibis/control/weights.h"

using namespace ibis::control;

namespace {
SensorHealth health(bool scanner_failed, std::initializer_list<int> failed_rf) {
  SensorHealth h;
  h.scanner_failed = scanner_failed;
  h.rangefinder_failed.assign(7, false);
  for (int k : failed_rf) h.rangefinder_failed[static_cast<std::size_t>(k)] = true;
  return h;
}
}  // namespace

// Values of docs/study.md#46-weights-and-the-credibility-coefficient-αn, table row A: 1 - (0.13 n)^0.88.
TEST(Credibility, PowerLawMatchesPaperTable) {
  AlphaLaw a;  // default: power
  EXPECT_DOUBLE_EQ(credibility(0, a), 1.0);
  EXPECT_NEAR(credibility(1, a), 0.834, 5e-4);
  EXPECT_NEAR(credibility(2, a), 0.694, 5e-4);
  EXPECT_NEAR(credibility(3, a), 0.563, 5e-4);
  EXPECT_NEAR(credibility(4, a), 0.438, 5e-4);
  EXPECT_NEAR(credibility(5, a), 0.316, 5e-4);
  EXPECT_NEAR(credibility(6, a), 0.196, 5e-4);
  EXPECT_NEAR(credibility(7, a), 0.080, 5e-4);
  EXPECT_DOUBLE_EQ(credibility(8, a), 0.0);  // -0.035 clipped
}

TEST(Credibility, AlternativeLaws) {
  AlphaLaw c;
  c.kind = AlphaLaw::Kind::Linear;  // row C
  EXPECT_NEAR(credibility(1, c), 0.852, 5e-4);
  EXPECT_NEAR(credibility(6, c), 0.114, 5e-4);
  EXPECT_DOUBLE_EQ(credibility(7, c), 0.0);  // -0.034 clipped
  AlphaLaw b;
  b.kind = AlphaLaw::Kind::PowerN;  // row B
  EXPECT_NEAR(credibility(1, b), 0.870, 5e-4);
  EXPECT_NEAR(credibility(7, b), 0.280, 5e-4);
  AlphaLaw t;
  t.kind = AlphaLaw::Kind::Table;
  t.table = {1.0, 0.9, 0.7, 0.5, 0.3, 0.2, 0.1, 0.05};
  EXPECT_DOUBLE_EQ(credibility(2, t), 0.7);
  EXPECT_DOUBLE_EQ(credibility(7, t), 0.05);
  EXPECT_DOUBLE_EQ(credibility(8, t), 0.0);
  EXPECT_THROW((void)credibility(-1, t), std::logic_error);
}

TEST(Weights, NominalScannerFailedAndFrFailed) {
  const ControllerParams p;
  const auto w0 = weights(health(false, {}), p);
  EXPECT_DOUBLE_EQ(w0[0], 1.0);
  EXPECT_DOUBLE_EQ(w0[1], 1.0);
  EXPECT_DOUBLE_EQ(w0[2], 0.6);
  EXPECT_DOUBLE_EQ(w0[3], 0.4);

  const auto ws = weights(health(true, {}), p);
  EXPECT_DOUBLE_EQ(ws[2], 0.0);
  EXPECT_DOUBLE_EQ(ws[3], 0.4);
  EXPECT_DOUBLE_EQ(ws[0], 1.0);

  const auto wfr = weights(health(false, {2}), p);  // FR
  EXPECT_DOUBLE_EQ(wfr[2], 0.6);
  EXPECT_NEAR(wfr[3], 0.4 * 0.834, 2e-4);  // docs/study.md#46-weights-and-the-credibility-coefficient-αn: 0.334
  EXPECT_LT(wfr[2] + wfr[3], 1.0);         // Eq. (3): not renormalised

  const auto w2 = weights(health(true, {0, 6}), p);
  EXPECT_NEAR(w2[3], 0.4 * 0.694, 2e-4);
  EXPECT_DOUBLE_EQ(w2[2], 0.0);
}

TEST(Weights, FollowBehavioursUseTheirOwnSet) {
  ControllerParams p;
  p.follow.weights = {1.0, 0.5, 0.3, 0.2};
  const auto w = weights(health(true, {1}), p, Behaviour::FollowObstacleLeft);
  EXPECT_DOUBLE_EQ(w[1], 0.5);
  EXPECT_DOUBLE_EQ(w[2], 0.0);  // scanner failure rule applies to every set
  EXPECT_NEAR(w[3], 0.2 * 0.834, 1e-4);
  const auto g = weights(health(false, {}), p, Behaviour::GoToGoalAvoid);
  EXPECT_DOUBLE_EQ(g[1], 1.0);
}

TEST(SensorHealthTest, CountsFailedRangefinders) {
  EXPECT_EQ(health(false, {}).failedRangefinders(), 0);
  EXPECT_EQ(health(false, {1, 3, 5}).failedRangefinders(), 3);
  EXPECT_EQ(SensorHealth{}.failedRangefinders(), 0);
}
