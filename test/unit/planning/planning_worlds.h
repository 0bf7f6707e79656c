#pragma once
// Small worlds for the planning tests.
#include <string>

#include "ibis/core/rng.h"
#include "ibis/planning/clearance.h"
#include "ibis/world/world.h"

namespace ibis::planning::testing {

inline world::World emptyWorld(double half_x = 15.0, double half_y = 10.0) {
  world::World w;
  w.name = "test";
  w.bounds = {-half_x, half_x, -half_y, half_y};
  return w;
}

inline world::Box box(const std::string& name, double x, double y, double length, double width, double yaw = 0.0,
                      double z_min = 0.0, double height = 1.0) {
  world::Box b;
  b.name = name;
  b.centre_m = {x, y};
  b.size_m = {length, width};
  b.yaw_rad = yaw;
  b.z_min_m = z_min;
  b.height_m = height;
  return b;
}

inline world::Cylinder cylinder(const std::string& name, double x, double y, double radius) {
  world::Cylinder c;
  c.name = name;
  c.centre_m = {x, y};
  c.radius_m = radius;
  c.height_m = 1.0;
  return c;
}

/// 30 x 20 m with rotated boxes and cylinders; start (-13, 0) and goal (13, 0) kept clear.
inline world::World randomPlanningWorld(std::uint64_t seed, int boxes = 8, int cylinders = 6) {
  Rng rng(seed);
  world::World w = emptyWorld();
  w.name = "random" + std::to_string(seed);
  const Vec2 start(-13.0, 0.0), goal(13.0, 0.0);
  auto clearOf = [&](const Vec2& c, double extent) {
    return (c - start).norm() > extent + 1.5 && (c - goal).norm() > extent + 1.5;
  };
  while (static_cast<int>(w.boxes.size()) < boxes) {
    const Vec2 c(rng.uniform(-10.0, 10.0), rng.uniform(-7.0, 7.0));
    const double l = rng.uniform(0.4, 3.0), wd = rng.uniform(0.4, 2.0);
    if (!clearOf(c, 0.5 * std::hypot(l, wd))) continue;
    w.boxes.push_back(box("b" + std::to_string(w.boxes.size()), c.x(), c.y(), l, wd, rng.uniform(-kPi, kPi)));
  }
  while (static_cast<int>(w.cylinders.size()) < cylinders) {
    const Vec2 c(rng.uniform(-10.0, 10.0), rng.uniform(-7.0, 7.0));
    const double r = rng.uniform(0.2, 1.0);
    if (!clearOf(c, r)) continue;
    w.cylinders.push_back(cylinder("c" + std::to_string(w.cylinders.size()), c.x(), c.y(), r));
  }
  w.start = {start.x(), start.y(), 0.0};
  w.goal_m = goal;
  return w;
}

}  // namespace ibis::planning::testing
