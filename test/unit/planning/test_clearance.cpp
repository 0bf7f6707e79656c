// The exact segment and arc tests of the clearance model against dense point sampling (an
// independent oracle: only the point clearance, itself checked against hand values).
#include <gtest/gtest.h>

#include <cmath>

#include "ibis/planning/clearance.h"
#include "planning_worlds.h"

namespace ibis::planning {
namespace {

using testing::box;
using testing::cylinder;
using testing::emptyWorld;

TEST(InflatedObstacles, PointClearanceByHand) {
  world::World w = emptyWorld();
  w.boxes.push_back(box("b", 0.0, 0.0, 2.0, 1.0, kPi / 2.0));  // rotated: spans x in [-0.5, 0.5], y in [-1, 1]
  w.cylinders.push_back(cylinder("c", 5.0, 0.0, 0.5));
  w.boxes.push_back(box("over", -5.0, 0.0, 1.0, 1.0, 0.0, 1.0, 1.0));  // bottom 1.0 m above a 0.95 m robot
  const InflatedObstacles obs(w, 0.5, 0.95);
  EXPECT_EQ(obs.rects().size(), 1u);
  ASSERT_EQ(obs.discs().size(), 1u);
  EXPECT_DOUBLE_EQ(obs.discs()[0].radius_m, 1.0);
  EXPECT_NEAR(obs.clearance({1.5, 0.0}), 0.5, 1e-12);                 // 1.0 from the side
  EXPECT_NEAR(obs.clearance({1.5, 2.0}), std::sqrt(2.0) - 0.5, 1e-12); // nearest: corner (0.5, 1)
  EXPECT_NEAR(obs.clearance({3.0, 0.0}), 1.0, 1e-12);                  // 2 from the cylinder centre
  EXPECT_TRUE(obs.pointFree({-5.0, 0.0}));                             // under the overhang
  EXPECT_FALSE(obs.pointFree({0.9, 0.0}));
  EXPECT_TRUE(obs.pointFree({1.0, 0.0}));                              // touching counts as free
  EXPECT_FALSE(obs.pointFree({14.6, 0.0}));                            // within r of the bounds
  EXPECT_FALSE(obs.touchesBounds());
}

TEST(InflatedObstacles, ExactSegmentAndArcTestsAgreeWithSampling) {
  const world::World w = testing::randomPlanningWorld(3, 10, 8);
  const InflatedObstacles obs(w, 0.6, 0.95);
  Rng rng(11);
  int free_seen = 0, blocked_seen = 0;
  auto sampledMin = [&](auto&& point_at, double len) {
    const int n = std::max(2, static_cast<int>(len / 2e-4));
    double m = 1e9;
    bool in_bounds = true;
    for (int k = 0; k <= n; ++k) {
      const Vec2 p = point_at(static_cast<double>(k) / n);
      m = std::min(m, obs.clearance(p));
      in_bounds = in_bounds && obs.freeBounds().contains(p);
    }
    return std::make_pair(m, in_bounds);
  };
  for (int i = 0; i < 400; ++i) {
    const Vec2 a(rng.uniform(-15.0, 15.0), rng.uniform(-10.0, 10.0));
    const Vec2 b = a + Vec2(rng.uniform(-4.0, 4.0), rng.uniform(-4.0, 4.0));
    const auto [m, inb] = sampledMin([&](double t) { return Vec2(a + t * (b - a)); }, (b - a).norm());
    if (obs.segmentFree(a, b)) {
      ++free_seen;
      EXPECT_TRUE(inb);
      EXPECT_GE(m, -1e-9) << "segment " << i;
    } else if (inb) {
      ++blocked_seen;
      EXPECT_LT(m, 1e-6) << "segment " << i;  // the sampled minimum finds the penetration
    }
    // Arcs: random centre, radius and sweep in both directions.
    const Vec2 c(rng.uniform(-14.0, 14.0), rng.uniform(-9.0, 9.0));
    const double rho = rng.uniform(0.3, 3.0), a0 = rng.uniform(-kPi, kPi), sw = rng.uniform(-5.0, 5.0);
    const auto [ma, inba] = sampledMin(
        [&](double t) { return Vec2(c + rho * Vec2(std::cos(a0 + t * sw), std::sin(a0 + t * sw))); }, rho * std::abs(sw));
    if (obs.arcFree(c, rho, a0, sw)) {
      ++free_seen;
      EXPECT_TRUE(inba);
      EXPECT_GE(ma, -1e-9) << "arc " << i;
    } else if (inba) {
      ++blocked_seen;
      EXPECT_LT(ma, 1e-6) << "arc " << i;
    }
  }
  EXPECT_GT(free_seen, 100);
  EXPECT_GT(blocked_seen, 100);
}

TEST(InflatedObstacles, ArcTouchingItsOwnRoundedCornerIsFree) {
  // The quarter arc of a corner circle lies on the inflated boundary: free. Continuing past the
  // quadrant runs inside the rounded rectangle: blocked.
  world::World w = emptyWorld();
  w.boxes.push_back(box("b", 0.0, 0.0, 2.0, 1.0));
  const InflatedObstacles obs(w, 0.5, 0.95);
  const Vec2 corner(1.0, 0.5);
  EXPECT_TRUE(obs.arcFree(corner, 0.5, 0.0, kPi / 2.0));
  EXPECT_TRUE(obs.arcFree(corner, 0.5, kPi / 2.0, -kPi / 2.0));
  EXPECT_FALSE(obs.arcFree(corner, 0.5, 0.0, kPi / 2.0 + 0.01));
  EXPECT_FALSE(obs.arcFree(corner, 0.5, -0.01, kPi / 2.0));
  // The offset edge is free; one millimetre inside is not.
  EXPECT_TRUE(obs.segmentFree({-1.0, 1.0}, {1.0, 1.0}));
  EXPECT_FALSE(obs.segmentFree({-1.0, 0.999}, {1.0, 0.999}));
}

TEST(InflatedObstacles, IndexedTestsEqualTheBruteForceOnes) {
  // The spatial index only chooses which obstacles to test: every answer must equal testing all
  // of them (index cell 0), for points, segments (short, long, along cell edges) and arcs, in a
  // dense random world whose obstacles also cross the world edge (the index's outside list).
  world::World w = testing::randomPlanningWorld(7, 40, 30);
  w.boxes.push_back(box("edge", 14.8, 0.0, 2.0, 3.0, 0.3));
  w.cylinders.push_back(cylinder("corner", -15.0, -10.0, 1.0));
  for (double cell : {0.7, 2.5, 9.0}) {
    const InflatedObstacles indexed(w, 0.6, 0.95, cell);
    const InflatedObstacles brute(w, 0.6, 0.95, 0.0);
    Rng rng(11);
    int blocked = 0, free = 0;
    for (int i = 0; i < 4000; ++i) {
      const Vec2 a(rng.uniform(-16.0, 16.0), rng.uniform(-11.0, 11.0));
      const double len = i % 4 == 0 ? rng.uniform(0.0, 40.0) : rng.uniform(0.0, 3.0);
      const double th = i % 7 == 0 ? 0.5 * kPi * (i % 4) : rng.uniform(-kPi, kPi);  // some axis-aligned
      const Vec2 b = a + len * Vec2(std::cos(th), std::sin(th));
      ASSERT_EQ(indexed.pointFree(a), brute.pointFree(a)) << i;
      const bool seg = brute.segmentFree(a, b);
      ASSERT_EQ(indexed.segmentFree(a, b), seg) << i;
      (seg ? free : blocked)++;
      const double rho = rng.uniform(0.0, 2.0), a0 = rng.uniform(-kPi, kPi), sweep = rng.uniform(-2.0 * kPi, 2.0 * kPi);
      const int skip = i % 3 == 0 ? static_cast<int>(i % brute.discs().size()) : -1;
      ASSERT_EQ(indexed.arcFree(a, rho, a0, sweep, skip), brute.arcFree(a, rho, a0, sweep, skip)) << i;
    }
    EXPECT_GT(free, 400) << cell;
    EXPECT_GT(blocked, 400) << cell;
  }
}

}  // namespace
}  // namespace ibis::planning
