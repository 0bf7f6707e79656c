// Exact ray casting against the ground plane, its pits and the solid primitives.
//
// Surfaces:
//  - ground: the infinite plane z = ground_z_m (it continues beyond the bounds);
//  - hole: where the ray meets the ground inside a hole's rectangle it falls into the pit, an
//    open-top box [rect] x [ground - depth, ground]; the hit is where the ray leaves that volume
//    (far wall or floor). Sensors are above ground, so a ray can only enter a pit through its top;
//    a ray that stays above ground over a pit is unaffected. Overlapping holes merge: a ray leaving
//    one pit through a wall or floor that lies inside another (deeper) pit carries on in that one.
//  - box: oriented box with a z range, slab method in the box frame;
//  - cylinder: vertical cylinder with a z range (side quadratic intersected with the cap slab).
// A ray starting inside a solid hits it at range 0.
//
// Speed: the world's ObstacleGrid lists each obstacle in every cell its 2D bounding box covers;
// cast() walks the cells under the ray's xy projection (Amanatides & Woo DDA) only up to
// min(max range, ground hit), tests each solid once (visit stamp), and stops as soon as the best
// hit lies before the current cell's exit. castFan() finds the solids near a fan once and tests
// each against the rays of its bearing cone only. Both make exactly cast()'s per-ray tests, in
// another order: the nearest hit is the same (a tie between two solids at one range, which
// has measure zero, may name either). No allocation per ray.
#include "ibis/world/raycast.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "geom2d.h"
#include "ibis/core/error.h"

namespace ibis::world {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kTinyDir = 1e-12;  // direction components below this are treated as parallel

using detail::clipToSlab;

/// Entry distance of the ray into an interval [t_lo, t_hi] of "inside" parameters, or inf.
inline double entry(double t_lo, double t_hi) {
  if (t_hi < 0.0) return kInf;
  return t_lo > 0.0 ? t_lo : 0.0;
}

}  // namespace

std::optional<RayFan> RayFan::make(const std::vector<Vec3>& dirs_B) {
  if (dirs_B.empty()) return std::nullopt;
  RayFan fan;
  for (const Vec3& d : dirs_B)
    if (std::hypot(d.x(), d.y()) < 1e-9) return std::nullopt;  // vertical: no bearing
  fan.first_bearing_rad_ = std::atan2(dirs_B[0].y(), dirs_B[0].x());
  for (const Vec3& d : dirs_B) {
    double rel = std::atan2(d.y(), d.x()) - fan.first_bearing_rad_;
    if (rel < 0.0) rel += 2.0 * kPi;
    if (rel >= 2.0 * kPi) rel -= 2.0 * kPi;
    if (rel >= kPi - 1e-9 || (!fan.bearing_rad_.empty() && rel < fan.bearing_rad_.back())) return std::nullopt;
    fan.bearing_rad_.push_back(rel);
  }
  return fan;
}

RayCaster::RayCaster(const World& world, double cell_size_m) : RayCaster(makeObstacleGrid(world, cell_size_m)) {}

RayCaster::RayCaster(std::shared_ptr<const ObstacleGrid> grid)
    : grid_(std::move(grid)), world_(grid_->world()), index_(grid_->index()) {
  const World& world = world_;
  const double gz = world.ground_z_m;
  n_boxes_ = static_cast<std::uint32_t>(world.boxes.size());
  for (const Box& bx : world.boxes) {
    const auto r = detail::makeRect(bx.centre_m.x(), bx.centre_m.y(), bx.yaw_rad, bx.size_m.x(), bx.size_m.y());
    boxes_.push_back({r.cx, r.cy, r.c, r.s, r.hx, r.hy, gz + bx.z_min_m, gz + bx.z_min_m + bx.height_m});
    bound_radius_.push_back(std::hypot(r.hx, r.hy));
  }
  for (const Cylinder& cy : world.cylinders) {
    cyls_.push_back({cy.centre_m.x(), cy.centre_m.y(), cy.radius_m * cy.radius_m, gz + cy.z_min_m,
                     gz + cy.z_min_m + cy.height_m});
    bound_radius_.push_back(cy.radius_m);
  }
  for (const Hole& h : world.holes) {
    const auto r = detail::makeRect(h.centre_m.x(), h.centre_m.y(), h.yaw_rad, h.size_m.x(), h.size_m.y());
    holes_.push_back({r.cx, r.cy, r.c, r.s, r.hx, r.hy, gz - h.depth_m});
  }
  stamp_.assign(boxes_.size() + cyls_.size(), 0);
}

std::uint32_t RayCaster::nextMark() const {
  if (++stamp_counter_ == 0) {  // wrapped: clear the marks
    std::fill(stamp_.begin(), stamp_.end(), 0);
    stamp_counter_ = 1;
  }
  return stamp_counter_;
}

double RayCaster::intersectSolid(std::uint32_t id, const Ray3& ray) const {
  const Vec3& o = ray.origin_W;
  const Vec3& d = ray.dir_W;
  double t_lo = -kInf, t_hi = kInf;
  if (id < n_boxes_) {
    const BoxData& b = boxes_[id];
    const double px = o.x() - b.cx, py = o.y() - b.cy;
    const double lox = b.c * px + b.s * py, loy = -b.s * px + b.c * py;
    const double ldx = b.c * d.x() + b.s * d.y(), ldy = -b.s * d.x() + b.c * d.y();
    if (!clipToSlab(o.z(), d.z(), b.z_lo, b.z_hi, t_lo, t_hi)) return kInf;
    if (!clipToSlab(lox, ldx, -b.hx, b.hx, t_lo, t_hi)) return kInf;
    if (!clipToSlab(loy, ldy, -b.hy, b.hy, t_lo, t_hi)) return kInf;
    return entry(t_lo, t_hi);
  }
  const CylData& c = cyls_[id - n_boxes_];
  if (!clipToSlab(o.z(), d.z(), c.z_lo, c.z_hi, t_lo, t_hi)) return kInf;
  const double fx = o.x() - c.cx, fy = o.y() - c.cy;
  const double a = d.x() * d.x() + d.y() * d.y();
  const double cc = fx * fx + fy * fy - c.r2;
  if (a < kTinyDir * kTinyDir) {  // vertical ray: inside the side for all t or never
    if (cc > 0.0) return kInf;
  } else {
    const double hb = fx * d.x() + fy * d.y();
    const double disc = hb * hb - a * cc;
    if (disc < 0.0) return kInf;
    const double sq = std::sqrt(disc);
    // Numerically stable roots of a t^2 + 2 hb t + cc = 0.
    const double q = hb >= 0.0 ? -(hb + sq) : -(hb - sq);
    double t1 = q / a, t2 = (q != 0.0) ? cc / q : -t1;
    if (t1 > t2) std::swap(t1, t2);
    t_lo = std::max(t_lo, t1);
    t_hi = std::min(t_hi, t2);
    if (t_lo > t_hi) return kInf;
  }
  return entry(t_lo, t_hi);
}

double RayCaster::pitExit(const HoleData& h, const Ray3& ray) const {
  const Vec3& o = ray.origin_W;
  const Vec3& d = ray.dir_W;
  const double px = o.x() - h.cx, py = o.y() - h.cy;
  const double lox = h.c * px + h.s * py, loy = -h.s * px + h.c * py;
  const double ldx = h.c * d.x() + h.s * d.y(), ldy = -h.s * d.x() + h.c * d.y();
  // The ray is inside the pit volume from the ground crossing on; its exit is the smallest far
  // slab boundary among x, y and the floor (the top is where it came in).
  double t_exit = (h.z_floor - o.z()) / d.z();  // d.z() < 0 here
  if (std::abs(ldx) >= kTinyDir) t_exit = std::min(t_exit, ((ldx > 0.0 ? h.hx : -h.hx) - lox) / ldx);
  if (std::abs(ldy) >= kTinyDir) t_exit = std::min(t_exit, ((ldy > 0.0 ? h.hy : -h.hy) - loy) / ldy);
  return t_exit;
}

int RayCaster::findHole(double x, double y, double z, int exclude) const {
  if (holes_.empty()) return -1;
  const std::uint32_t first_hole = n_boxes_ + static_cast<std::uint32_t>(cyls_.size());
  auto inside = [&](std::uint32_t i) {
    const HoleData& h = holes_[i];
    return static_cast<int>(i) != exclude && z > h.z_floor &&
           detail::pointInRect(detail::OrientedRect{h.cx, h.cy, h.c, h.s, h.hx, h.hy}, x, y);
  };
  for (std::uint32_t id : index_.outside(ObstacleGrid::kHoles))
    if (inside(id - first_hole)) return static_cast<int>(id - first_hole);
  const long long cell = index_.cellAt(x, y);
  if (cell >= 0) {
    for (const std::uint32_t* q = index_.begin(cell, ObstacleGrid::kHoles); q != index_.end(cell, ObstacleGrid::kHoles); ++q)
      if (inside(*q - first_hole)) return static_cast<int>(*q - first_hole);
  }
  return -1;
}

RayHit RayCaster::groundHit(const Ray3& ray, double max_range_m, double& t_end) const {
  const Vec3& o = ray.origin_W;
  const Vec3& d = ray.dir_W;
  RayHit best{max_range_m, HitKind::None, -1};
  t_end = max_range_m;  // solids beyond the ground hit are hidden by the ground
  if (d.z() < -kTinyDir) {
    const double t_g = std::max((world_.ground_z_m - o.z()) / d.z(), 0.0);
    if (t_g <= max_range_m) {
      t_end = t_g;
      const double gx = o.x() + t_g * d.x(), gy = o.y() + t_g * d.y();
      // The ray falls into a pit where it meets the ground inside a hole; where it leaves that pit
      // through a wall into an overlapping hole it carries on in that one (the pits merge).
      int hole = findHole(gx, gy, world_.ground_z_m, -1);
      if (hole < 0) {
        best = {t_g, HitKind::Ground, -1};
      } else {
        double t = t_g;
        int last = hole;
        for (std::size_t iter = 0; hole >= 0 && iter <= holes_.size(); ++iter) {
          const double t_exit = pitExit(holes_[hole], ray);
          if (!(t_exit > t)) break;
          t = t_exit;
          last = hole;
          // A wall or floor point that lies inside a deeper, overlapping pit is open, not solid.
          hole = findHole(o.x() + t * d.x(), o.y() + t * d.y(), o.z() + t * d.z(), hole);
        }
        if (t <= max_range_m) best = {t, HitKind::Hole, last};
      }
    }
  }
  return best;
}

void RayCaster::consider(std::uint32_t id, const Ray3& ray, double t_end, RayHit& best) const {
  const double t = intersectSolid(id, ray);
  if (t < best.range_m && t <= t_end) {
    best.range_m = t;
    if (id < n_boxes_) {
      best.kind = HitKind::Box;
      best.index = static_cast<int>(id);
    } else {
      best.kind = HitKind::Cylinder;
      best.index = static_cast<int>(id - n_boxes_);
    }
  }
}

RayHit RayCaster::cast(const Ray3& ray, double max_range_m) const {
  const Vec3& o = ray.origin_W;
  const Vec3& d = ray.dir_W;
  double t_end = max_range_m;
  RayHit best = groundHit(ray, max_range_m, t_end);  // 1. ground (or the pit the ray falls into)
  // 2. Solids that leave the bounds: always tested.
  for (std::uint32_t id : index_.outside(ObstacleGrid::kSolids)) consider(id, ray, t_end, best);
  // 3. The cells under the part of [0, min(t_end, best)] that lies over the grid, nearest first;
  // stop once the best hit lies before the current cell's exit.
  const std::uint32_t mark = nextMark();
  index_.walkLine(o.x(), o.y(), d.x(), d.y(), 0.0, std::min(t_end, best.range_m), [&](std::size_t cell, double t_exit) {
    for (const std::uint32_t* q = index_.begin(cell, ObstacleGrid::kSolids); q != index_.end(cell, ObstacleGrid::kSolids); ++q) {
      if (stamp_[*q] == mark) continue;
      stamp_[*q] = mark;
      consider(*q, ray, t_end, best);
    }
    return best.range_m > t_exit;
  });
  return best;
}

void RayCaster::castFan(const RayFan& fan, double yaw_rad, const std::vector<Ray3>& rays, double max_range_m,
                        std::vector<RayHit>& hits) const {
  const std::size_t n = fan.size();
  IBIS_CHECK(rays.size() == n, "castFan: one ray per fan direction");
  hits.resize(n);
  fan_t_end_.resize(n);
  // 1. Ground hits; the box around the origin and every ray's end (the nearer of its ground hit
  // and max range) holds every solid point a ray can meet first.
  const double ox = rays[0].origin_W.x(), oy = rays[0].origin_W.y();
  double x_lo = ox, x_hi = ox, y_lo = oy, y_hi = oy;
  for (std::size_t i = 0; i < n; ++i) {
    hits[i] = groundHit(rays[i], max_range_m, fan_t_end_[i]);
    const double t = std::min(fan_t_end_[i], hits[i].range_m);
    const double ex = ox + t * rays[i].dir_W.x(), ey = oy + t * rays[i].dir_W.y();
    x_lo = std::min(x_lo, ex), x_hi = std::max(x_hi, ex), y_lo = std::min(y_lo, ey), y_hi = std::max(y_hi, ey);
  }
  constexpr double kMargin_m = 1e-6;  // far above rounding
  x_lo -= kMargin_m, x_hi += kMargin_m, y_lo -= kMargin_m, y_hi += kMargin_m;
  // 2. The solids gridded in that box (each once) and those outside the bounds.
  const std::uint32_t mark = nextMark();
  fan_ids_.assign(index_.outside(ObstacleGrid::kSolids).begin(), index_.outside(ObstacleGrid::kSolids).end());
  index_.forCellsInBox(x_lo, x_hi, y_lo, y_hi, [&](std::size_t cell) {
    for (const std::uint32_t* q = index_.begin(cell, ObstacleGrid::kSolids); q != index_.end(cell, ObstacleGrid::kSolids); ++q) {
      if (stamp_[*q] == mark) continue;
      stamp_[*q] = mark;
      fan_ids_.push_back(*q);
    }
  });
  // 3. Each solid against the rays whose bearing lies within the cone its bounding circle
  // subtends from the origin (grown by a margin far above rounding).
  const double span = fan.bearing_rad_.back();
  for (const std::uint32_t id : fan_ids_) {
    const bool box = id < n_boxes_;
    const double cx = box ? boxes_[id].cx : cyls_[id - n_boxes_].cx, cy = box ? boxes_[id].cy : cyls_[id - n_boxes_].cy;
    const double rho = bound_radius_[id] * (1.0 + 1e-12) + 1e-9;
    const double vx = cx - ox, vy = cy - oy, dist2 = vx * vx + vy * vy;
    if (dist2 <= rho * rho) {  // the origin is inside the circle: every ray
      for (std::size_t i = 0; i < n; ++i) consider(id, rays[i], fan_t_end_[i], hits[i]);
      continue;
    }
    const double half = std::asin(rho / std::sqrt(dist2)) + 1e-9;
    double mid = std::atan2(vy, vx) - yaw_rad - fan.first_bearing_rad_;
    mid = std::remainder(mid, 2.0 * kPi);  // in [-pi, pi]
    for (const double shift : {-2.0 * kPi, 0.0, 2.0 * kPi}) {
      const double lo = mid - half + shift, hi = mid + half + shift;
      if (hi < 0.0 || lo > span) continue;
      const auto first = std::lower_bound(fan.bearing_rad_.begin(), fan.bearing_rad_.end(), lo);
      const auto last = std::upper_bound(first, fan.bearing_rad_.end(), hi);
      for (auto it = first; it != last; ++it) {
        const auto i = static_cast<std::size_t>(it - fan.bearing_rad_.begin());
        consider(id, rays[i], fan_t_end_[i], hits[i]);
      }
    }
  }
}

}  // namespace ibis::world
