#include "ibis/planning/clearance.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "geom.h"
#include "ibis/core/error.h"

namespace ibis::planning {

using detail::angleInSweep;
using detail::pointSegmentDistance;

double footprintRadius(const Footprint& fp) { return fp.cornerRadius_m(); }

Vec2 InflatedObstacles::Rect::corner(int k) const {
  static constexpr double kSx[4] = {1.0, -1.0, -1.0, 1.0};
  static constexpr double kSy[4] = {1.0, 1.0, -1.0, -1.0};
  const double lx = kSx[k] * hx, ly = kSy[k] * hy;
  return {centre_m.x() + c * lx - s * ly, centre_m.y() + s * lx + c * ly};
}

namespace {

/// The point in the rectangle's own frame.
Vec2 toLocal(const InflatedObstacles::Rect& r, const Vec2& p) {
  const Vec2 d = p - r.centre_m;
  return {r.c * d.x() + r.s * d.y(), -r.s * d.x() + r.c * d.y()};
}

/// Distance from a local-frame point to the axis-aligned box [-hx, hx] x [-hy, hy] (0 inside).
double localBoxDistance(double hx, double hy, const Vec2& q) {
  const double ex = std::max(std::abs(q.x()) - hx, 0.0);
  const double ey = std::max(std::abs(q.y()) - hy, 0.0);
  return std::sqrt(ex * ex + ey * ey);
}

/// Liang-Barsky: does the local-frame segment a-b meet the closed box?
bool segmentHitsBox(double hx, double hy, const Vec2& a, const Vec2& b) {
  double t0 = 0.0, t1 = 1.0;
  const Vec2 d = b - a;
  const double p[4] = {-d.x(), d.x(), -d.y(), d.y()};
  const double q[4] = {a.x() + hx, hx - a.x(), a.y() + hy, hy - a.y()};
  for (int i = 0; i < 4; ++i) {
    if (p[i] == 0.0) {
      if (q[i] < 0.0) return false;
    } else {
      const double t = q[i] / p[i];
      if (p[i] < 0.0) {
        t0 = std::max(t0, t);
      } else {
        t1 = std::min(t1, t);
      }
      if (t0 > t1) return false;
    }
  }
  return true;
}

double segmentRectDistance(const InflatedObstacles::Rect& r, const Vec2& a_W, const Vec2& b_W) {
  const Vec2 a = toLocal(r, a_W), b = toLocal(r, b_W);
  if (segmentHitsBox(r.hx, r.hy, a, b)) return 0.0;
  double d = std::min(localBoxDistance(r.hx, r.hy, a), localBoxDistance(r.hx, r.hy, b));
  const Vec2 corners[4] = {{r.hx, r.hy}, {-r.hx, r.hy}, {-r.hx, -r.hy}, {r.hx, -r.hy}};
  for (const Vec2& k : corners) d = std::min(d, pointSegmentDistance(k, a, b));
  return d;
}

/// Exact distance from an arc to a solid rectangle. The distance to a convex set is C1 outside
/// it, so along a circle its minima lie at the arc's ends, at points collinear with the centre
/// and a corner, or at the circle's axis-extreme points (nearest to an edge line); an arc that
/// enters the rectangle crosses an edge or starts inside it.
double arcRectDistance(const InflatedObstacles::Rect& r, const Vec2& c_W, double rho, double a0, double sweep) {
  const Vec2 c = toLocal(r, c_W);
  const double yaw = std::atan2(r.s, r.c);
  const double b0 = a0 - yaw;  // arc start angle in the rectangle's frame
  auto at = [&](double th) { return Vec2(c.x() + rho * std::cos(th), c.y() + rho * std::sin(th)); };
  const Vec2 p0 = at(b0), p1 = at(b0 + sweep);
  double d = std::min(localBoxDistance(r.hx, r.hy, p0), localBoxDistance(r.hx, r.hy, p1));
  if (d == 0.0) return 0.0;
  // Crossings of the four edge lines inside the edges and inside the arc.
  for (int axis = 0; axis < 2; ++axis) {
    const double h_line = axis == 0 ? r.hy : r.hx;
    const double h_span = axis == 0 ? r.hx : r.hy;
    for (double side : {-1.0, 1.0}) {
      // axis 0: edges y = +-hy, x in [-hx, hx]; axis 1: edges x = +-hx, y in [-hy, hy].
      const double cn = axis == 0 ? c.y() : c.x();  // centre coordinate normal to the edge
      const double ct = axis == 0 ? c.x() : c.y();  // along the edge
      const double dn = side * h_line - cn;
      if (std::abs(dn) > rho) continue;
      const double dt = std::sqrt(std::max(rho * rho - dn * dn, 0.0));
      for (double sgn : {-1.0, 1.0}) {
        const double t = ct + sgn * dt;
        if (std::abs(t) > h_span) continue;
        const double th = axis == 0 ? std::atan2(dn, sgn * dt) : std::atan2(sgn * dt, dn);
        if (angleInSweep(th, b0, sweep)) return 0.0;
      }
    }
  }
  // The arc is outside: minimum over the stationary candidates.
  auto consider = [&](double th) {
    if (angleInSweep(th, b0, sweep)) d = std::min(d, localBoxDistance(r.hx, r.hy, at(th)));
  };
  for (int k = 0; k < 4; ++k) consider(0.5 * kPi * k);
  const Vec2 corners[4] = {{r.hx, r.hy}, {-r.hx, r.hy}, {-r.hx, -r.hy}, {r.hx, -r.hy}};
  for (const Vec2& k : corners) {
    const Vec2 v = k - c;
    if (v.squaredNorm() < 1e-24) continue;  // the corner is the centre: every point is at rho
    const double th = std::atan2(v.y(), v.x());
    consider(th);
  }
  return d;
}

/// Exact distance from an arc to a point (nearest circle point toward q, or an arc end).
double arcPointDistance(const Vec2& q, const Vec2& c, double rho, double a0, double sweep) {
  auto at = [&](double th) { return Vec2(c.x() + rho * std::cos(th), c.y() + rho * std::sin(th)); };
  double d = std::min((at(a0) - q).norm(), (at(a0 + sweep) - q).norm());
  const Vec2 v = q - c;
  if (v.squaredNorm() < 1e-24) return rho;
  const double th = std::atan2(v.y(), v.x());
  if (angleInSweep(th, a0, sweep)) d = std::min(d, std::abs(v.norm() - rho));
  return d;
}

bool insideBounds(const world::Bounds& b, const Vec2& p) {
  constexpr double tol = kTouchTolerance_m;
  return p.x() >= b.x_min_m - tol && p.x() <= b.x_max_m + tol && p.y() >= b.y_min_m - tol && p.y() <= b.y_max_m + tol;
}

}  // namespace

InflatedObstacles::InflatedObstacles(const world::World& world, double radius_m, double robot_height_m,
                                     double index_cell_m)
    : radius_m_(radius_m), world_bounds_(world.bounds) {
  IBIS_CHECK(radius_m >= 0.0, "negative robot radius");
  IBIS_CHECK(index_cell_m >= 0.0, "negative index cell size");
  free_bounds_ = {world.bounds.x_min_m + radius_m, world.bounds.x_max_m - radius_m, world.bounds.y_min_m + radius_m,
                  world.bounds.y_max_m - radius_m};
  // Same height rule as world::ContactChecker: the z range overlaps [0, height] (touching counts).
  auto relevant = [&](double z_min, double h) { return z_min <= robot_height_m && z_min + h >= 0.0; };
  auto rect = [](const std::string& name, const Vec2& centre, const Vec2& size, double yaw) {
    return Rect{name, centre, std::cos(yaw), std::sin(yaw), 0.5 * size.x(), 0.5 * size.y()};
  };
  for (const auto& b : world.boxes)
    if (relevant(b.z_min_m, b.height_m)) rects_.push_back(rect(b.name, b.centre_m, b.size_m, b.yaw_rad));
  for (const auto& h : world.holes) rects_.push_back(rect(h.name, h.centre_m, h.size_m, h.yaw_rad));
  for (const auto& c : world.cylinders)
    if (relevant(c.z_min_m, c.height_m)) discs_.push_back(Disc{c.name, c.centre_m, c.radius_m + radius_m});
  if (index_cell_m <= 0.0) return;

  // Each obstacle is gridded by the box of everything within r of it, grown by a margin far above
  // rounding (a query point that a test could reject lies inside that box, a cell or two away at
  // most from where floating point puts it).
  constexpr double kMargin_m = 1e-6;
  for (const Rect& r : rects_) {
    const double ex = std::abs(r.c) * r.hx + std::abs(r.s) * r.hy + radius_m + kMargin_m;
    const double ey = std::abs(r.s) * r.hx + std::abs(r.c) * r.hy + radius_m + kMargin_m;
    boxes_.push_back({r.centre_m.x() - ex, r.centre_m.x() + ex, r.centre_m.y() - ey, r.centre_m.y() + ey});
  }
  for (const Disc& d : discs_) {
    const double e = d.radius_m + kMargin_m;
    boxes_.push_back({d.centre_m.x() - e, d.centre_m.x() + e, d.centre_m.y() - e, d.centre_m.y() + e});
  }
  index_ = world::GridIndex(world.bounds, index_cell_m, boxes_);
  indexed_ = true;
}

double InflatedObstacles::clearance(const Vec2& p) const {
  double d = std::numeric_limits<double>::infinity();
  for (const Rect& r : rects_) d = std::min(d, localBoxDistance(r.hx, r.hy, toLocal(r, p)) - radius_m_);
  for (const Disc& c : discs_) d = std::min(d, (p - c.centre_m).norm() - c.radius_m);
  return d;
}

// The three blocking tests, one obstacle each: the same expressions as clearance(), so that the
// indexed tests and the brute-force ones agree bit for bit.
bool InflatedObstacles::pointBlockedBy(std::uint32_t id, const Vec2& p) const {
  if (id < rects_.size()) {
    const Rect& r = rects_[id];
    return localBoxDistance(r.hx, r.hy, toLocal(r, p)) - radius_m_ < -kTouchTolerance_m;
  }
  const Disc& c = discs_[id - rects_.size()];
  return (p - c.centre_m).norm() - c.radius_m < -kTouchTolerance_m;
}

bool InflatedObstacles::segmentBlockedBy(std::uint32_t id, const Vec2& a, const Vec2& b) const {
  if (id < rects_.size()) return segmentRectDistance(rects_[id], a, b) < radius_m_ - kTouchTolerance_m;
  const Disc& c = discs_[id - rects_.size()];
  return pointSegmentDistance(c.centre_m, a, b) < c.radius_m - kTouchTolerance_m;
}

bool InflatedObstacles::arcBlockedBy(std::uint32_t id, const Vec2& c, double rho, double a0, double sweep,
                                     int skip_disc) const {
  if (id < rects_.size()) return arcRectDistance(rects_[id], c, rho, a0, sweep) < radius_m_ - kTouchTolerance_m;
  const std::size_t i = id - rects_.size();
  if (static_cast<int>(i) == skip_disc) return false;
  return arcPointDistance(discs_[i].centre_m, c, rho, a0, sweep) < discs_[i].radius_m - kTouchTolerance_m;
}

bool InflatedObstacles::insideInflatedRect(std::size_t rect, const Vec2& p) const {
  const Rect& r = rects_[rect];
  // segmentRectDistance is at most this end-point distance (the same expression), so a segment
  // from p is rejected by segmentFree whenever this holds.
  return localBoxDistance(r.hx, r.hy, toLocal(r, p)) < radius_m_ - kTouchTolerance_m;
}

bool InflatedObstacles::pointFree(const Vec2& p) const {
  if (!insideBounds(free_bounds_, p)) return false;
  if (!indexed_) return clearance(p) >= -kTouchTolerance_m;
  for (std::uint32_t id : index_.outside())
    if (pointBlockedBy(id, p)) return false;
  const long long cell = index_.cellAt(p.x(), p.y());
  if (cell < 0) return true;
  for (const std::uint32_t* q = index_.begin(cell); q != index_.end(cell); ++q)
    if (pointBlockedBy(*q, p)) return false;
  return true;
}

bool InflatedObstacles::segmentFree(const Vec2& a, const Vec2& b) const {
  if (!insideBounds(free_bounds_, a) || !insideBounds(free_bounds_, b)) return false;  // the bounds are convex
  const auto n = static_cast<std::uint32_t>(rects_.size() + discs_.size());
  if (!indexed_) {
    for (std::uint32_t id = 0; id < n; ++id)
      if (segmentBlockedBy(id, a, b)) return false;
    return true;
  }
  for (std::uint32_t id : index_.outside())
    if (segmentBlockedBy(id, a, b)) return false;
  // The cells along the segment, nearest first; an obstacle listed by the previous cell too has
  // been tested already (both lists are sorted by id).
  bool free = true;
  const std::uint32_t *prev_b = nullptr, *prev_e = nullptr;
  const Vec2 d = b - a;
  index_.walkLine(a.x(), a.y(), d.x(), d.y(), 0.0, 1.0, [&](std::size_t cell, double) {
    const std::uint32_t* pb = prev_b;
    for (const std::uint32_t* q = index_.begin(cell); q != index_.end(cell); ++q) {
      while (pb != prev_e && *pb < *q) ++pb;
      if (pb != prev_e && *pb == *q) continue;
      if (segmentBlockedBy(*q, a, b)) {
        free = false;
        return false;
      }
    }
    prev_b = index_.begin(cell);
    prev_e = index_.end(cell);
    return true;
  });
  return free;
}

bool InflatedObstacles::arcFree(const Vec2& c, double rho, double a0, double sweep, int skip_disc) const {
  // Bounds: x and y are extremal at the arc's ends or at its axis-extreme points.
  auto at = [&](double th) { return Vec2(c.x() + rho * std::cos(th), c.y() + rho * std::sin(th)); };
  if (!insideBounds(free_bounds_, at(a0)) || !insideBounds(free_bounds_, at(a0 + sweep))) return false;
  for (int k = 0; k < 4; ++k) {
    const double th = 0.5 * kPi * k;
    if (angleInSweep(th, a0, sweep) && !insideBounds(free_bounds_, at(th))) return false;
  }
  const auto n = static_cast<std::uint32_t>(rects_.size() + discs_.size());
  if (!indexed_) {
    for (std::uint32_t id = 0; id < n; ++id)
      if (arcBlockedBy(id, c, rho, a0, sweep, skip_disc)) return false;
    return true;
  }
  for (std::uint32_t id : index_.outside())
    if (arcBlockedBy(id, c, rho, a0, sweep, skip_disc)) return false;
  // The cells of the circle's box; an obstacle is tested in the first of them that lists it.
  const int nx = index_.nx(), ny = index_.ny();
  const int qx0 = std::max(index_.column(c.x() - rho, -1, nx), 0), qy0 = std::max(index_.row(c.y() - rho, -1, ny), 0);
  bool free = true;
  index_.forCellsInBox(c.x() - rho, c.x() + rho, c.y() - rho, c.y() + rho, [&](std::size_t cell) {
    if (!free) return;
    const int ix = static_cast<int>(cell % nx), iy = static_cast<int>(cell / nx);
    for (const std::uint32_t* q = index_.begin(cell); q != index_.end(cell); ++q) {
      const world::Aabb& bx = boxes_[*q];
      if (std::max(index_.column(bx.x_min_m, 0, nx - 1), qx0) != ix || std::max(index_.row(bx.y_min_m, 0, ny - 1), qy0) != iy)
        continue;
      if (arcBlockedBy(*q, c, rho, a0, sweep, skip_disc)) {
        free = false;
        return;
      }
    }
  });
  return free;
}

bool InflatedObstacles::touchesBounds() const {
  const world::Bounds& f = free_bounds_;
  for (const Rect& r : rects_) {
    for (int k = 0; k < 4; ++k) {
      const Vec2 p = r.corner(k);
      if (p.x() - radius_m_ < f.x_min_m || p.x() + radius_m_ > f.x_max_m || p.y() - radius_m_ < f.y_min_m ||
          p.y() + radius_m_ > f.y_max_m)
        return true;
    }
  }
  for (const Disc& c : discs_) {
    const Vec2& p = c.centre_m;
    if (p.x() - c.radius_m < f.x_min_m || p.x() + c.radius_m > f.x_max_m || p.y() - c.radius_m < f.y_min_m ||
        p.y() + c.radius_m > f.y_max_m)
      return true;
  }
  return false;
}

}  // namespace ibis::planning
