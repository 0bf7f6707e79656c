// The requirement: exact 3D ray casting (world::RayCaster) cross-checked against MRPT's
// COpenGLScene::traceRay on random rays, agreeing within 1 mm -- hits and misses alike (a miss is
// no surface within the max range, reported as max range by both). Hole-free worlds only: the
// MRPT oracle models no pits. (Bullet's rayTest is no 1 mm oracle: its GJK convex cast is off by
// up to centimetres on cylinders and boxes, so it only serves as the speed baseline.)
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "ibis/core/rng.h"
#include "ibis/interop/scene.h"
#include "ibis/world/raycast.h"
#include "ibis/world/world.h"
#include "support/random_world.h"

namespace ibis::interop {
namespace {

constexpr double kTol_m = 1e-3;
constexpr double kMaxRange_m = 40.0;

struct Tally {
  int rays{0}, hits{0}, ground{0}, solids{0}, disagreements{0};
};

// Casts n random rays: origins 0.1-2 m above ground inside the bounds and outside every solid.
// Directions: every 8th uniform on the sphere (steep up/down too); of the rest, half aim at a
// random point in a random solid's bounding volume (so solids, edges and caps get hit often),
// half have uniform azimuth and elevation uniform in [-60, +40] deg.
Tally crossCheck(const world::World& w, int n, std::uint64_t seed) {
  const world::RayCaster ibis_rc(w);
  const MrptSceneRayCaster mrpt_rc(w);
  Rng rng(seed);
  Tally t;
  while (t.rays < n) {
    const Vec3 o(rng.uniform(w.bounds.x_min_m, w.bounds.x_max_m), rng.uniform(w.bounds.y_min_m, w.bounds.y_max_m),
                 w.ground_z_m + rng.uniform(0.1, 2.0));
    // inside or within 1 mm of a solid: the casters legitimately differ (ibis reports 0)
    if (testing::insideSolid(w, o, 1e-3)) continue;
    Vec3 d;
    if (t.rays % 8 == 7) {
      const double z = rng.uniform(-1.0, 1.0), a = rng.uniform(-kPi, kPi);
      d = {std::sqrt(1 - z * z) * std::cos(a), std::sqrt(1 - z * z) * std::sin(a), z};
    } else if (rng.bernoulli(0.5) && !(w.boxes.empty() && w.cylinders.empty())) {
      const std::size_t k = static_cast<std::size_t>(rng.uniform01() * (w.boxes.size() + w.cylinders.size()));
      Vec3 target;
      if (k < w.boxes.size()) {
        const auto& b = w.boxes[k];
        const double r = 0.5 * b.size_m.norm();
        target = {b.centre_m.x() + rng.uniform(-r, r), b.centre_m.y() + rng.uniform(-r, r),
                  w.ground_z_m + b.z_min_m + rng.uniform(-0.1, b.height_m + 0.1)};
      } else {
        const auto& c = w.cylinders[k - w.boxes.size()];
        target = {c.centre_m.x() + rng.uniform(-c.radius_m, c.radius_m),
                  c.centre_m.y() + rng.uniform(-c.radius_m, c.radius_m),
                  w.ground_z_m + c.z_min_m + rng.uniform(-0.1, c.height_m + 0.1)};
      }
      d = target - o;
      if (d.norm() < 1e-6) continue;
      d.normalize();
    } else {
      const double el = deg2rad(rng.uniform(-60.0, 40.0)), az = rng.uniform(-kPi, kPi);
      d = {std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el)};
    }
    ++t.rays;
    const Ray3 ray{o, d};
    const auto hit = ibis_rc.cast(ray, kMaxRange_m);
    const double r_ibis = hit.range_m;
    const double r_mrpt = mrpt_rc.cast(ray, kMaxRange_m);
    if (hit.hit()) {
      ++t.hits;
      (hit.kind == world::HitKind::Ground ? t.ground : t.solids)++;
    } else {
      EXPECT_DOUBLE_EQ(r_ibis, kMaxRange_m) << "a miss must report the max range";
    }
    const bool ok = std::abs(r_ibis - r_mrpt) <= kTol_m;
    if (!ok) ++t.disagreements;
    EXPECT_TRUE(ok) << w.name << " ray " << t.rays << " o=(" << o.transpose() << ") d=(" << d.transpose()
                    << "): ibis " << r_ibis << " (kind " << static_cast<int>(hit.kind) << ", index " << hit.index
                    << ") vs MRPT traceRay " << r_mrpt;
    if (t.disagreements > 10) break;  // enough to diagnose
  }
  return t;
}

TEST(RaycastCrossCheck, PaperWorldAgreesWithMrptTraceRay) {
  const auto w = world::loadWorld(std::string(IBIS_SOURCE_DIR) + "/maps/paper.yaml");
  ASSERT_TRUE(w.holes.empty()) << "the MRPT oracle has no holes";
  const auto t = crossCheck(w, 2000, 11);
  EXPECT_EQ(t.disagreements, 0);
  // the check must exercise both surfaces and misses, not only one kind
  EXPECT_GT(t.ground, 200);
  EXPECT_GT(t.solids, 500);
  EXPECT_GT(t.rays - t.hits, 100);
}

TEST(RaycastCrossCheck, RandomWorldsWithRotatedBoxesCylindersOverhangsAgree) {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const auto w = testing::randomWorld(seed);
    const auto t = crossCheck(w, 2000, 100 + seed);
    EXPECT_EQ(t.disagreements, 0) << w.name;
    EXPECT_GT(t.solids, 300) << w.name;
    EXPECT_GT(t.ground, 300) << w.name;
  }
}

// The ray-pose convention of the oracle itself, on a hand-computable case: a ray tilted down
// by 20 deg from 0.3 m meets the ground at 0.3 / sin(20 deg) (docs/library-notes.md#traceray).
TEST(RaycastCrossCheck, OracleConventionOnKnownGroundHit) {
  world::World w;
  const MrptSceneRayCaster mrpt_rc(w);
  const world::RayCaster ibis_rc(w);
  const double p = deg2rad(20.0);
  const Ray3 ray{{0, 0, 0.3}, {std::cos(p) * std::cos(0.4), std::cos(p) * std::sin(0.4), -std::sin(p)}};
  EXPECT_NEAR(mrpt_rc.cast(ray, 10.0), 0.3 / std::sin(p), 1e-9);
  EXPECT_NEAR(ibis_rc.cast(ray, 10.0).range_m, 0.3 / std::sin(p), 1e-9);
}

}  // namespace
}  // namespace ibis::interop
