#pragma once
// A test world for the control tests, independent of the simulator: flat ground, vertical
// cylinders and axis-aligned boxes (floating ones are overhangs), cast exactly, and the scanner
// and rangefinder readings they give a robot build at a pose.
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "ibis/core/geometry.h"
#include "ibis/core/readings.h"
#include "ibis/core/sensor_specs.h"

namespace ibis::test {

struct Cylinder {
  Vec2 c;
  double r_m, h_m;
};
struct Box {  ///< axis-aligned, floating between z0 and z1 (an overhang when z0 > 0)
  double x0, x1, y0, y1, z0, z1;
};

/// Slab test of a ray against an axis-aligned box (inf: no hit).
inline double castBox(const Vec3& o, const Vec3& d, const Box& b) {
  double t0 = 0.0, t1 = std::numeric_limits<double>::infinity();
  const double lo[3] = {b.x0, b.y0, b.z0}, hi[3] = {b.x1, b.y1, b.z1};
  for (int a = 0; a < 3; ++a) {
    if (std::fabs(d[a]) < 1e-12) {
      if (o[a] < lo[a] || o[a] > hi[a]) return std::numeric_limits<double>::infinity();
      continue;
    }
    double ta = (lo[a] - o[a]) / d[a], tb = (hi[a] - o[a]) / d[a];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  return t0 <= t1 && t0 > 0.0 ? t0 : std::numeric_limits<double>::infinity();
}

/// Nearest hit of the ray (ground, cylinders, boxes) within r_max; inf when none.
inline double castRay(const Vec3& o, const Vec3& d, const std::vector<Cylinder>& cyl, const std::vector<Box>& boxes,
                      double r_max) {
  double best = std::numeric_limits<double>::infinity();
  if (d.z() < -1e-12) best = -o.z() / d.z();
  for (const Cylinder& c : cyl) {
    const double ox = o.x() - c.c.x(), oy = o.y() - c.c.y();
    const double a = d.x() * d.x() + d.y() * d.y(), b = 2 * (ox * d.x() + oy * d.y()),
                 cc = ox * ox + oy * oy - c.r_m * c.r_m;
    const double disc = b * b - 4 * a * cc;
    if (a < 1e-12 || disc < 0) continue;
    const double t = (-b - std::sqrt(disc)) / (2 * a);
    const double z = o.z() + t * d.z();
    if (t > 0 && t < best && z >= 0 && z <= c.h_m) best = t;
  }
  for (const Box& bx : boxes) best = std::min(best, castBox(o, d, bx));
  return best <= r_max ? best : std::numeric_limits<double>::infinity();
}

/// Exact scanner and rangefinder readings of build b at X_WB; no bumper contact.
/// honour_min_range: a rangefinder echo closer than the unit's minimum range is reported as none
/// (as the simulated units do); otherwise every hit is an echo.
inline void sense(const SensorSuiteSpec& b, const Pose2& X_WB, const std::vector<Cylinder>& cyl,
                  const std::vector<Box>& boxes, SensorFrame& f, bool honour_min_range) {
  const auto X_WS = sensorPoseInWorld(X_WB, b.scanner.mount);
  const auto beams = static_cast<std::size_t>(b.scanner.beams);
  f.scan.range_m.resize(beams);
  f.scan.valid.resize(beams);
  for (int i = 0; i < b.scanner.beams; ++i) {
    const double phi = b.scanner.beamAngle(i);
    const Vec3 d = X_WS.linear() * Vec3(std::cos(phi), std::sin(phi), 0.0);
    const double r = castRay(X_WS.translation(), d, cyl, boxes, b.scanner.range_max_m);
    f.scan.valid[static_cast<std::size_t>(i)] = std::isfinite(r) ? 1 : 0;
    f.scan.range_m[static_cast<std::size_t>(i)] = std::isfinite(r) ? r : b.scanner.range_max_m;
  }
  f.ranges.resize(b.rangefinders.size());
  for (std::size_t k = 0; k < b.rangefinders.size(); ++k) {
    const auto X = sensorPoseInWorld(X_WB, b.rangefinders[k].mount);
    const double r = castRay(X.translation(), X.linear() * Vec3::UnitX(), cyl, boxes, b.rangefinders[k].range_max_m);
    f.ranges[k].echo = std::isfinite(r) && (!honour_min_range || r >= b.rangefinders[k].range_min_m);
    f.ranges[k].range_m = f.ranges[k].echo ? r : 0.0;
  }
  f.bumpers.assign(2, BumperReading{});
}

}  // namespace ibis::test
