// The exact optimum against closed-form lengths (tangent lengths + arc lengths worked out by hand
// for symmetric placements), and its polyline against the clearance model.
#include <gtest/gtest.h>

#include <cmath>

#include "ibis/planning/visibility_graph.h"
#include "planning_worlds.h"

namespace ibis::planning {
namespace {

using testing::box;
using testing::cylinder;
using testing::emptyWorld;

constexpr double kR = 0.77;  // robot disc radius used in the hand computations

void expectPolylineFree(const InflatedObstacles& obs, const ExactPath& p, const Vec2& s, const Vec2& g) {
  ASSERT_GE(p.polyline.size(), 2u);
  EXPECT_EQ(p.polyline.front(), s);
  EXPECT_EQ(p.polyline.back(), g);
  for (std::size_t i = 1; i < p.polyline.size(); ++i) {
    const Vec2 a = p.polyline[i - 1], b = p.polyline[i];
    for (int k = 0; k <= 20; ++k) EXPECT_GE(obs.clearance(a + (b - a) * (k / 20.0)), -1e-9);
  }
  // The circumscribed polygon of an arc of angle phi in n steps is 2 n rho tan(phi / 2n) long:
  // longer than the arc by a relative (step / 2)^2 / 3 at most (step 5 deg: 6.3e-4).
  const double chord = polylineLength(p.polyline);
  EXPECT_GE(chord, p.length_m - 1e-9);
  EXPECT_LE(chord, p.length_m * (1.0 + 6.4e-4));
}

TEST(ExactShortestPath, StraightLineWhenUnobstructed) {
  world::World w = emptyWorld();
  w.boxes.push_back(box("side", 0.0, 5.0, 2.0, 1.0));
  w.cylinders.push_back(cylinder("c", 3.0, -4.0, 0.5));
  const Vec2 s(-8.0, 0.3), g(9.0, -0.2);
  const auto p = exactShortestPath(w, s, g, kR);
  ASSERT_TRUE(p);
  EXPECT_NEAR(p->length_m, (g - s).norm(), 1e-12);
  ASSERT_EQ(p->polyline.size(), 2u);
  EXPECT_TRUE(p->provably_optimal);
}

TEST(ExactShortestPath, AroundOneCylinderOnTheLine) {
  // Start (-d, 0), goal (d, 0), cylinder R at the origin, rho = R + r. Each tangent from an end
  // point has length sqrt(d^2 - rho^2) and touches at beta = acos(rho / d) from the axis; the
  // arc between the two tangent points spans pi - 2 beta.
  world::World w = emptyWorld();
  const double d = 6.0, R = 0.5, rho = R + kR;
  w.cylinders.push_back(cylinder("c", 0.0, 0.0, R));
  const double expected = 2.0 * std::sqrt(d * d - rho * rho) + rho * (kPi - 2.0 * std::acos(rho / d));
  const Vec2 s(-d, 0.0), g(d, 0.0);
  const auto p = exactShortestPath(w, s, g, kR);
  ASSERT_TRUE(p);
  EXPECT_NEAR(p->length_m, expected, 1e-9);
  expectPolylineFree(InflatedObstacles(w, kR, 0.95), *p, s, g);
}

TEST(ExactShortestPath, AroundTwoCylindersOnTheLine) {
  // Same side of both: tangent, arc up to the top of c1, the common outer tangent y = rho of
  // length s (the centre distance), arc down from the top of c2, tangent.
  world::World w = emptyWorld();
  const double d = 6.0, R = 0.4, rho = R + kR, sep = 4.0;
  w.cylinders.push_back(cylinder("c1", 0.0, 0.0, R));
  w.cylinders.push_back(cylinder("c2", sep, 0.0, R));
  const double beta = std::acos(rho / d);
  const double expected = 2.0 * std::sqrt(d * d - rho * rho) + 2.0 * rho * (0.5 * kPi - beta) + sep;
  const Vec2 s(-d, 0.0), g(sep + d, 0.0);
  const auto p = exactShortestPath(w, s, g, kR);
  ASSERT_TRUE(p);
  EXPECT_NEAR(p->length_m, expected, 1e-9);
  expectPolylineFree(InflatedObstacles(w, kR, 0.95), *p, s, g);
}

TEST(ExactShortestPath, OverlappingInflatedCylindersAreGoneAround) {
  // c1 (0, e), c2 (0, -e), R = 0.3: inflated radius rho = 1.07 > e, the discs overlap and close
  // the gap that the bare cylinders leave (2e - 2R = 0.6 m). The path goes over c1: from the
  // start (-d, 0) the distance to c1 is D = sqrt(d^2 + e^2); the tangent points sit at
  // gamma = acos(rho / D) from the centre-to-end directions, which are delta = atan(e / d) below
  // the horizontal, so the arc spans pi + 2 delta - 2 gamma.
  world::World w = emptyWorld();
  const double d = 6.0, e = 0.6, R = 0.3, rho = R + kR;
  w.cylinders.push_back(cylinder("c1", 0.0, e, R));
  w.cylinders.push_back(cylinder("c2", 0.0, -e, R));
  const double D = std::hypot(d, e), delta = std::atan(e / d), gamma = std::acos(rho / D);
  const double expected = 2.0 * std::sqrt(D * D - rho * rho) + rho * (kPi + 2.0 * delta - 2.0 * gamma);
  const Vec2 s(-d, 0.0), g(d, 0.0);
  const auto p = exactShortestPath(w, s, g, kR);
  ASSERT_TRUE(p);
  EXPECT_NEAR(p->length_m, expected, 1e-9);
  EXPECT_GT(p->length_m, 2.0 * d + 0.1);  // not through the closed gap
  expectPolylineFree(InflatedObstacles(w, kR, 0.95), *p, s, g);
  // With a robot thin enough for the gap (r < 0.3) the straight line is free again.
  const auto thin = exactShortestPath(w, s, g, 0.25);
  ASSERT_TRUE(thin);
  EXPECT_NEAR(thin->length_m, 2.0 * d, 1e-12);
}

TEST(ExactShortestPath, ArcThroughAnotherObstacleIsRejected) {
  // Start (-d, e), goal (d, e) close to a cylinder at the origin (rho = 1.27): over the top would
  // be shorter (arc pi - 2 delta - 2 gamma), but a thin post at (0, rho + 0.7), inflated to
  // 0.78 m, cuts that arc (0.7 m from its top point) while both tangents stay clear of it (their
  // tangent points are 1.28 m from the post). So the path goes below: by the same tangent
  // construction as above, length 2 sqrt(D^2 - rho^2) + rho (pi + 2 delta - 2 gamma).
  world::World w = emptyWorld();
  const double d = 2.0, e = 0.2, R = 0.5, rho = R + kR;
  w.cylinders.push_back(cylinder("c", 0.0, 0.0, R));
  w.cylinders.push_back(cylinder("post", 0.0, rho + 0.7, 0.01));
  const double D = std::hypot(d, e), delta = std::atan(e / d), gamma = std::acos(rho / D);
  const double below = 2.0 * std::sqrt(D * D - rho * rho) + rho * (kPi + 2.0 * delta - 2.0 * gamma);
  const Vec2 s(-d, e), g(d, e);
  const auto p = exactShortestPath(w, s, g, kR);
  ASSERT_TRUE(p);
  EXPECT_NEAR(p->length_m, below, 1e-9);
  for (const Vec2& v : p->polyline) EXPECT_LE(v.y(), e + 1e-9);  // never over the top
  expectPolylineFree(InflatedObstacles(w, kR, 0.95), *p, s, g);
  // Without the post the top is taken.
  w.cylinders.pop_back();
  const auto top = exactShortestPath(w, s, g, kR);
  ASSERT_TRUE(top);
  EXPECT_NEAR(top->length_m, 2.0 * std::sqrt(D * D - rho * rho) + rho * (kPi - 2.0 * delta - 2.0 * gamma), 1e-9);
}

double boxOnLineLength(double d, double a, double b, double r) {
  // Box [-a, a] x [-b, b], start (-d, 0), goal (d, 0), over the top: the tangent from the start to
  // the corner circle at (-a, b) (distance D) leaves at phi = atan(b / (d - a)) + asin(r / D)
  // above the horizontal, the arc turns phi back to the top edge (length 2a), then mirror.
  const double D = std::hypot(d - a, b);
  const double phi = std::atan(b / (d - a)) + std::asin(r / D);
  return 2.0 * std::sqrt(D * D - r * r) + 2.0 * r * phi + 2.0 * a;
}

TEST(ExactShortestPath, AroundABoxOnTheLine) {
  world::World w = emptyWorld();
  w.boxes.push_back(box("b", 0.0, 0.0, 2.0, 1.0));
  const Vec2 s(-6.0, 0.0), g(6.0, 0.0);
  const auto p = exactShortestPath(w, s, g, kR);
  ASSERT_TRUE(p);
  EXPECT_NEAR(p->length_m, boxOnLineLength(6.0, 1.0, 0.5, kR), 1e-9);
  expectPolylineFree(InflatedObstacles(w, kR, 0.95), *p, s, g);
}

TEST(ExactShortestPath, RotatedSceneHasTheSameLength) {
  // The box case rotated by 30 deg about (1, 2): lengths are invariant.
  const double th = deg2rad(30.0);
  const Vec2 o(1.0, 2.0);
  auto rot = [&](const Vec2& v) {
    return Vec2(o.x() + std::cos(th) * v.x() - std::sin(th) * v.y(), o.y() + std::sin(th) * v.x() + std::cos(th) * v.y());
  };
  world::World w = emptyWorld();
  const Vec2 c = rot({0.0, 0.0});
  w.boxes.push_back(box("b", c.x(), c.y(), 2.0, 1.0, th));
  const auto p = exactShortestPath(w, rot({-6.0, 0.0}), rot({6.0, 0.0}), kR);
  ASSERT_TRUE(p);
  EXPECT_NEAR(p->length_m, boxOnLineLength(6.0, 1.0, 0.5, kR), 1e-9);
}

TEST(ExactShortestPath, HolesAndLowOverhangsBlockHighOverhangsDoNot) {
  const Vec2 s(-6.0, 0.0), g(6.0, 0.0);
  const double expected = boxOnLineLength(6.0, 1.0, 0.5, kR);
  {
    world::World w = emptyWorld();
    world::Hole h;
    h.centre_m = {0.0, 0.0};
    h.size_m = {2.0, 1.0};
    w.holes.push_back(h);
    const auto p = exactShortestPath(w, s, g, kR);
    ASSERT_TRUE(p);
    EXPECT_NEAR(p->length_m, expected, 1e-9);
  }
  {
    world::World w = emptyWorld();
    w.boxes.push_back(box("low", 0.0, 0.0, 2.0, 1.0, 0.0, /*z_min=*/0.5, 0.5));
    const auto p = exactShortestPath(w, s, g, kR, 0.95);
    ASSERT_TRUE(p);
    EXPECT_NEAR(p->length_m, expected, 1e-9);
  }
  {
    world::World w = emptyWorld();
    w.boxes.push_back(box("high", 0.0, 0.0, 2.0, 1.0, 0.0, /*z_min=*/1.2, 0.5));
    const auto p = exactShortestPath(w, s, g, kR, 0.95);
    ASSERT_TRUE(p);
    EXPECT_NEAR(p->length_m, 12.0, 1e-12);
  }
}

TEST(ExactShortestPath, NoPathWhenEnclosedOrStartBlocked) {
  world::World w = emptyWorld();
  // A closed square ring of walls around the goal (3, 0).
  w.boxes.push_back(box("n", 3.0, 2.0, 4.2, 0.2));
  w.boxes.push_back(box("s", 3.0, -2.0, 4.2, 0.2));
  w.boxes.push_back(box("e", 5.0, 0.0, 0.2, 4.2));
  w.boxes.push_back(box("w", 1.0, 0.0, 0.2, 4.2));
  EXPECT_FALSE(exactShortestPath(w, {-6.0, 0.0}, {3.0, 0.0}, kR));
  EXPECT_FALSE(exactShortestPath(w, {1.5, 1.5}, {-6.0, 0.0}, kR));  // start within r of a wall
  EXPECT_FALSE(exactShortestPath(w, {-14.8, 0.0}, {-6.0, 0.0}, kR)); // start within r of the bounds
}

TEST(ExactShortestPath, PaperWorldIsShortAndFree) {
  const world::World w = world::loadWorld(std::string(IBIS_SOURCE_DIR) + "/maps/paper.yaml");
  const double r = footprintRadius(Footprint{});
  EXPECT_NEAR(r, std::hypot(0.65, 0.425), 1e-12);
  const InflatedObstacles obs(w, r, 0.95);
  const Vec2 s = w.start.position(), g = w.goal_m;
  const auto p = exactShortestPath(obs, s, g);
  ASSERT_TRUE(p);
  EXPECT_TRUE(p->provably_optimal);
  // Blocked straight line (25.5 m), weaving through four obstacles costs well under 10 %.
  EXPECT_GT(p->length_m, 25.5 + 0.05);
  EXPECT_LT(p->length_m, 25.5 * 1.1);
  expectPolylineFree(obs, *p, s, g);
}

}  // namespace
}  // namespace ibis::planning
