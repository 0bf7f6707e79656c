#pragma once
// Private to the worldgen module: a world under construction, every number rounded as it will be
// written (centimetres, 0.1 deg), so that the world checked is the world in the file.
#include <cmath>
#include <string>

#include "ibis/core/rng.h"
#include "ibis/world/world.h"

namespace ibis::worldgen::detail {

/// Rounds to the centimetre; k / 100 is the double nearest to the decimal "k/100" that is written
/// and read back, so the round trip is exact.
inline double cm(double v) { return std::round(v * 100.0) / 100.0; }
/// Rounds an angle in degrees to 0.1 deg (same argument).
inline double deci(double v) { return std::round(v * 10.0) / 10.0; }

struct Builder {
  world::World w;
  int count{0};
  std::string nextName(const char* prefix) { return std::string(prefix) + std::to_string(++count); }

  void box(double x, double y, double length, double width, double yaw_deg, double height = 1.0, double z_min = 0.0) {
    world::Box b;
    b.name = nextName(z_min > 0.0 ? "overhang" : "box");
    b.centre_m = Vec2(cm(x), cm(y));
    b.size_m = Vec2(cm(length), cm(width));
    b.yaw_rad = deg2rad(deci(yaw_deg));
    b.height_m = cm(height);
    b.z_min_m = cm(z_min);
    w.boxes.push_back(b);
  }
  /// An axis-aligned box from its corner coordinates.
  void boxSpan(double x0, double x1, double y0, double y1, double height = 1.2) {
    box(0.5 * (x0 + x1), 0.5 * (y0 + y1), std::abs(x1 - x0), std::abs(y1 - y0), 0.0, height);
  }
  void cylinder(double x, double y, double r, double height = 1.0) {
    world::Cylinder c;
    c.name = nextName("cylinder");
    c.centre_m = Vec2(cm(x), cm(y));
    c.radius_m = cm(r);
    c.height_m = cm(height);
    w.cylinders.push_back(c);
  }
  void hole(double x, double y, double length, double width, double yaw_deg, double depth) {
    world::Hole h;
    h.name = nextName("ditch");
    h.centre_m = Vec2(cm(x), cm(y));
    h.size_m = Vec2(cm(length), cm(width));
    h.yaw_rad = deg2rad(deci(yaw_deg));
    h.depth_m = cm(depth);
    w.holes.push_back(h);
  }
  void bounds(double x0, double x1, double y0, double y1) {
    w.bounds = world::Bounds{cm(x0), cm(x1), cm(y0), cm(y1)};
  }
  void scenario(double sx, double sy, double syaw_deg, double gx, double gy) {
    double yaw_deg = deci(syaw_deg);
    while (yaw_deg > 180.0) yaw_deg -= 360.0;
    while (yaw_deg <= -180.0) yaw_deg += 360.0;
    w.start = Pose2{cm(sx), cm(sy), deg2rad(yaw_deg)};
    w.goal_m = Vec2(cm(gx), cm(gy));
  }
};

}  // namespace ibis::worldgen::detail
