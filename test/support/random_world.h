#pragma once
// Random hole-free worlds for the cross-check tests, plus an independent point-in-solid test.
#include <cmath>
#include <string>

#include "ibis/core/rng.h"
#include "ibis/world/world.h"

namespace ibis::testing {

/// 20 x 16 m: rotated boxes, cylinders (some floating) and overhangs. Overhang bottoms avoid
/// [0.85, 1.05] m so no footprint (0.95 m tall) grazes one vertically.
inline world::World randomWorld(std::uint64_t seed) {
  Rng rng(seed);
  world::World w;
  w.name = "random" + std::to_string(seed);
  w.bounds = {-10.0, 10.0, -8.0, 8.0};
  auto pos = [&] { return Vec2(rng.uniform(-9.0, 9.0), rng.uniform(-7.0, 7.0)); };
  for (int i = 0; i < 14; ++i) {
    world::Box b;
    b.name = "box" + std::to_string(i);
    b.centre_m = pos();
    b.size_m = {rng.uniform(0.3, 2.5), rng.uniform(0.3, 2.0)};
    b.yaw_rad = rng.uniform(-kPi, kPi);
    b.height_m = rng.uniform(0.2, 2.0);
    w.boxes.push_back(b);
  }
  for (int i = 0; i < 5; ++i) {
    world::Box b;
    b.name = "overhang" + std::to_string(i);
    b.centre_m = pos();
    b.size_m = {rng.uniform(0.5, 3.0), rng.uniform(0.5, 2.0)};
    b.yaw_rad = rng.uniform(-kPi, kPi);
    b.z_min_m = (i % 2 == 0) ? rng.uniform(0.3, 0.8) : rng.uniform(1.1, 2.0);
    b.height_m = rng.uniform(0.1, 0.8);
    w.boxes.push_back(b);
  }
  for (int i = 0; i < 10; ++i) {
    world::Cylinder c;
    c.name = "cyl" + std::to_string(i);
    c.centre_m = pos();
    c.radius_m = rng.uniform(0.1, 1.0);
    c.z_min_m = (i % 5 == 4) ? rng.uniform(1.1, 1.5) : 0.0;  // a few floating ones
    c.height_m = rng.uniform(0.2, 2.0);
    w.cylinders.push_back(c);
  }
  w.start = {-9.5, 0.0, 0.0};
  w.goal_m = {9.5, 0.0};
  return w;
}

/// True when p lies inside (or on) a box or cylinder of w (3D, with z ranges).
inline bool insideSolid(const world::World& w, const Vec3& p, double margin_m = 0.0) {
  const double z = p.z() - w.ground_z_m;
  for (const auto& b : w.boxes) {
    if (z < b.z_min_m - margin_m || z > b.z_min_m + b.height_m + margin_m) continue;
    const Pose2 X{b.centre_m.x(), b.centre_m.y(), b.yaw_rad};
    const Vec2 q = X.inverseTransformPoint({p.x(), p.y()});
    if (std::abs(q.x()) <= 0.5 * b.size_m.x() + margin_m && std::abs(q.y()) <= 0.5 * b.size_m.y() + margin_m)
      return true;
  }
  for (const auto& c : w.cylinders) {
    if (z < c.z_min_m - margin_m || z > c.z_min_m + c.height_m + margin_m) continue;
    if ((Vec2(p.x(), p.y()) - c.centre_m).norm() <= c.radius_m + margin_m) return true;
  }
  return false;
}

}  // namespace ibis::testing
