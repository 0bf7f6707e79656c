// OMPL planners: solved, never shorter than the exact optimum, and collision-free for the real
// footprint (dense samples against the inflated obstacles, and world::ContactChecker on the
// 1.3 x 0.85 m rectangle at many yaws: the disc of radius half-diagonal contains it at every yaw).
#include <gtest/gtest.h>

#include <cmath>

#include "ibis/planning/ompl_planner.h"
#include "ibis/planning/visibility_graph.h"
#include "ibis/world/contact.h"
#include "planning_worlds.h"

namespace ibis::planning {
namespace {

void expectFootprintFree(const world::World& w, const InflatedObstacles& obs, const std::vector<Vec2>& path,
                         const std::string& what) {
  const world::ContactChecker checker(w);
  const Footprint fp;
  int contacts = 0, clipped = 0;
  for (std::size_t i = 1; i < path.size(); ++i) {
    const Vec2 a = path[i - 1], b = path[i];
    const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / 0.02)));
    for (int k = 0; k <= n; ++k) {
      const Vec2 p = a + (b - a) * (static_cast<double>(k) / n);
      if (obs.clearance(p) < -1e-9 || !obs.freeBounds().contains(p)) ++clipped;
      for (int y = 0; y < 12; ++y)
        if (checker.inContact({p.x(), p.y(), kPi * y / 12.0}, fp)) ++contacts;
    }
  }
  EXPECT_EQ(clipped, 0) << what;
  EXPECT_EQ(contacts, 0) << what;
}

class OmplPlanners : public ::testing::TestWithParam<std::string> {};

TEST_P(OmplPlanners, PaperWorld) {
  const world::World w = world::loadWorld(std::string(IBIS_SOURCE_DIR) + "/maps/paper.yaml");
  // A millimetre above the half-diagonal, so the rectangle at any yaw stays strictly clear of
  // the obstacles ContactChecker tests with "touching counts".
  const double r = footprintRadius(Footprint{}) + 1e-3;
  const InflatedObstacles obs(w, r, 0.95);
  const auto opt = exactShortestPath(obs, w.start.position(), w.goal_m);
  ASSERT_TRUE(opt);
  PlannerOptions po;
  po.planner = GetParam();
  po.time_s = 0.3;
  const PlanResult res = planOmpl(obs, w.start.position(), w.goal_m, po);
  ASSERT_TRUE(res.solved) << po.planner;
  EXPECT_EQ(res.planner, po.planner);
  ASSERT_GE(res.path.size(), 2u);
  EXPECT_NEAR((res.path.front() - w.start.position()).norm(), 0.0, 1e-12);
  EXPECT_NEAR((res.path.back() - w.goal_m).norm(), 0.0, 1e-12);
  EXPECT_NEAR(res.length_m, polylineLength(res.path), 1e-9);
  EXPECT_GE(res.length_m, opt->length_m - 1e-9) << po.planner;
  EXPECT_GE(res.raw_length_m, opt->length_m - 1e-9) << po.planner;
  EXPECT_LT(res.length_m, 1.15 * opt->length_m) << po.planner;  // simplified: close to the optimum
  EXPECT_LE(res.length_m, res.raw_length_m + 1e-9);
  EXPECT_GT(res.time_s, 0.0);
  expectFootprintFree(w, obs, res.path, po.planner);
  expectFootprintFree(w, obs, opt->polyline, "optimum");
}

TEST_P(OmplPlanners, RandomWorldsNeverBeatTheOptimum) {
  for (std::uint64_t seed : {1u, 2u}) {
    const world::World w = testing::randomPlanningWorld(seed);
    const double r = footprintRadius(Footprint{}) + 1e-3;
    const InflatedObstacles obs(w, r, 0.95);
    const auto opt = exactShortestPath(obs, w.start.position(), w.goal_m);
    PlannerOptions po;
    po.planner = GetParam();
    po.time_s = 0.3;
    const PlanResult res = planOmpl(obs, w.start.position(), w.goal_m, po);
    if (!opt) {
      EXPECT_FALSE(res.solved) << "OMPL found a path where the exact planner proves none, seed " << seed;
      continue;
    }
    if (!res.solved) continue;  // a time-out is allowed; a path shorter than the optimum is not
    EXPECT_GE(res.length_m, opt->length_m - 1e-9) << po.planner << " seed " << seed;
    expectFootprintFree(w, obs, res.path, po.planner + " seed " + std::to_string(seed));
  }
}

INSTANTIATE_TEST_SUITE_P(All, OmplPlanners, ::testing::Values("rrtstar", "informed_rrtstar", "prmstar", "bitstar"));

TEST(OmplPlanner, CostThresholdStopsEarlyAndIterationLimitIsHonoured) {
  const world::World w = world::loadWorld(std::string(IBIS_SOURCE_DIR) + "/maps/paper.yaml");
  const InflatedObstacles obs(w, footprintRadius(Footprint{}), 0.95);
  const auto opt = exactShortestPath(obs, w.start.position(), w.goal_m);
  ASSERT_TRUE(opt);
  PlannerOptions po;
  po.planner = "rrtstar";
  po.time_s = 10.0;
  po.cost_threshold_m = 1.3 * opt->length_m;  // loose: the first solutions already meet it
  const PlanResult res = planOmpl(obs, w.start.position(), w.goal_m, po);
  ASSERT_TRUE(res.solved);
  EXPECT_LE(res.raw_length_m, *po.cost_threshold_m + 1e-9);
  EXPECT_LT(res.time_s, 5.0);  // far below the 10 s budget

  PlannerOptions few;
  few.planner = "rrtstar";
  few.iterations = 5;  // far too few samples to cross 25 m of cluttered space
  few.time_s = 100.0;
  const PlanResult none = planOmpl(obs, w.start.position(), w.goal_m, few);
  EXPECT_LT(none.time_s, 1.0);
}

TEST(OmplPlanner, StartInsideAnObstacleIsNotSolved) {
  const world::World w = world::loadWorld(std::string(IBIS_SOURCE_DIR) + "/maps/paper.yaml");
  const InflatedObstacles obs(w, 0.77, 0.95);
  PlannerOptions po;
  po.time_s = 0.05;
  EXPECT_FALSE(planOmpl(obs, {5.0, 0.5}, w.goal_m, po).solved);
  EXPECT_TRUE(isOmplPlanner("bitstar"));
  EXPECT_FALSE(isOmplPlanner("dubins"));
}

}  // namespace
}  // namespace ibis::planning
