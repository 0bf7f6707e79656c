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
// Speed: a uniform 2D grid over the bounds lists each solid in every cell its 2D bounding box
// covers; cast() walks the cells under the ray's xy projection (Amanatides & Woo DDA) only up to
// min(max range, ground hit), tests each solid once (visit stamp), and stops as soon as the best
// hit lies before the current cell's exit. No allocation per ray.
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

/// Narrows [t_lo, t_hi] by the slab lo <= o + t d <= hi; false when the interval becomes empty.
inline bool slab(double o, double d, double lo, double hi, double& t_lo, double& t_hi) {
  if (std::abs(d) < kTinyDir) return o >= lo && o <= hi;
  const double inv = 1.0 / d;
  double t1 = (lo - o) * inv, t2 = (hi - o) * inv;
  if (t1 > t2) std::swap(t1, t2);
  t_lo = std::max(t_lo, t1);
  t_hi = std::min(t_hi, t2);
  return t_lo <= t_hi;
}

/// Entry distance of the ray into an interval [t_lo, t_hi] of "inside" parameters, or inf.
inline double entry(double t_lo, double t_hi) {
  if (t_hi < 0.0) return kInf;
  return t_lo > 0.0 ? t_lo : 0.0;
}

}  // namespace

RayCaster::RayCaster(const World& world, double cell_size_m) : world_(world), cell_size_m_(cell_size_m) {
  IBIS_CHECK(cell_size_m > 0.0 && std::isfinite(cell_size_m), "cell size must be positive");
  const Bounds& b = world.bounds;
  IBIS_CHECK(b.x_max_m > b.x_min_m && b.y_max_m > b.y_min_m, "world bounds are empty");
  inv_cell_ = 1.0 / cell_size_m;
  x0_ = b.x_min_m;
  y0_ = b.y_min_m;
  nx_ = std::max(1, static_cast<int>(std::ceil((b.x_max_m - b.x_min_m) * inv_cell_)));
  ny_ = std::max(1, static_cast<int>(std::ceil((b.y_max_m - b.y_min_m) * inv_cell_)));
  IBIS_CHECK(static_cast<double>(nx_) * ny_ <= 16.0e6, "ray-cast grid too fine for the world bounds");
  const double gz = world.ground_z_m;

  n_boxes_ = static_cast<std::uint32_t>(world.boxes.size());
  for (const Box& bx : world.boxes) {
    const auto r = detail::makeRect(bx.centre_m.x(), bx.centre_m.y(), bx.yaw_rad, bx.size_m.x(), bx.size_m.y());
    boxes_.push_back({r.cx, r.cy, r.c, r.s, r.hx, r.hy, gz + bx.z_min_m, gz + bx.z_min_m + bx.height_m});
  }
  for (const Cylinder& cy : world.cylinders)
    cyls_.push_back({cy.centre_m.x(), cy.centre_m.y(), cy.radius_m * cy.radius_m, gz + cy.z_min_m,
                     gz + cy.z_min_m + cy.height_m});
  for (const Hole& h : world.holes) {
    const auto r = detail::makeRect(h.centre_m.x(), h.centre_m.y(), h.yaw_rad, h.size_m.x(), h.size_m.y());
    holes_.push_back({r.cx, r.cy, r.c, r.s, r.hx, r.hy, gz - h.depth_m});
  }

  const std::size_t n_cells = static_cast<std::size_t>(nx_) * ny_;
  cells_.assign(n_cells, {});
  std::vector<std::vector<std::uint32_t>> hole_cells(n_cells);
  // Registers id in the cells covered by the AABB [xmin,xmax]x[ymin,ymax]; false when it leaves the bounds.
  auto registerAabb = [&](std::vector<std::vector<std::uint32_t>>& grid, std::uint32_t id, double xmin,
                          double xmax, double ymin, double ymax) {
    if (xmin < b.x_min_m || xmax > b.x_max_m || ymin < b.y_min_m || ymax > b.y_max_m) return false;
    const int ix0 = std::clamp(static_cast<int>(std::floor((xmin - x0_) * inv_cell_)), 0, nx_ - 1);
    const int ix1 = std::clamp(static_cast<int>(std::floor((xmax - x0_) * inv_cell_)), 0, nx_ - 1);
    const int iy0 = std::clamp(static_cast<int>(std::floor((ymin - y0_) * inv_cell_)), 0, ny_ - 1);
    const int iy1 = std::clamp(static_cast<int>(std::floor((ymax - y0_) * inv_cell_)), 0, ny_ - 1);
    for (int iy = iy0; iy <= iy1; ++iy)
      for (int ix = ix0; ix <= ix1; ++ix) grid[static_cast<std::size_t>(iy) * nx_ + ix].push_back(id);
    return true;
  };
  for (std::uint32_t i = 0; i < boxes_.size(); ++i) {
    const auto& d = boxes_[i];
    const double ex = std::abs(d.c) * d.hx + std::abs(d.s) * d.hy, ey = std::abs(d.s) * d.hx + std::abs(d.c) * d.hy;
    if (!registerAabb(cells_, i, d.cx - ex, d.cx + ex, d.cy - ey, d.cy + ey)) outside_.push_back(i);
  }
  for (std::uint32_t i = 0; i < cyls_.size(); ++i) {
    const auto& d = cyls_[i];
    const double r = std::sqrt(d.r2);
    const std::uint32_t id = n_boxes_ + i;
    if (!registerAabb(cells_, id, d.cx - r, d.cx + r, d.cy - r, d.cy + r)) outside_.push_back(id);
  }
  for (std::uint32_t i = 0; i < holes_.size(); ++i) {
    const auto& d = holes_[i];
    const double ex = std::abs(d.c) * d.hx + std::abs(d.s) * d.hy, ey = std::abs(d.s) * d.hx + std::abs(d.c) * d.hy;
    if (!registerAabb(hole_cells, i, d.cx - ex, d.cx + ex, d.cy - ey, d.cy + ey)) outside_holes_.push_back(i);
  }
  auto flatten = [n_cells](const std::vector<std::vector<std::uint32_t>>& grid, std::vector<std::uint32_t>& begin,
                           std::vector<std::uint32_t>& items) {
    begin.assign(n_cells + 1, 0);
    for (std::size_t c = 0; c < n_cells; ++c) begin[c + 1] = begin[c] + static_cast<std::uint32_t>(grid[c].size());
    items.clear();
    items.reserve(begin[n_cells]);
    for (const auto& cell : grid) items.insert(items.end(), cell.begin(), cell.end());
  };
  flatten(cells_, cell_begin_, cell_items_);
  flatten(hole_cells, hole_begin_, hole_items_);
  cells_.clear();  // only needed while building; cast() reads the flat lists
  cells_.shrink_to_fit();
  stamp_.assign(boxes_.size() + cyls_.size(), 0);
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
    if (!slab(o.z(), d.z(), b.z_lo, b.z_hi, t_lo, t_hi)) return kInf;
    if (!slab(lox, ldx, -b.hx, b.hx, t_lo, t_hi)) return kInf;
    if (!slab(loy, ldy, -b.hy, b.hy, t_lo, t_hi)) return kInf;
    return entry(t_lo, t_hi);
  }
  const CylData& c = cyls_[id - n_boxes_];
  if (!slab(o.z(), d.z(), c.z_lo, c.z_hi, t_lo, t_hi)) return kInf;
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
  auto inside = [&](std::uint32_t i) {
    const HoleData& h = holes_[i];
    return static_cast<int>(i) != exclude && z > h.z_floor &&
           detail::pointInRect(detail::OrientedRect{h.cx, h.cy, h.c, h.s, h.hx, h.hy}, x, y);
  };
  for (std::uint32_t i : outside_holes_)
    if (inside(i)) return static_cast<int>(i);
  const double fx = (x - x0_) * inv_cell_, fy = (y - y0_) * inv_cell_;
  if (fx >= 0.0 && fy >= 0.0 && fx < nx_ && fy < ny_) {
    const std::size_t cell = static_cast<std::size_t>(fy) * nx_ + static_cast<std::size_t>(fx);
    for (std::uint32_t k = hole_begin_[cell]; k < hole_begin_[cell + 1]; ++k)
      if (inside(hole_items_[k])) return static_cast<int>(hole_items_[k]);
  }
  return -1;
}

RayHit RayCaster::cast(const Ray3& ray, double max_range_m) const {
  const Vec3& o = ray.origin_W;
  const Vec3& d = ray.dir_W;
  RayHit best{max_range_m, HitKind::None, -1};

  // 1. Ground (or the pit the ray falls into).
  double t_end = max_range_m;  // solids beyond the ground hit are hidden by the ground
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

  auto consider = [&](std::uint32_t id) {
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
  };

  // 2. Solids that leave the bounds: always tested.
  for (std::uint32_t id : outside_) consider(id);

  // 3. Grid traversal over [t_a, t_b], the part of [0, t_end] whose xy projection is in the grid.
  const double gx0 = x0_, gx1 = x0_ + nx_ * cell_size_m_, gy0 = y0_, gy1 = y0_ + ny_ * cell_size_m_;
  double t_a = 0.0, t_b = std::min(t_end, best.range_m);
  if (!slab(o.x(), d.x(), gx0, gx1, t_a, t_b) || !slab(o.y(), d.y(), gy0, gy1, t_a, t_b)) return best;
  if (cell_items_.empty()) return best;

  if (++stamp_counter_ == 0) {  // wrapped: clear the marks
    std::fill(stamp_.begin(), stamp_.end(), 0);
    stamp_counter_ = 1;
  }
  const std::uint32_t mark = stamp_counter_;

  const double sx = o.x() + t_a * d.x(), sy = o.y() + t_a * d.y();
  int ix = std::clamp(static_cast<int>(std::floor((sx - x0_) * inv_cell_)), 0, nx_ - 1);
  int iy = std::clamp(static_cast<int>(std::floor((sy - y0_) * inv_cell_)), 0, ny_ - 1);
  const int step_x = d.x() > 0.0 ? 1 : -1, step_y = d.y() > 0.0 ? 1 : -1;
  double t_max_x = kInf, t_max_y = kInf, t_delta_x = kInf, t_delta_y = kInf;
  if (std::abs(d.x()) >= kTinyDir) {
    t_max_x = (x0_ + (ix + (step_x > 0 ? 1 : 0)) * cell_size_m_ - o.x()) / d.x();
    t_delta_x = cell_size_m_ / std::abs(d.x());
  }
  if (std::abs(d.y()) >= kTinyDir) {
    t_max_y = (y0_ + (iy + (step_y > 0 ? 1 : 0)) * cell_size_m_ - o.y()) / d.y();
    t_delta_y = cell_size_m_ / std::abs(d.y());
  }
  for (;;) {
    const std::size_t cell = static_cast<std::size_t>(iy) * nx_ + ix;
    for (std::uint32_t k = cell_begin_[cell], e = cell_begin_[cell + 1]; k < e; ++k) {
      const std::uint32_t id = cell_items_[k];
      if (stamp_[id] == mark) continue;
      stamp_[id] = mark;
      consider(id);
    }
    const double t_cell_exit = std::min(t_max_x, t_max_y);
    if (best.range_m <= t_cell_exit || t_cell_exit >= t_b) break;
    if (t_max_x < t_max_y) {
      ix += step_x;
      if (ix < 0 || ix >= nx_) break;
      t_max_x += t_delta_x;
    } else {
      iy += step_y;
      if (iy < 0 || iy >= ny_) break;
      t_max_y += t_delta_y;
    }
  }
  return best;
}

}  // namespace ibis::world
