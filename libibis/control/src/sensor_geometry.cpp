#include "ibis/control/sensor_geometry.h"

#include <cmath>

namespace ibis::control {

RayGeometry rayGeometry(const MountPose& mount, double in_plane_rad) {
  const Vec3 d_B = mount.rotation() * Vec3(std::cos(in_plane_rad), std::sin(in_plane_rad), 0.0);
  RayGeometry g;
  g.origin_B = Vec2(mount.x_m, mount.y_m);
  const double h = std::hypot(d_B.x(), d_B.y());
  g.horizontal_per_m = h;
  g.dir_B = h > 1e-12 ? Vec2(d_B.x() / h, d_B.y() / h) : Vec2(1.0, 0.0);
  g.yaw_B_rad = std::atan2(g.dir_B.y(), g.dir_B.x());
  g.vertical_per_m = d_B.z();
  g.mount_height_m = mount.z_m;
  g.ground_range_m = (d_B.z() < -1e-12 && mount.z_m > 0.0) ? mount.z_m / -d_B.z() : kNoGround;
  return g;
}

ScannerGeometry::ScannerGeometry(const ScannerSpec& spec) : spec_(spec) {
  IBIS_CHECK(spec.beams >= 2, "scanner needs at least 2 beams");
  rays_.reserve(static_cast<std::size_t>(spec.beams));
  for (int i = 0; i < spec.beams; ++i) rays_.push_back(rayGeometry(spec.mount, spec.beamAngle(i)));
}

bool ScannerGeometry::isObstacle(int i, double range_m, bool valid, double tol_m) const {
  if (!valid || !(range_m > spec_.range_min_m) || range_m > spec_.range_max_m) return false;
  return range_m < rays_[static_cast<std::size_t>(i)].ground_range_m - tol_m;
}

const char* toString(HazardKind k) {
  switch (k) {
    case HazardKind::None: return "none";
    case HazardKind::Convex: return "convex";
    case HazardKind::Concave: return "concave";
    case HazardKind::Overhang: return "overhang";
  }
  return "?";
}

RangefinderGeometry::RangefinderGeometry(const RangefinderSpec& spec)
    : spec_(spec), ray_(rayGeometry(spec.mount, 0.0)) {}

bool RangefinderGeometry::expectsGround(double tol_m) const {
  return ray_.ground_range_m >= spec_.range_min_m && ray_.ground_range_m <= spec_.range_max_m - tol_m;
}

RangeHazard RangefinderGeometry::classify(const RangeReading& r, const RangeClassifyParams& p) const {
  RangeHazard h;
  const bool ground = expectsGround(p.ground_tolerance_m);
  auto at = [&](HazardKind k, double range) {
    h.kind = k;
    h.horizontal_m = range * ray_.horizontal_per_m;
    h.point_B = ray_.pointB(range);
    return h;
  };
  if (!r.echo) return ground ? at(HazardKind::Concave, ray_.ground_range_m) : h;
  if (!(r.range_m >= spec_.range_min_m) || r.range_m > spec_.range_max_m) return h;  // out of envelope
  if (upTilted())
    return ray_.heightAt(r.range_m) < p.overhang_clearance_height_m ? at(HazardKind::Overhang, r.range_m) : h;
  if (ground) {
    if (r.range_m < ray_.ground_range_m - p.ground_tolerance_m) return at(HazardKind::Convex, r.range_m);
    if (r.range_m > ray_.ground_range_m + p.ground_tolerance_m) return at(HazardKind::Concave, ray_.ground_range_m);
    return h;  // the flat ground
  }
  // Ground not reliably within range (level unit, or d_g near range_max): an echo near d_g is
  // still the ground, anything shorter an obstacle.
  if (r.range_m >= ray_.ground_range_m - p.ground_tolerance_m) return h;
  return at(HazardKind::Convex, r.range_m);
}

}  // namespace ibis::control
