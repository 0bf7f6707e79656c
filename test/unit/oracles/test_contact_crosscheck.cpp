// world::ContactChecker against Bullet's btCollisionWorld::contactTest (box footprint over
// [0, 0.95] m, btBoxShape boxes and overhangs, btCylinderShapeZ cylinders, zero margins) and
// against an exact signed 2D distance written here independently (separating axes for overlap,
// vertex-to-polygon distances when apart). Poses whose exact clearance is within 2 mm of zero are
// skipped: Bullet's contact generation is not exact at touching.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>

#include "ibis/core/rng.h"
#include "support/bullet_world.h"
#include "ibis/world/contact.h"
#include "ibis/world/world.h"
#include "support/random_world.h"

namespace ibis::testing {
namespace {

using Rect = std::array<Vec2, 4>;  // counter-clockwise corners

Rect rect(const Vec2& c, const Vec2& size, double yaw) {
  const Pose2 X{c.x(), c.y(), yaw};
  const double hx = 0.5 * size.x(), hy = 0.5 * size.y();
  return {X.transformPoint({-hx, -hy}), X.transformPoint({hx, -hy}), X.transformPoint({hx, hy}),
          X.transformPoint({-hx, hy})};
}

double pointSegment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (a + t * ab - p).norm();
}

// Signed distance from p to the rectangle (negative inside).
double pointRectSigned(const Vec2& p, const Vec2& c, const Vec2& size, double yaw) {
  const Vec2 q = Pose2{c.x(), c.y(), yaw}.inverseTransformPoint(p);
  const double dx = std::abs(q.x()) - 0.5 * size.x(), dy = std::abs(q.y()) - 0.5 * size.y();
  if (dx <= 0 && dy <= 0) return std::max(dx, dy);
  return std::hypot(std::max(dx, 0.0), std::max(dy, 0.0));
}

// Signed distance between two rectangles: the SAT penetration depth (negative) when they
// overlap, the smallest vertex-to-edge distance when apart.
double rectRectSigned(const Rect& A, const Rect& B) {
  double min_overlap = std::numeric_limits<double>::infinity();
  bool separated = false;
  for (const Rect* R : {&A, &B})
    for (int i = 0; i < 2; ++i) {
      const Vec2 e = (*R)[i + 1] - (*R)[i];
      const Vec2 n = Vec2(-e.y(), e.x()).normalized();
      double a0 = 1e300, a1 = -1e300, b0 = 1e300, b1 = -1e300;
      for (const auto& p : A) a0 = std::min(a0, p.dot(n)), a1 = std::max(a1, p.dot(n));
      for (const auto& p : B) b0 = std::min(b0, p.dot(n)), b1 = std::max(b1, p.dot(n));
      const double overlap = std::min(a1, b1) - std::max(a0, b0);
      if (overlap < 0) separated = true;
      min_overlap = std::min(min_overlap, overlap);
    }
  if (!separated) return -min_overlap;
  double d = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      d = std::min(d, pointSegment(A[i], B[j], B[(j + 1) % 4]));
      d = std::min(d, pointSegment(B[i], A[j], A[(j + 1) % 4]));
    }
  return d;
}

// Exact signed clearance of the footprint at X_WB to the obstacles whose z range overlaps the body.
double exactSignedClearance(const world::World& w, const Pose2& X, const Footprint& fp) {
  const Vec2 c = X.transformPoint({fp.x_offset_m, 0.0});
  const Rect F = rect(c, {fp.length_m, fp.width_m}, X.yaw_rad);
  double d = std::numeric_limits<double>::infinity();
  auto relevant = [&](double z_min, double h) { return z_min <= fp.height_m && z_min + h >= 0.0; };
  for (const auto& b : w.boxes)
    if (relevant(b.z_min_m, b.height_m)) d = std::min(d, rectRectSigned(F, rect(b.centre_m, b.size_m, b.yaw_rad)));
  for (const auto& cy : w.cylinders)
    if (relevant(cy.z_min_m, cy.height_m))
      d = std::min(d, pointRectSigned(cy.centre_m, c, {fp.length_m, fp.width_m}, X.yaw_rad) - cy.radius_m);
  return d;
}

struct Tally {
  int poses{0}, contact{0}, free{0}, skipped{0}, mismatches{0};
};

Tally crossCheck(const world::World& w, int n, std::uint64_t seed) {
  const world::ContactChecker cc(w);
  const BulletWorld bullet(w, /*with_ground=*/false);  // the body rests on the ground
  const Footprint fp;  // IBIS: 1.3 x 0.85 x 0.95 m
  Rng rng(seed);
  Tally t;
  const std::size_t n_obs = w.boxes.size() + w.cylinders.size();
  while (t.poses < n) {
    // a pose near a random obstacle: within its half-diagonal + 1.2 m of its centre
    const std::size_t k = static_cast<std::size_t>(rng.uniform01() * n_obs);
    Vec2 centre;
    double reach;
    if (k < w.boxes.size()) {
      centre = w.boxes[k].centre_m;
      reach = 0.5 * w.boxes[k].size_m.norm() + 1.2;
    } else {
      centre = w.cylinders[k - w.boxes.size()].centre_m;
      reach = w.cylinders[k - w.boxes.size()].radius_m + 1.2;
    }
    const Pose2 X{centre.x() + rng.uniform(-reach, reach), centre.y() + rng.uniform(-reach, reach),
                  rng.uniform(-kPi, kPi)};
    const double exact = exactSignedClearance(w, X, fp);
    if (std::abs(exact) < 2e-3) {
      ++t.skipped;
      continue;
    }
    ++t.poses;
    const bool truth = exact < 0.0;
    (truth ? t.contact : t.free)++;
    const bool ibis = cc.inContact(X, fp);
    const bool bt = bullet.inContact(X, fp);
    if (ibis != bt || ibis != truth) ++t.mismatches;
    EXPECT_EQ(ibis, bt) << w.name << " pose (" << X.x_m << ", " << X.y_m << ", " << X.yaw_rad
                        << "): ContactChecker " << ibis << " vs Bullet contactTest " << bt
                        << " (exact signed clearance " << exact << ")";
    EXPECT_EQ(ibis, truth) << w.name << " pose (" << X.x_m << ", " << X.y_m << ", " << X.yaw_rad
                           << "): ContactChecker " << ibis << " vs exact signed clearance " << exact;
    if (!truth) {
      EXPECT_NEAR(cc.clearance(X, fp), std::min(exact, 20.0), 1e-6)
          << w.name << " pose (" << X.x_m << ", " << X.y_m << ", " << X.yaw_rad << ")";
    }
    if (t.mismatches > 10) break;
  }
  return t;
}

TEST(ContactCrossCheck, PaperWorldAgreesWithBulletContactTest) {
  const auto w = world::loadWorld(std::string(IBIS_SOURCE_DIR) + "/maps/paper.yaml");
  ASSERT_TRUE(w.holes.empty());
  const auto t = crossCheck(w, 2000, 21);
  EXPECT_EQ(t.mismatches, 0);
  EXPECT_GT(t.contact, 400);
  EXPECT_GT(t.free, 400);
}

TEST(ContactCrossCheck, RandomWorldsAgreeWithBulletContactTest) {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const auto w = testing::randomWorld(seed);
    const auto t = crossCheck(w, 2000, 200 + seed);
    EXPECT_EQ(t.mismatches, 0) << w.name;
    EXPECT_GT(t.contact, 400) << w.name;
    EXPECT_GT(t.free, 400) << w.name;
  }
}

// The oracle on a hand case: a 1 x 1 box at (2, 0); the 1.3 m long footprint at x reaches
// x + 0.65, so it touches the box face (x = 1.5) for x >= 0.85.
TEST(ContactCrossCheck, BulletOracleOnHandCase) {
  world::World w;
  world::Box b;
  b.centre_m = {2.0, 0.0};
  w.boxes.push_back(b);
  const BulletWorld bullet(w, false);
  const Footprint fp;
  EXPECT_FALSE(bullet.inContact({0.84, 0.0, 0.0}, fp));
  EXPECT_TRUE(bullet.inContact({0.86, 0.0, 0.0}, fp));
  // an overhang above the robot's top (0.95 m) is no contact; one at 0.9 m is
  w.boxes[0].z_min_m = 1.0;
  EXPECT_FALSE(BulletWorld(w, false).inContact({2.0, 0.0, 0.0}, fp));
  w.boxes[0].z_min_m = 0.9;
  EXPECT_TRUE(BulletWorld(w, false).inContact({2.0, 0.0, 0.0}, fp));
}

}  // namespace
}  // namespace ibis::testing
