// ibis compare: every controller drives the same run through the same robot interface.
#include <gtest/gtest.h>

#include "ibis/experiment/compare.h"

namespace ibis::experiment {
namespace {

TEST(Compare, PathTrackerOnTheOptimumDrivesCloseToTheOptimalLength) {
  ExperimentSpec spec = loadExperiment(std::string(IBIS_SOURCE_DIR) + "/experiments/paper/sim1.yaml");
  CompareOptions o;
  o.controllers = {"ibis", "path_tracker(optimum)"};
  const auto cmp = compareControllers(spec, o);
  ASSERT_EQ(cmp.size(), 1u);
  ASSERT_EQ(cmp[0].rows.size(), 2u);
  // The straight line is 25.5 m and blocked: the optimum to the 0.5 m goal circle is longer than 25 m.
  EXPECT_GT(cmp[0].optimum_length_m, 25.0);
  EXPECT_NEAR(cmp[0].optimum_time_s, cmp[0].optimum_length_m / spec.controller.semiautonomy_speed_max_mps, 1e-9);
  const ComparisonRow& ibis = cmp[0].rows[0];
  const ComparisonRow& tracker = cmp[0].rows[1];
  EXPECT_EQ(ibis.result.controller, "ibis");
  EXPECT_EQ(tracker.result.controller, "path_tracker(optimum)");
  EXPECT_TRUE(tracker.result.plan_found);
  EXPECT_TRUE(tracker.result.indices.reached);
  EXPECT_EQ(tracker.result.collisions, 0);
  // Tracking the shortest path drives (almost) its length: corner cutting is bounded by the margin.
  EXPECT_GT(tracker.path_length_ratio, 0.97);
  EXPECT_LT(tracker.path_length_ratio, 1.05);
  // Nothing can beat the optimum at the speed cap.
  EXPECT_GE(tracker.time_ratio, 1.0);
  EXPECT_GE(ibis.time_ratio, 1.0);
}

TEST(Compare, UnknownControllerIsABadInput) {
  ExperimentSpec spec = loadExperiment(std::string(IBIS_SOURCE_DIR) + "/experiments/paper/sim1.yaml");
  CompareOptions o;
  o.controllers = {"ibis", "path_tracker(astar)"};
  EXPECT_THROW((void)compareControllers(spec, o), ConfigError);
}

}  // namespace
}  // namespace ibis::experiment
