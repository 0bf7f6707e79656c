// ContactChecker: contact and clearance against hand-computed geometry, plus the grid search
// against a single-cell (linear scan) checker and an independent sampled distance.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "ibis/core/rng.h"
#include "ibis/world/contact.h"

namespace ibis::world {
namespace {

// The IBIS body: 1.3 x 0.85 x 0.95 m; at the origin with yaw 0 it spans x in [-0.65, 0.65],
// y in [-0.425, 0.425].
const Footprint kBody{};

World emptyWorld() {
  World w;
  w.bounds = {-20.0, 20.0, -20.0, 20.0};
  return w;
}

Box box(double x, double y, double l, double w, double yaw_rad = 0.0, double z_min = 0.0, double h = 1.0) {
  Box b;
  b.centre_m = {x, y};
  b.size_m = {l, w};
  b.yaw_rad = yaw_rad;
  b.z_min_m = z_min;
  b.height_m = h;
  return b;
}

Cylinder cyl(double x, double y, double r) {
  Cylinder c;
  c.centre_m = {x, y};
  c.radius_m = r;
  return c;
}

// A non-finite pose (which the NaN guards keep out of runs) is no undefined behaviour here: its
// cell index was LLONG_MIN and the ring search overflowed (UBSan, contact.cpp clearance()).
TEST(Contact, NonFinitePoseIsNoUndefinedBehaviour) {
  World w = emptyWorld();
  w.boxes.push_back(box(3.0, 0.0, 1.0, 1.0));
  const ContactChecker cc(w);
  for (const Pose2& X : {Pose2{std::nan(""), 0.0, 0.0}, Pose2{0.0, std::nan(""), 0.0}, Pose2{0.0, 0.0, std::nan("")}}) {
    (void)cc.inContact(X, kBody);
    (void)cc.contacts(X, kBody);
    // No particular answer is right for a NaN pose (the separating-axis test finds no axis, so it
    // may say 0); it must be an answer, within [0, search radius], after a bounded search.
    const double d = cc.clearance(X, kBody, 20.0);
    EXPECT_TRUE(d >= 0.0 && d <= 20.0) << d;
  }
  EXPECT_EQ(cc.clearance(Pose2{1e300, -1e300, 0.0}, kBody, 20.0), 20.0);  // far away: nothing closer
}

TEST(Contact, TouchingCountsOneCentimetreDoesNot) {
  World w = emptyWorld();
  w.boxes.push_back(box(1.15, 0, 1, 1));  // west face at x = 0.65: touching the front
  w.boxes.push_back(box(-1.16, 0, 1, 1));  // east face at x = -0.66: 1 cm behind the back
  const ContactChecker cc(w);
  const auto c = cc.contacts({0, 0, 0}, kBody);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].kind, 1);
  EXPECT_EQ(c[0].index, 0);
  EXPECT_TRUE(cc.inContact({0, 0, 0}, kBody));
  EXPECT_DOUBLE_EQ(cc.clearance({0, 0, 0}, kBody), 0.0);
  // Moved 5 cm back, the back (x = -0.70) overlaps box 1.
  EXPECT_TRUE(cc.inContact({-0.05, 0, 0}, kBody));
  // Moved 0.5 cm back: 0.5 cm from both.
  EXPECT_FALSE(cc.inContact({-0.005, 0, 0}, kBody));
  EXPECT_NEAR(cc.clearance({-0.005, 0, 0}, kBody), 0.005, 1e-12);
}

TEST(Contact, SeparatedByOneCentimetre) {
  World w = emptyWorld();
  w.boxes.push_back(box(1.16, 0, 1, 1));
  const ContactChecker cc(w);
  EXPECT_FALSE(cc.inContact({0, 0, 0}, kBody));
  EXPECT_TRUE(cc.contacts({0, 0, 0}, kBody).empty());
  EXPECT_NEAR(cc.clearance({0, 0, 0}, kBody), 0.01, 1e-12);
}

TEST(Contact, RotatedFootprint) {
  World w = emptyWorld();
  w.boxes.push_back(box(0.95, 0, 1, 1));  // west face at x = 0.45
  const ContactChecker cc(w);
  EXPECT_TRUE(cc.inContact({0, 0, 0}, kBody));  // front at 0.65 > 0.45
  // Turned 90 deg, the side (half width 0.425) faces the box: 2.5 cm gap.
  EXPECT_FALSE(cc.inContact({0, 0, kPi / 2}, kBody));
  EXPECT_NEAR(cc.clearance({0, 0, kPi / 2}, kBody), 0.025, 1e-12);

  // Turned 45 deg, the farthest corner reaches x = (0.65 + 0.425) / sqrt2 = 0.760140 at y = 0.159.
  World w2 = emptyWorld();
  w2.boxes.push_back(box(1.27, 0, 1, 1));  // west face at x = 0.77
  const ContactChecker cc2(w2);
  EXPECT_FALSE(cc2.inContact({0, 0, kPi / 4}, kBody));
  EXPECT_NEAR(cc2.clearance({0, 0, kPi / 4}, kBody), 0.77 - 1.075 / std::sqrt(2.0), 1e-12);
  EXPECT_TRUE(cc2.inContact({0.02, 0, kPi / 4}, kBody));
}

TEST(Contact, SeparatingAxisOfTheFootprintItself) {
  // A small box inside the rotated footprint's bounding box but outside the footprint: only the
  // footprint's own axes separate them. Its nearest corner (0.5, 0.5) lies on the footprint's long
  // axis at sqrt(0.5) = 0.7071 from the centre, 0.0571 beyond the front face.
  World w = emptyWorld();
  w.boxes.push_back(box(0.6, 0.6, 0.2, 0.2));
  const ContactChecker cc(w);
  EXPECT_FALSE(cc.inContact({0, 0, kPi / 4}, kBody));
  EXPECT_NEAR(cc.clearance({0, 0, kPi / 4}, kBody), std::sqrt(0.5) - 0.65, 1e-12);
}

TEST(Contact, OverhangAboveAndBelowTheRobotsTop) {
  World w = emptyWorld();
  w.boxes.push_back(box(0, 0, 1, 3, 0, 1.2, 0.3));  // bar at z in [1.2, 1.5] right over the robot
  const ContactChecker high(w);
  EXPECT_FALSE(high.inContact({0, 0, 0}, kBody));
  EXPECT_DOUBLE_EQ(high.clearance({0, 0, 0}, kBody, 5.0), 5.0);  // nothing relevant within 5 m
  w.boxes[0].z_min_m = 0.7;  // now below the 0.95 m top
  const ContactChecker low(w);
  EXPECT_TRUE(low.inContact({0, 0, 0}, kBody));
  EXPECT_DOUBLE_EQ(low.clearance({0, 0, 0}, kBody), 0.0);
  // A lower robot passes under the 0.7 m bar.
  Footprint flat = kBody;
  flat.height_m = 0.6;
  EXPECT_FALSE(low.inContact({0, 0, 0}, flat));
}

TEST(Contact, Cylinder) {
  World w = emptyWorld();
  w.cylinders.push_back(cyl(1.0, 0, 0.35));  // touches the front face x = 0.65
  const ContactChecker cc(w);
  const auto c = cc.contacts({0, 0, 0}, kBody);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].kind, 2);
  EXPECT_EQ(c[0].index, 0);
  // Front-left corner (0.65, 0.425); a cylinder centred (0.95, 0.825) is 0.5 from it.
  World w2 = emptyWorld();
  w2.cylinders.push_back(cyl(0.95, 0.825, 0.49));
  const ContactChecker cc2(w2);
  EXPECT_FALSE(cc2.inContact({0, 0, 0}, kBody));
  EXPECT_NEAR(cc2.clearance({0, 0, 0}, kBody), 0.01, 1e-12);
  w2.cylinders[0].radius_m = 0.51;
  const ContactChecker cc3(w2);
  EXPECT_TRUE(cc3.inContact({0, 0, 0}, kBody));
}

TEST(Contact, HoleUnderTheCentre) {
  World w = emptyWorld();
  Hole h;
  h.centre_m = {1.0, 0};
  h.size_m = {1, 1};  // x in [0.5, 1.5]
  w.holes.push_back(h);
  const ContactChecker cc(w);
  // The front overhangs the pit but the centre is on firm ground: no contact, zero clearance.
  EXPECT_FALSE(cc.inContact({0, 0, 0}, kBody));
  EXPECT_DOUBLE_EQ(cc.clearance({0, 0, 0}, kBody), 0.0);
  // Centre over the pit: the robot tips in.
  const auto c = cc.contacts({0.6, 0, 0}, kBody);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].kind, 3);
  // Away from it: distance from the front face (x = -1 + 0.65) to the pit edge x = 0.5.
  EXPECT_NEAR(cc.clearance({-1.0, 0, 0}, kBody), 0.85, 1e-12);
}

TEST(Contact, BodyOffsetShiftsTheFootprint) {
  World w = emptyWorld();
  w.boxes.push_back(box(1.3, 0, 1, 1));  // west face 0.8
  const ContactChecker cc(w);
  Footprint fwd = kBody;
  fwd.x_offset_m = 0.2;  // front at 0.85
  EXPECT_FALSE(cc.inContact({0, 0, 0}, kBody));
  EXPECT_TRUE(cc.inContact({0, 0, 0}, fwd));
  // Heading west, the offset moves the body away from the box: front-to-back gap 0.8 - 0.45.
  EXPECT_NEAR(cc.clearance({0, 0, kPi}, fwd), 0.8 - (0.65 - 0.2), 1e-12);
}

TEST(Contact, ClearanceToADistantCornerAndSearchRadius) {
  World w = emptyWorld();
  w.boxes.push_back(box(5, 3, 2, 2));  // x in [4, 6], y in [2, 4]
  const ContactChecker cc(w, 1.0);
  // Nearest pair: the robot's corner (0.65, 0.425) and the box's corner (4, 2).
  EXPECT_NEAR(cc.clearance({0, 0, 0}, kBody), std::hypot(3.35, 1.575), 1e-12);
  EXPECT_DOUBLE_EQ(cc.clearance({0, 0, 0}, kBody, 2.0), 2.0);
  // Far outside the bounds the same obstacle is still measured.
  EXPECT_NEAR(cc.clearance({5, 40, 0}, kBody, 100.0), 40 - 0.425 - 4, 1e-9);
}

/// Independent distance: densely sample both outlines (perimeters), min pairwise distance.
double sampledDistance(const Pose2& X_WB, const Footprint& fp, const Box& b) {
  auto outline = [](double cx, double cy, double yaw, double l, double w, int n, std::vector<Vec2>& out) {
    for (int i = 0; i < n; ++i) {
      const double s = static_cast<double>(i) / n * 4.0;
      const int side = static_cast<int>(s);
      const double f = s - side;
      double x = 0, y = 0;
      if (side == 0) x = -l / 2 + f * l, y = -w / 2;
      if (side == 1) x = l / 2, y = -w / 2 + f * w;
      if (side == 2) x = l / 2 - f * l, y = w / 2;
      if (side == 3) x = -l / 2, y = w / 2 - f * w;
      out.emplace_back(cx + std::cos(yaw) * x - std::sin(yaw) * y, cy + std::sin(yaw) * x + std::cos(yaw) * y);
    }
  };
  std::vector<Vec2> a, c;
  const Vec2 fc = X_WB.transformPoint(Vec2(fp.x_offset_m, 0));
  outline(fc.x(), fc.y(), X_WB.yaw_rad, fp.length_m, fp.width_m, 2000, a);
  outline(b.centre_m.x(), b.centre_m.y(), b.yaw_rad, b.size_m.x(), b.size_m.y(), 2000, c);
  double d = 1e9;
  for (const auto& p : a)
    for (const auto& q : c) d = std::min(d, (p - q).norm());
  return d;
}

TEST(Contact, RectRectDistanceMatchesSampledOutlines) {
  Rng rng = Rng(99).child("test/contact_sampled");
  for (int i = 0; i < 20; ++i) {
    World w = emptyWorld();
    w.boxes.push_back(box(rng.uniform(-3, 3), rng.uniform(-3, 3), rng.uniform(0.2, 2), rng.uniform(0.2, 2),
                          rng.uniform(-kPi, kPi)));
    const ContactChecker cc(w);
    const Pose2 X{rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-kPi, kPi)};
    if (cc.inContact(X, kBody)) continue;
    // Sampling 2000 points per outline resolves the distance to ~3 mm.
    EXPECT_NEAR(cc.clearance(X, kBody), sampledDistance(X, kBody, w.boxes[0]), 3e-3) << "case " << i;
  }
}

TEST(Contact, GridSearchMatchesLinearScan) {
  Rng rng = Rng(5).child("test/contact_grid");
  World w = emptyWorld();
  for (int i = 0; i < 120; ++i) {
    const double x = rng.uniform(-22, 22), y = rng.uniform(-22, 22);
    if (i % 3 == 0) {
      w.boxes.push_back(box(x, y, rng.uniform(0.2, 3), rng.uniform(0.2, 3), rng.uniform(-kPi, kPi),
                            rng.bernoulli(0.2) ? rng.uniform(0.3, 1.5) : 0.0));
    } else if (i % 3 == 1) {
      w.cylinders.push_back(cyl(x, y, rng.uniform(0.1, 1.2)));
    } else {
      Hole h;
      h.centre_m = {x, y};
      h.size_m = {rng.uniform(0.3, 3), rng.uniform(0.3, 3)};
      h.yaw_rad = rng.uniform(-kPi, kPi);
      w.holes.push_back(h);
    }
  }
  const ContactChecker grid(makeObstacleGrid(w, 2.0)), fine(w, 0.5), single(w, 1e4);
  int in_contact = 0;
  for (int i = 0; i < 3000; ++i) {
    const Pose2 X{rng.uniform(-24, 24), rng.uniform(-24, 24), rng.uniform(-kPi, kPi)};
    const auto a = grid.contacts(X, kBody), b = single.contacts(X, kBody), c = fine.contacts(X, kBody);
    ASSERT_EQ(a.size(), b.size());
    ASSERT_EQ(a.size(), c.size());
    for (std::size_t k = 0; k < a.size(); ++k) {
      EXPECT_EQ(a[k].kind, b[k].kind);
      EXPECT_EQ(a[k].index, b[k].index);
    }
    EXPECT_EQ(grid.inContact(X, kBody), !a.empty());
    in_contact += !a.empty();
    const double r = rng.uniform(0.5, 10.0);
    ASSERT_DOUBLE_EQ(grid.clearance(X, kBody, r), single.clearance(X, kBody, r)) << i;
    ASSERT_DOUBLE_EQ(fine.clearance(X, kBody, r), single.clearance(X, kBody, r)) << i;
  }
  EXPECT_GT(in_contact, 100);  // the sample covers both outcomes
  EXPECT_LT(in_contact, 2900);
}

TEST(PointInsideObstacle, GroundObstaclesAndHolesButNotOverhangs) {
  World w = emptyWorld();
  w.boxes.push_back(box(5, 0, 2, 2));
  w.boxes.push_back(box(10, 0, 2, 2, 0, 0.7, 0.3));  // overhang
  w.cylinders.push_back(cyl(0, 5, 1.0));
  Hole h;
  h.centre_m = {-5, 0};
  h.size_m = {2, 1};
  h.yaw_rad = kPi / 2;  // x in [-5.5, -4.5], y in [-1, 1]
  w.holes.push_back(h);
  EXPECT_TRUE(pointInsideObstacle(w, {5.5, 0.5}));
  EXPECT_FALSE(pointInsideObstacle(w, {6.2, 0}));
  EXPECT_TRUE(pointInsideObstacle(w, {6.2, 0}, 0.25));   // within the inflated box
  EXPECT_FALSE(pointInsideObstacle(w, {6.2, 1.2}, 0.25));  // corner: sqrt(.04 + .04) = 0.283 > 0.25
  EXPECT_FALSE(pointInsideObstacle(w, {10, 0}));          // under the overhang
  EXPECT_TRUE(pointInsideObstacle(w, {0, 5.9}));
  EXPECT_FALSE(pointInsideObstacle(w, {0, 6.1}));
  EXPECT_TRUE(pointInsideObstacle(w, {0, 6.1}, 0.2));
  EXPECT_TRUE(pointInsideObstacle(w, {-5.4, 0.9}));
  EXPECT_FALSE(pointInsideObstacle(w, {-5.6, 0.9}));
}

}  // namespace
}  // namespace ibis::world

namespace ibis::world {
namespace {

// n obstacles, boxes and cylinders in turn, scattered over [-extent, extent]^2.
World scattered(Rng& rng, int n, double extent_m) {
  World w = emptyWorld();
  for (int i = 0; i < n; ++i) {
    const double x = rng.uniform(-extent_m, extent_m), y = rng.uniform(-extent_m, extent_m);
    if (i % 2 == 0) w.boxes.push_back(box(x, y, rng.uniform(0.2, 2), rng.uniform(0.2, 2), rng.uniform(-kPi, kPi)));
    else w.cylinders.push_back(cyl(x, y, rng.uniform(0.1, 1.0)));
  }
  return w;
}

// ClearanceBound: "above" is never claimed for a pose whose exact clearance is not above the
// level (pose pairs from small to large motions, turns included, an offset body), and the
// minimum tracked with it along a wandering path equals the minimum of the exact clearance at
// every pose, while most poses are skipped.
TEST(ClearanceBound, NeverClaimsAboveWrongly) {
  Rng rng = Rng(9).child("test/clearance_bound");
  const World w = scattered(rng, 40, 18.0);
  const ContactChecker checker(w);
  Footprint offset = kBody;
  offset.x_offset_m = -0.3;
  for (const Footprint& fp : {kBody, offset}) {
    ClearanceBound bound(fp);
    EXPECT_FALSE(bound.above(Pose2{0, 0, 0}, -1.0));  // nothing known yet
    int claims = 0;
    for (int i = 0; i < 4000; ++i) {
      const Pose2 A{rng.uniform(-18, 18), rng.uniform(-18, 18), rng.uniform(-kPi, kPi)};
      const double step = std::pow(10.0, rng.uniform(-3, 0.5));
      const Pose2 B{A.x_m + rng.uniform(-step, step), A.y_m + rng.uniform(-step, step),
                    wrapAngle(A.yaw_rad + rng.uniform(-step, step))};
      bound.set(A, checker.clearance(A, fp, 5.0));
      const double exact = checker.clearance(B, fp, 5.0);
      // Levels at or above the exact clearance must never be claimed; the ones below show that
      // the bound claims something at all.
      for (const double level : {exact - 0.5, exact - 0.05, exact - 1e-6, exact, exact + 1e-12, exact + 0.05}) {
        if (!bound.above(B, level)) continue;
        ++claims;
        ASSERT_GT(exact, level) << i;
      }
    }
    EXPECT_GT(claims, 1000);  // the bound is not trivially "never"
  }
}

TEST(ClearanceBound, TrackedMinimumEqualsTheExactMinimum) {
  World w = emptyWorld();
  w.boxes.push_back(box(6.0, 1.8, 2.0, 0.5));
  w.cylinders.push_back(cyl(11.0, -1.2, 0.4));
  const ContactChecker checker(w);
  ClearanceBound bound(kBody);
  double exact_min = 1e9, tracked_min = std::numeric_limits<double>::infinity();
  int computed = 0;
  constexpr int kSteps = 2000;
  for (int k = 0; k < kSteps; ++k) {  // 20 s along a weaving line at 0.8 m/s
    const double t = 0.01 * k;
    const Pose2 X{0.8 * t, 0.6 * std::sin(0.4 * t), 0.24 * std::cos(0.4 * t)};
    const double c = checker.clearance(X, kBody, 5.0);
    exact_min = std::min(exact_min, c);
    if (!bound.above(X, tracked_min)) {
      const double tracked = checker.clearance(X, kBody, 5.0);
      tracked_min = std::min(tracked_min, tracked);
      bound.set(X, tracked);
      ++computed;
    }
  }
  EXPECT_EQ(tracked_min, exact_min);
  EXPECT_LT(exact_min, 1.0);      // the path does pass close by
  EXPECT_LT(computed, kSteps * 6 / 10);  // and many poses needed no exact clearance (not while it shrinks)
}

// ContactGuard answers exactly as inContact along paths that touch, press against and leave
// obstacles (random walks with small steps and pose jumps), for the body and a thin strip.
TEST(ContactGuard, SameAnswersAsInContactAlongPaths) {
  Rng rng = Rng(21).child("test/contact_guard");
  const World w = scattered(rng, 60, 15.0);
  const ContactChecker checker(w);
  const Footprint strip{0.1, 0.85, 0.95, 0.65};
  for (const Footprint& fp : {kBody, strip}) {
    ContactGuard guard(fp);
    Pose2 X{0, 0, 0};
    int contacts = 0, skipped = 0;
    for (int i = 0; i < 40000; ++i) {
      if (i % 2000 == 0) X = Pose2{rng.uniform(-15, 15), rng.uniform(-15, 15), rng.uniform(-kPi, kPi)};
      const double step = rng.bernoulli(0.1) ? 0.0 : 0.012;  // sometimes standing still
      X = Pose2{X.x_m + step * std::cos(X.yaw_rad), X.y_m + step * std::sin(X.yaw_rad),
                wrapAngle(X.yaw_rad + rng.uniform(-0.05, 0.05))};
      const bool exact = checker.inContact(X, fp);
      const double clearance = checker.clearance(X, fp, 0.5);
      ASSERT_EQ(guard.inContact(checker, X), exact) << i;
      contacts += exact;
      skipped += clearance > 0.05 ? 1 : 0;
    }
    EXPECT_GT(contacts, 200);   // the paths do run into obstacles
    EXPECT_GT(skipped, 20000);  // and spend most of the time clear of them
  }
}

}  // namespace
}  // namespace ibis::world
