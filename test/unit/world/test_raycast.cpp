// RayCaster: analytic cases (expected ranges worked out by hand from the geometry) and a
// consistency check of the grid index against (a) a single-cell caster and (b) an independent
// ray-marching reference that only uses point-membership tests.
#include <gtest/gtest.h>

#include <cmath>

#include "ibis/core/rng.h"
#include "ibis/world/raycast.h"

namespace ibis::world {
namespace {

World emptyWorld() {
  World w;
  w.name = "test";
  w.bounds = {-20.0, 20.0, -20.0, 20.0};
  return w;
}

Ray3 ray(double x, double y, double z, double yaw_rad, double elev_rad) {
  return Ray3{Vec3(x, y, z), Vec3(std::cos(elev_rad) * std::cos(yaw_rad), std::cos(elev_rad) * std::sin(yaw_rad),
                                  std::sin(elev_rad))};
}

Box box(double x, double y, double l, double w, double yaw_rad, double h, double z_min = 0.0) {
  Box b;
  b.centre_m = {x, y};
  b.size_m = {l, w};
  b.yaw_rad = yaw_rad;
  b.height_m = h;
  b.z_min_m = z_min;
  return b;
}

TEST(RayCast, DownTiltedRayHitsGroundAtHeightOverSine) {
  const World w = emptyWorld();
  const RayCaster rc(w);
  const RayHit h = rc.cast(ray(0, 0, 0.5, 0.3, -deg2rad(5.0)), 20.0);
  EXPECT_EQ(h.kind, HitKind::Ground);
  EXPECT_NEAR(h.range_m, 0.5 / std::sin(deg2rad(5.0)), 1e-9);  // 5.7369 m
}

TEST(RayCast, GroundWithNonZeroLevelAndBeyondTheBounds) {
  World w = emptyWorld();
  w.ground_z_m = 0.2;
  const RayCaster rc(w);
  // From z = 1.2 at 45 deg down: 1.0 m of drop -> sqrt(2) m.
  EXPECT_NEAR(rc.cast(ray(0, 0, 1.2, 0.0, -kPi / 4), 20.0).range_m, std::sqrt(2.0), 1e-9);
  // The ground is an infinite plane: a ray starting far outside the bounds still hits it.
  const RayHit h = rc.cast(ray(100, 50, 0.7, 1.0, -deg2rad(30.0)), 20.0);
  EXPECT_EQ(h.kind, HitKind::Ground);
  EXPECT_NEAR(h.range_m, 0.5 / std::sin(deg2rad(30.0)), 1e-9);
}

TEST(RayCast, MaxRangeMiss) {
  World w = emptyWorld();
  w.boxes.push_back(box(15, 0, 1, 1, 0, 1));
  const RayCaster rc(w);
  // Ground hit at 5.74 m is beyond max range 5 m.
  RayHit h = rc.cast(ray(0, 0, 0.5, 0.0, -deg2rad(5.0)), 5.0);
  EXPECT_EQ(h.kind, HitKind::None);
  EXPECT_FALSE(h.hit());
  EXPECT_DOUBLE_EQ(h.range_m, 5.0);
  // The box face at 14.5 m is beyond 10 m.
  h = rc.cast(ray(0, 0, 0.5, 0.0, 0.0), 10.0);
  EXPECT_EQ(h.kind, HitKind::None);
  EXPECT_DOUBLE_EQ(h.range_m, 10.0);
  // ... and found with 20 m.
  h = rc.cast(ray(0, 0, 0.5, 0.0, 0.0), 20.0);
  EXPECT_EQ(h.kind, HitKind::Box);
  EXPECT_NEAR(h.range_m, 14.5, 1e-9);
}

TEST(RayCast, HorizontalRayHitsBoxFace) {
  World w = emptyWorld();
  w.boxes.push_back(box(5, 0.6, 1.2, 1.5, 0, 1.0));  // x in [4.4, 5.6], y in [-0.15, 1.35]
  const RayCaster rc(w);
  RayHit h = rc.cast(ray(0, 0, 0.5, 0.0, 0.0), 20.0);
  EXPECT_EQ(h.kind, HitKind::Box);
  EXPECT_EQ(h.index, 0);
  EXPECT_NEAR(h.range_m, 4.4, 1e-9);
  // From the north, going south along x = 5: the face y = 1.35 from y = 4 is 2.65 m away.
  h = rc.cast(ray(5, 4, 0.5, -kPi / 2, 0.0), 20.0);
  EXPECT_NEAR(h.range_m, 2.65, 1e-9);
  // Oblique: along 30 deg from (0, -2): reaches x = 4.4 at y = -2 + 4.4 tan30 = 0.540 (on the face).
  h = rc.cast(ray(0, -2, 0.5, deg2rad(30.0), 0.0), 20.0);
  EXPECT_EQ(h.kind, HitKind::Box);
  EXPECT_NEAR(h.range_m, 4.4 / std::cos(deg2rad(30.0)), 1e-9);
}

TEST(RayCast, RotatedBox) {
  World w = emptyWorld();
  w.boxes.push_back(box(5, 0, 1, 1, kPi / 4, 1.0));  // a diamond: west vertex at x = 5 - sqrt(2)/2
  const RayCaster rc(w);
  EXPECT_NEAR(rc.cast(ray(0, 0, 0.5, 0, 0), 20.0).range_m, 5.0 - std::sqrt(0.5), 1e-9);
  // At y = 0.2 the west-north edge (x - (5 - sqrt(.5)) = y) is at x = 5 - sqrt(.5) + 0.2.
  EXPECT_NEAR(rc.cast(ray(0, 0.2, 0.5, 0, 0), 20.0).range_m, 5.0 - std::sqrt(0.5) + 0.2, 1e-9);
  // At y = 0.75 the diamond (half diagonal 0.707) is missed; the ground is not (horizontal ray).
  EXPECT_EQ(rc.cast(ray(0, 0.75, 0.5, 0, 0), 20.0).kind, HitKind::None);
}

TEST(RayCast, CylinderSideAndTopCap) {
  World w = emptyWorld();
  Cylinder c;
  c.centre_m = {6, 0.3};
  c.radius_m = 0.5;
  c.height_m = 1.0;
  w.cylinders.push_back(c);
  const RayCaster rc(w);
  // Along y = 0: x = 6 - sqrt(0.5^2 - 0.3^2) = 5.6.
  RayHit h = rc.cast(ray(0, 0, 0.5, 0, 0), 20.0);
  EXPECT_EQ(h.kind, HitKind::Cylinder);
  EXPECT_EQ(h.index, 0);
  EXPECT_NEAR(h.range_m, 5.6, 1e-9);
  // Straight down onto the top cap from z = 2.5: 1.5 m.
  h = rc.cast(Ray3{Vec3(6.2, 0.1, 2.5), Vec3(0, 0, -1)}, 20.0);
  EXPECT_EQ(h.kind, HitKind::Cylinder);
  EXPECT_NEAR(h.range_m, 1.5, 1e-9);
  // Down at 45 deg from (4, 0.3, 2): the side x = 5.5 is reached at z = 0.5 (range 1.5 sqrt2).
  h = rc.cast(ray(4, 0.3, 2.0, 0, -kPi / 4), 20.0);
  EXPECT_NEAR(h.range_m, 1.5 * std::sqrt(2.0), 1e-9);
  // From z = 3 at 45 deg the ray passes over the top cap's near edge (z = 2.5 > 1 at x = 5.5) and
  // meets the cap z = 1 at x = 6, inside the disc: range 2 sqrt2.
  h = rc.cast(ray(4, 0.3, 3.0, 0, -kPi / 4), 20.0);
  EXPECT_EQ(h.kind, HitKind::Cylinder);
  EXPECT_NEAR(h.range_m, 2.0 * std::sqrt(2.0), 1e-9);
}

TEST(RayCast, RayAboveBoxPasses) {
  World w = emptyWorld();
  w.boxes.push_back(box(5, 0, 1, 1, 0, 1.0));
  const RayCaster rc(w);
  EXPECT_EQ(rc.cast(ray(0, 0, 1.2, 0, 0), 20.0).kind, HitKind::None);
  // Slightly down-tilted from 1.2 m: at x = 4.5 it is at 1.2 - 4.5 tan(1 deg) = 1.121 > 1; at x = 5.5
  // 1.104 > 1: passes over, then hits the ground at 1.2 / sin(1 deg).
  const RayHit h = rc.cast(ray(0, 0, 1.2, 0, -deg2rad(1.0)), 100.0);
  EXPECT_EQ(h.kind, HitKind::Ground);
  EXPECT_NEAR(h.range_m, 1.2 / std::sin(deg2rad(1.0)), 1e-9);
}

TEST(RayCast, OverhangHitFromBelow) {
  World w = emptyWorld();
  w.boxes.push_back(box(12, 0, 1, 3, 0, 0.3, 0.7));  // x in [11.5, 12.5], z in [0.7, 1.0]
  const RayCaster rc(w);
  // Horizontal at 0.5 m: passes under the bar.
  EXPECT_EQ(rc.cast(ray(0, 0, 0.5, 0, 0), 20.0).kind, HitKind::None);
  // Up-tilted with slope 1/60: z = 0.7 at x = 12 (inside [11.5, 12.5]); at x = 11.5 it is still at
  // 0.692 < 0.7, so the first surface is the bottom face: range = sqrt(12^2 + 0.2^2).
  const RayHit h = rc.cast(ray(0, 0, 0.5, 0, std::atan(1.0 / 60.0)), 20.0);
  EXPECT_EQ(h.kind, HitKind::Box);
  EXPECT_NEAR(h.range_m, std::hypot(12.0, 0.2), 1e-9);
}

TEST(RayCast, HoleWallFloorAndPassOver) {
  World w = emptyWorld();
  Hole hole;
  hole.centre_m = {8, 0};
  hole.size_m = {2, 1};  // x in [7, 9], y in [-0.5, 0.5]
  hole.depth_m = 0.6;
  w.holes.push_back(hole);
  const RayCaster rc(w);
  // Slope 1/15 from z = 0.5 meets the ground at x = 7.5 (inside the pit), then descends another
  // 1.5/15 = 0.1 m by the far wall x = 9 (z = -0.1 > -0.6): hits the wall at sqrt(9^2 + 0.6^2).
  RayHit h = rc.cast(ray(0, 0, 0.5, 0, -std::atan(1.0 / 15.0)), 20.0);
  EXPECT_EQ(h.kind, HitKind::Hole);
  EXPECT_EQ(h.index, 0);
  EXPECT_NEAR(h.range_m, std::hypot(9.0, 0.6), 1e-9);
  // Slope 2 from (7, 0, 0.5): ground at x = 7.25, floor z = -0.6 at x = 7.55 < 9: sqrt(0.55^2 + 1.1^2).
  h = rc.cast(ray(7, 0, 0.5, 0, -std::atan(2.0)), 20.0);
  EXPECT_EQ(h.kind, HitKind::Hole);
  EXPECT_NEAR(h.range_m, std::hypot(0.55, 1.1), 1e-9);
  // Slope 1/10 from z = 0.5 meets the ground at x = 5, before the pit: plain ground.
  h = rc.cast(ray(0, 0, 0.5, 0, -std::atan(0.1)), 20.0);
  EXPECT_EQ(h.kind, HitKind::Ground);
  EXPECT_NEAR(h.range_m, std::hypot(5.0, 0.5), 1e-9);
  // Horizontal over the pit: unaffected, nothing hit.
  EXPECT_EQ(rc.cast(ray(0, 0, 0.5, 0, 0), 20.0).kind, HitKind::None);
  // Towards the side wall: from (8, -3, 0.5) heading north with slope 1/6: ground at y = 0
  // (inside), then z = 0.5 - 3.5/6 = -1/12 at the north wall y = 0.5 (above the floor).
  h = rc.cast(ray(8, -3, 0.5, kPi / 2, -std::atan(1.0 / 6.0)), 20.0);
  EXPECT_EQ(h.kind, HitKind::Hole);
  EXPECT_NEAR(h.range_m, std::hypot(3.5, 3.5 / 6.0), 1e-9);
  // The pit exit is beyond the max range: nothing within range.
  h = rc.cast(ray(0, 0, 0.5, 0, -std::atan(1.0 / 15.0)), 8.0);
  EXPECT_EQ(h.kind, HitKind::None);
}

TEST(RayCast, RotatedHole) {
  World w = emptyWorld();
  Hole hole;
  hole.centre_m = {0, 0};
  hole.size_m = {4, 1};
  hole.yaw_rad = kPi / 2;  // long along W's y: x in [-0.5, 0.5], y in [-2, 2]
  hole.depth_m = 1.0;
  w.holes.push_back(hole);
  const RayCaster rc(w);
  // From (-3, 0, 1) with slope 1/3: ground at x = 0 (inside); the east wall x = 0.5 at z = -1/6.
  const RayHit h = rc.cast(ray(-3, 0, 1.0, 0, -std::atan(1.0 / 3.0)), 20.0);
  EXPECT_EQ(h.kind, HitKind::Hole);
  EXPECT_NEAR(h.range_m, std::hypot(3.5, 1.0 + 0.5 / 3.0), 1e-9);
}

TEST(RayCast, OverlappingHolesMerge) {
  World w = emptyWorld();
  Hole a, b;
  a.centre_m = {1, 0};
  a.size_m = {2, 2};  // x in [0, 2]
  a.depth_m = 0.5;
  b.centre_m = {2.75, 0};
  b.size_m = {2.5, 2};  // x in [1.5, 4]
  b.depth_m = 1.0;
  w.holes = {a, b};
  const RayCaster rc(w);
  // Slope 1/4 from (-1, 0, 0.5): ground at x = 1 (in a only); a's far wall x = 2 at z = -0.25 is
  // inside b, so the ray goes on to b's far wall x = 4 at z = -0.75 (above b's floor at -1).
  RayHit h = rc.cast(ray(-1, 0, 0.5, 0, -std::atan(0.25)), 20.0);
  EXPECT_EQ(h.kind, HitKind::Hole);
  EXPECT_EQ(h.index, 1);
  EXPECT_NEAR(h.range_m, std::hypot(5.0, 1.25), 1e-9);
  // A shallow pit's floor over a deeper pit is open too: a (x in [0, 2]) 0.3 deep, b (x in [1, 4])
  // 1.0 deep. Slope 1/2 from (-0.5, 0, 0.5): ground at x = 0.5 (in a only), a's floor z = -0.3 at
  // x = 1.1 (inside b), b's floor z = -1 at x = 2.5.
  w.holes[0].depth_m = 0.3;
  w.holes[1].centre_m = {2.5, 0};
  w.holes[1].size_m = {3, 2};
  const RayCaster rc2(w);
  h = rc2.cast(ray(-0.5, 0, 0.5, 0, -std::atan(0.5)), 20.0);
  EXPECT_EQ(h.kind, HitKind::Hole);
  EXPECT_EQ(h.index, 1);
  EXPECT_NEAR(h.range_m, std::hypot(3.0, 1.5), 1e-9);
}

TEST(RayCast, ObstacleOutsideTheBoundsIsStillSeen) {
  World w = emptyWorld();
  w.boxes.push_back(box(25, 0, 2, 2, 0, 1.0));  // entirely beyond x_max = 20
  w.boxes.push_back(box(0, 20, 2, 2, 0, 1.0));  // straddles y_max = 20
  const RayCaster rc(w);
  EXPECT_NEAR(rc.cast(ray(0, 0, 0.5, 0, 0), 50.0).range_m, 24.0, 1e-9);
  EXPECT_NEAR(rc.cast(ray(0, 0, 0.5, kPi / 2, 0), 50.0).range_m, 19.0, 1e-9);
  // And from a sensor outside the bounds looking back in.
  EXPECT_NEAR(rc.cast(ray(0, 40, 0.5, -kPi / 2, 0), 50.0).range_m, 19.0, 1e-9);
}

TEST(RayCast, NearestOfSeveralAndLargeObstacleAcrossManyCells) {
  World w = emptyWorld();
  w.boxes.push_back(box(10, 0, 1, 1, 0, 1.0));
  w.boxes.push_back(box(6, 0, 0.5, 10, 0, 1.0));  // a wall across many cells
  Cylinder c;
  c.centre_m = {8, 0};
  c.radius_m = 0.3;
  w.cylinders.push_back(c);
  const RayCaster rc(w, 1.0);
  RayHit h = rc.cast(ray(0, 0, 0.5, 0, 0), 20.0);
  EXPECT_EQ(h.kind, HitKind::Box);
  EXPECT_EQ(h.index, 1);
  EXPECT_NEAR(h.range_m, 5.75, 1e-9);
  // From behind the wall, looking east: the cylinder first.
  h = rc.cast(ray(6.5, 0, 0.5, 0, 0), 20.0);
  EXPECT_EQ(h.kind, HitKind::Cylinder);
  EXPECT_NEAR(h.range_m, 1.2, 1e-9);
  // Looking west from far away along y = 4.9, only the wall's end reaches there.
  h = rc.cast(ray(19, 4.9, 0.5, kPi, 0), 30.0);
  EXPECT_EQ(h.kind, HitKind::Box);
  EXPECT_NEAR(h.range_m, 19 - 6.25, 1e-9);
}

// ---- Consistency: grid vs single cell vs ray marching -----------------------------------------

World randomWorld(Rng& rng, int n) {
  World w = emptyWorld();
  for (int i = 0; i < n; ++i) {
    const double x = rng.uniform(-22, 22), y = rng.uniform(-22, 22);  // some straddle the bounds
    const double u = rng.uniform01();
    if (u < 0.4) {
      w.boxes.push_back(box(x, y, rng.uniform(0.2, 3), rng.uniform(0.2, 3), rng.uniform(-kPi, kPi),
                            rng.uniform(0.3, 2.0), rng.bernoulli(0.2) ? rng.uniform(0.3, 1.2) : 0.0));
    } else if (u < 0.8) {
      Cylinder c;
      c.centre_m = {x, y};
      c.radius_m = rng.uniform(0.1, 1.5);
      c.height_m = rng.uniform(0.3, 2.0);
      c.z_min_m = rng.bernoulli(0.1) ? rng.uniform(0.2, 1.0) : 0.0;
      w.cylinders.push_back(c);
    } else {
      Hole h;
      h.centre_m = {x, y};
      h.size_m = {rng.uniform(0.5, 4), rng.uniform(0.5, 4)};
      h.yaw_rad = rng.uniform(-kPi, kPi);
      h.depth_m = rng.uniform(0.2, 1.5);
      w.holes.push_back(h);
    }
  }
  return w;
}

/// Independent membership test: is the point inside solid matter?
bool solidAt(const World& w, const Vec3& p) {
  for (const Box& b : w.boxes) {
    const double dx = p.x() - b.centre_m.x(), dy = p.y() - b.centre_m.y();
    const double lx = std::cos(b.yaw_rad) * dx + std::sin(b.yaw_rad) * dy;
    const double ly = -std::sin(b.yaw_rad) * dx + std::cos(b.yaw_rad) * dy;
    const double z = p.z() - w.ground_z_m;
    if (std::abs(lx) <= 0.5 * b.size_m.x() && std::abs(ly) <= 0.5 * b.size_m.y() && z >= b.z_min_m &&
        z <= b.z_min_m + b.height_m)
      return true;
  }
  for (const Cylinder& c : w.cylinders) {
    const double z = p.z() - w.ground_z_m;
    if ((p.head<2>() - c.centre_m).norm() <= c.radius_m && z >= c.z_min_m && z <= c.z_min_m + c.height_m)
      return true;
  }
  if (p.z() >= w.ground_z_m) return false;
  for (const Hole& h : w.holes) {
    const double dx = p.x() - h.centre_m.x(), dy = p.y() - h.centre_m.y();
    const double lx = std::cos(h.yaw_rad) * dx + std::sin(h.yaw_rad) * dy;
    const double ly = -std::sin(h.yaw_rad) * dx + std::cos(h.yaw_rad) * dy;
    if (std::abs(lx) < 0.5 * h.size_m.x() && std::abs(ly) < 0.5 * h.size_m.y() && p.z() > w.ground_z_m - h.depth_m)
      return false;  // inside the pit's open volume
  }
  return true;  // below ground
}

/// First solid point along the ray by marching in `step` increments, refined by bisection.
double marchRange(const World& w, const Ray3& r, double max_range, double step) {
  auto at = [&](double t) { return Vec3(r.origin_W + t * r.dir_W); };
  double prev = 0.0;
  for (double t = step; t <= max_range + step; t += step) {
    if (solidAt(w, at(t))) {
      double lo = prev, hi = t;
      for (int k = 0; k < 40; ++k) {
        const double mid = 0.5 * (lo + hi);
        (solidAt(w, at(mid)) ? hi : lo) = mid;
      }
      return hi <= max_range ? hi : max_range;
    }
    prev = t;
  }
  return max_range;
}

TEST(RayCast, GridIndexMatchesSingleCellAndRayMarching) {
  Rng rng = Rng(20240601).child("test/raycast_consistency");
  const World w = randomWorld(rng, 80);
  const RayCaster grid(w, 2.0);
  const RayCaster fine(w, 0.37);    // many cells per obstacle
  const RayCaster single(w, 1.0e4);  // everything in one cell: a linear scan
  const double max_range = 25.0;
  int compared = 0, march_mismatch = 0, kinds_hit[5] = {0, 0, 0, 0, 0};
  for (int i = 0; i < 2000; ++i) {
    Vec3 o;
    do {
      o = Vec3(rng.uniform(-25, 25), rng.uniform(-25, 25), rng.uniform(0.05, 2.5));
    } while (solidAt(w, o));
    const Ray3 r = ray(o.x(), o.y(), o.z(), rng.uniform(-kPi, kPi), rng.uniform(-deg2rad(35), deg2rad(25)));
    const RayHit a = grid.cast(r, max_range), b = single.cast(r, max_range), c = fine.cast(r, max_range);
    ASSERT_EQ(a.kind, b.kind) << "ray " << i;
    ASSERT_EQ(a.index, b.index) << "ray " << i;
    ASSERT_DOUBLE_EQ(a.range_m, b.range_m) << "ray " << i;
    ASSERT_EQ(a.kind, c.kind) << "ray " << i;
    ASSERT_DOUBLE_EQ(a.range_m, c.range_m) << "ray " << i;
    ++kinds_hit[static_cast<int>(a.kind)];
    const double ref = marchRange(w, r, max_range, 0.004);
    ++compared;
    // Marching with 4 mm steps can only miss slivers thinner than a step (grazing rays).
    if (std::abs(ref - a.range_m) > 0.01) ++march_mismatch;
  }
  std::printf("[          ] march mismatches %d; None %d Ground %d Hole %d Box %d Cylinder %d\n", march_mismatch,
              kinds_hit[0], kinds_hit[1], kinds_hit[2], kinds_hit[3], kinds_hit[4]);
  EXPECT_EQ(compared, 2000);
  EXPECT_LE(march_mismatch, 2) << "rays disagreeing with ray marching by > 1 cm";
  // The sample exercised every kind of surface.
  for (int k = 0; k < 5; ++k) EXPECT_GT(kinds_hit[k], 10) << "kind " << k;
}

TEST(RayCast, FanEqualsRayByRay) {
  // castFan finds the solids near the fan once and tests each only against the rays of its bearing
  // cone; the hits must be cast()'s, bit for bit, for scanner-like tilted fans, level radar cones
  // and wide fans, from origins anywhere (inside bounding circles, outside the bounds).
  Rng rng = Rng(77).child("test/raycast_fan");
  const World w = randomWorld(rng, 80);
  const auto grid = makeObstacleGrid(w);
  const RayCaster caster(grid);
  int compared = 0, solid_hits = 0;
  for (int f = 0; f < 400; ++f) {
    const int n = f % 3 == 0 ? 101 : f % 3 == 1 ? 17 : 41;
    const double span = f % 3 == 0 ? deg2rad(100) : f % 3 == 1 ? deg2rad(30) : deg2rad(175);
    const double pitch = f % 3 == 1 ? 0.0 : rng.uniform(-0.1, 0.3);  // positive: down
    std::vector<Vec3> dirs_B;
    for (int i = 0; i < n; ++i) {
      const double a = -0.5 * span + i * span / (n - 1);
      dirs_B.emplace_back(std::cos(pitch) * std::cos(a), std::cos(pitch) * std::sin(a), -std::sin(pitch));
    }
    const auto fan = RayFan::make(dirs_B);
    ASSERT_TRUE(fan);
    const Pose2 X{rng.uniform(-24, 24), rng.uniform(-24, 24), rng.uniform(-kPi, kPi)};
    const Vec3 o(X.x_m, X.y_m, rng.uniform(0.1, 1.5));
    const double c = std::cos(X.yaw_rad), s = std::sin(X.yaw_rad);
    std::vector<Ray3> rays;
    for (const Vec3& d : dirs_B) rays.push_back({o, Vec3(c * d.x() - s * d.y(), s * d.x() + c * d.y(), d.z())});
    const double max_range = rng.uniform(5.0, 30.0);
    std::vector<RayHit> hits;
    caster.castFan(*fan, X.yaw_rad, rays, max_range, hits);
    ASSERT_EQ(hits.size(), rays.size());
    for (std::size_t i = 0; i < rays.size(); ++i) {
      const RayHit one = caster.cast(rays[i], max_range);
      ASSERT_EQ(hits[i].kind, one.kind) << "fan " << f << " ray " << i;
      ASSERT_EQ(hits[i].index, one.index) << "fan " << f << " ray " << i;
      ASSERT_EQ(hits[i].range_m, one.range_m) << "fan " << f << " ray " << i;
      solid_hits += one.kind == HitKind::Box || one.kind == HitKind::Cylinder;
      ++compared;
    }
  }
  EXPECT_EQ(compared, 134 * 101 + 133 * (17 + 41));  // 134 scanner, 133 radar, 133 wide fans
  EXPECT_GT(solid_hits, 1000);                      // not vacuous: many rays end on solids
}

TEST(RayCast, FanNeedsBearingsTurningLessThanHalfATurn) {
  auto dir = [](double a) { return Vec3(std::cos(a), std::sin(a), -0.05); };
  EXPECT_TRUE(RayFan::make({dir(-1.0), dir(0.0), dir(1.0)}));
  EXPECT_FALSE(RayFan::make({dir(1.0), dir(0.0), dir(-1.0)}));  // clockwise
  EXPECT_FALSE(RayFan::make({dir(-1.6), dir(1.6)}));            // more than 180 deg
  EXPECT_FALSE(RayFan::make({dir(0.0), Vec3(0.0, 0.0, -1.0)}));  // vertical: no bearing
  EXPECT_FALSE(RayFan::make({}));
}

TEST(ObstacleGrid, OneGridServesTheCasterAndTheContactChecker) {
  // The ids run boxes, cylinders, holes; solids and holes are separate layers, and a caster and
  // a contact checker built on one shared grid answer as those that build their own.
  World w = emptyWorld();
  w.boxes.push_back(box(5, 0, 1, 1, 0.3, 1));
  w.boxes.push_back(box(-5, 3, 2, 1, 0.0, 1));
  w.cylinders.push_back({"c", {0.0, 6.0}, 0.5, 0.0, 1.0});
  Hole h;
  h.centre_m = {0.0, -6.0};
  w.holes.push_back(h);
  const auto grid = makeObstacleGrid(w);
  EXPECT_EQ(grid->size(), 4u);
  EXPECT_EQ(grid->kind(1), ObstacleGrid::Kind::Box);
  EXPECT_EQ(grid->kind(2), ObstacleGrid::Kind::Cylinder);
  EXPECT_EQ(grid->kind(3), ObstacleGrid::Kind::Hole);
  EXPECT_EQ(grid->indexOf(3), 0u);
  const std::size_t cell = static_cast<std::size_t>(grid->index().cellAt(0.0, -6.0));
  EXPECT_EQ(grid->index().end(cell, ObstacleGrid::kSolids) - grid->index().begin(cell, ObstacleGrid::kSolids), 0);
  ASSERT_EQ(grid->index().end(cell, ObstacleGrid::kHoles) - grid->index().begin(cell, ObstacleGrid::kHoles), 1);
  EXPECT_EQ(*grid->index().begin(cell, ObstacleGrid::kHoles), 3u);
  const RayCaster shared(grid), own(w);
  EXPECT_EQ(shared.grid(), grid);
  const RayHit a = shared.cast(ray(0, 0, 0.5, 0.0, 0.0), 20.0), b = own.cast(ray(0, 0, 0.5, 0.0, 0.0), 20.0);
  EXPECT_EQ(a.kind, HitKind::Box);
  EXPECT_EQ(a.range_m, b.range_m);
  // Straight down into the hole at (0, -6) (layer 1 of the shared grid): the pit floor.
  EXPECT_EQ(shared.cast(Ray3{Vec3(0, -6, 1), Vec3(0, 0, -1)}, 5.0).kind, HitKind::Hole);
}

}  // namespace
}  // namespace ibis::world
