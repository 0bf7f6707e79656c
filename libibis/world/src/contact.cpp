// Robot-body contact and clearance, exact in 2D on the oriented footprint rectangle.
//
// Height rule: a box or cylinder counts only when its z range [z_min, z_min + height] overlaps the
// body's [0, footprint.height_m] (touching counts), so an overhang above the robot's top is no
// obstacle and one below it is. A hole is a contact (kind 3) when the footprint centre is over the
// pit rectangle: the robot tips in. For clearance, holes count by rectangle-to-rectangle distance.
//
// A uniform grid (as in the ray caster) lists each obstacle in the cells its 2D bounding box covers;
// contacts() looks at the footprint's cells, clearance() grows rings of cells outwards and stops
// when the next ring cannot hold anything closer than the best distance so far.
#include "ibis/world/contact.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "geom2d.h"
#include "ibis/core/error.h"

namespace ibis::world {
namespace {

constexpr std::uint32_t kBox = 1, kCyl = 2, kHole = 3;
constexpr std::uint32_t kIndexMask = (1u << 28) - 1;

detail::OrientedRect footprintRect(const Pose2& X_WB, const Footprint& fp) {
  const Vec2 c = X_WB.transformPoint(Vec2(fp.x_offset_m, 0.0));
  return detail::OrientedRect{c.x(), c.y(), std::cos(X_WB.yaw_rad), std::sin(X_WB.yaw_rad), 0.5 * fp.length_m,
                              0.5 * fp.width_m};
}

detail::OrientedRect boxRect(const Box& b) {
  return detail::makeRect(b.centre_m.x(), b.centre_m.y(), b.yaw_rad, b.size_m.x(), b.size_m.y());
}
detail::OrientedRect holeRect(const Hole& h) {
  return detail::makeRect(h.centre_m.x(), h.centre_m.y(), h.yaw_rad, h.size_m.x(), h.size_m.y());
}

/// z-range overlap of an obstacle standing at z_min (above ground) with the body [0, height].
inline bool heightRelevant(double z_min_m, double z_height_m, double body_height_m) {
  return z_min_m <= body_height_m && z_min_m + z_height_m >= 0.0;
}

}  // namespace

ContactChecker::ContactChecker(const World& world, double cell_size_m) : world_(world), cell_size_m_(cell_size_m) {
  IBIS_CHECK(cell_size_m > 0.0 && std::isfinite(cell_size_m), "cell size must be positive");
  const Bounds& b = world.bounds;
  IBIS_CHECK(b.x_max_m > b.x_min_m && b.y_max_m > b.y_min_m, "world bounds are empty");
  IBIS_CHECK(world.obstacleCount() < kIndexMask, "too many obstacles");
  x0_ = b.x_min_m;
  y0_ = b.y_min_m;
  nx_ = std::max(1, static_cast<int>(std::ceil((b.x_max_m - b.x_min_m) / cell_size_m)));
  ny_ = std::max(1, static_cast<int>(std::ceil((b.y_max_m - b.y_min_m) / cell_size_m)));
  IBIS_CHECK(static_cast<double>(nx_) * ny_ <= 16.0e6, "contact grid too fine for the world bounds");
  cells_.assign(static_cast<std::size_t>(nx_) * ny_, {});

  auto add = [&](std::uint32_t id, double cx, double cy, double ex, double ey) {
    if (cx - ex < b.x_min_m || cx + ex > b.x_max_m || cy - ey < b.y_min_m || cy + ey > b.y_max_m) {
      outside_.push_back(id);
      return;
    }
    const int ix0 = std::clamp(static_cast<int>(std::floor((cx - ex - x0_) / cell_size_m_)), 0, nx_ - 1);
    const int ix1 = std::clamp(static_cast<int>(std::floor((cx + ex - x0_) / cell_size_m_)), 0, nx_ - 1);
    const int iy0 = std::clamp(static_cast<int>(std::floor((cy - ey - y0_) / cell_size_m_)), 0, ny_ - 1);
    const int iy1 = std::clamp(static_cast<int>(std::floor((cy + ey - y0_) / cell_size_m_)), 0, ny_ - 1);
    for (int iy = iy0; iy <= iy1; ++iy)
      for (int ix = ix0; ix <= ix1; ++ix) cells_[static_cast<std::size_t>(iy) * nx_ + ix].push_back(id);
  };
  for (std::uint32_t i = 0; i < world.boxes.size(); ++i) {
    double ex, ey;
    detail::rectAabbHalf(boxRect(world.boxes[i]), ex, ey);
    add((kBox << 28) | i, world.boxes[i].centre_m.x(), world.boxes[i].centre_m.y(), ex, ey);
  }
  for (std::uint32_t i = 0; i < world.cylinders.size(); ++i) {
    const Cylinder& c = world.cylinders[i];
    add((kCyl << 28) | i, c.centre_m.x(), c.centre_m.y(), c.radius_m, c.radius_m);
  }
  for (std::uint32_t i = 0; i < world.holes.size(); ++i) {
    double ex, ey;
    detail::rectAabbHalf(holeRect(world.holes[i]), ex, ey);
    add((kHole << 28) | i, world.holes[i].centre_m.x(), world.holes[i].centre_m.y(), ex, ey);
  }
  const auto nb = static_cast<std::uint32_t>(world.boxes.size());
  const auto nc = static_cast<std::uint32_t>(world.cylinders.size());
  stamp_offset_ = {0, 0, nb, nb + nc};
  stamp_.assign(world.obstacleCount(), 0);
}

std::uint32_t ContactChecker::nextMark() const {
  if (++stamp_counter_ == 0) {
    std::fill(stamp_.begin(), stamp_.end(), 0);
    stamp_counter_ = 1;
  }
  return stamp_counter_;
}

template <class F>
void ContactChecker::forCells(int ix0, int ix1, int iy0, int iy1, std::uint32_t mark, F&& f) const {
  ix0 = std::max(ix0, 0);
  iy0 = std::max(iy0, 0);
  ix1 = std::min(ix1, nx_ - 1);
  iy1 = std::min(iy1, ny_ - 1);
  for (int iy = iy0; iy <= iy1; ++iy) {
    for (int ix = ix0; ix <= ix1; ++ix) {
      for (std::uint32_t id : cells_[static_cast<std::size_t>(iy) * nx_ + ix]) {
        std::uint32_t& s = stamp_[stamp_offset_[id >> 28] + (id & kIndexMask)];
        if (s == mark) continue;
        s = mark;
        f(id);
      }
    }
  }
}

namespace {

/// Whether the footprint rectangle r (body height height_m) touches obstacle `id` (kind << 28 | index):
/// boxes and cylinders whose vertical extent meets [0, height_m], or a pit under the body's centre.
bool overlaps(const World& world, std::uint32_t id, const detail::OrientedRect& r, double height_m) {
  const std::uint32_t kind = id >> 28, i = id & kIndexMask;
  if (kind == kBox) {
    const Box& b = world.boxes[i];
    return heightRelevant(b.z_min_m, b.height_m, height_m) && detail::rectsOverlap(r, boxRect(b));
  }
  if (kind == kCyl) {
    const Cylinder& c = world.cylinders[i];
    return heightRelevant(c.z_min_m, c.height_m, height_m) &&
           detail::pointRectDistance(r, c.centre_m.x(), c.centre_m.y()) <= c.radius_m + 1e-9;
  }
  return detail::pointInRect(holeRect(world.holes[i]), r.cx, r.cy);
}

}  // namespace

std::vector<Contact> ContactChecker::contacts(const Pose2& X_WB, const Footprint& fp) const {
  std::vector<Contact> out;
  const detail::OrientedRect r = footprintRect(X_WB, fp);
  auto test = [&](std::uint32_t id) {
    if (overlaps(world_, id, r, fp.height_m))
      out.push_back(Contact{static_cast<int>(id >> 28), static_cast<int>(id & kIndexMask)});
  };
  for (std::uint32_t id : outside_) test(id);
  double ex, ey;
  detail::rectAabbHalf(r, ex, ey);
  const auto cellOf = [this](double v, double v0, int n) {
    return static_cast<int>(std::clamp(std::floor((v - v0) / cell_size_m_), -1.0, static_cast<double>(n)));
  };
  forCells(cellOf(r.cx - ex, x0_, nx_), cellOf(r.cx + ex, x0_, nx_), cellOf(r.cy - ey, y0_, ny_),
           cellOf(r.cy + ey, y0_, ny_), nextMark(), test);
  std::sort(out.begin(), out.end(),
            [](const Contact& a, const Contact& b) { return a.kind != b.kind ? a.kind < b.kind : a.index < b.index; });
  return out;
}

bool ContactChecker::inContact(const Pose2& X_WB, const Footprint& fp) const {
  // Same tests as contacts(), without building the list.
  const detail::OrientedRect r = footprintRect(X_WB, fp);
  bool any = false;
  auto test = [&](std::uint32_t id) { any = any || overlaps(world_, id, r, fp.height_m); };
  for (std::uint32_t id : outside_) test(id);
  if (any) return true;
  double ex, ey;
  detail::rectAabbHalf(r, ex, ey);
  const auto cellOf = [this](double v, double v0, int n) {
    return static_cast<int>(std::clamp(std::floor((v - v0) / cell_size_m_), -1.0, static_cast<double>(n)));
  };
  forCells(cellOf(r.cx - ex, x0_, nx_), cellOf(r.cx + ex, x0_, nx_), cellOf(r.cy - ey, y0_, ny_),
           cellOf(r.cy + ey, y0_, ny_), nextMark(), test);
  return any;
}

double ContactChecker::clearance(const Pose2& X_WB, const Footprint& fp, double search_radius_m) const {
  const detail::OrientedRect r = footprintRect(X_WB, fp);
  double best = search_radius_m;
  auto test = [&](std::uint32_t id) {
    const std::uint32_t kind = id >> 28, i = id & kIndexMask;
    double d = std::numeric_limits<double>::infinity();
    if (kind == kBox) {
      const Box& b = world_.boxes[i];
      if (heightRelevant(b.z_min_m, b.height_m, fp.height_m)) d = detail::rectRectDistance(r, boxRect(b));
    } else if (kind == kCyl) {
      const Cylinder& c = world_.cylinders[i];
      if (heightRelevant(c.z_min_m, c.height_m, fp.height_m))
        d = detail::rectCircleDistance(r, c.centre_m.x(), c.centre_m.y(), c.radius_m);
    } else {
      d = detail::rectRectDistance(r, holeRect(world_.holes[i]));
    }
    best = std::min(best, d);
  };
  for (std::uint32_t id : outside_) test(id);
  if (best <= 0.0) return 0.0;

  // Rings of cells around the footprint's cell range: a cell k rings out is at least (k - 1) cells
  // away from the footprint's bounding box, so once that exceeds `best` nothing closer remains.
  double ex, ey;
  detail::rectAabbHalf(r, ex, ey);
  // Clamping the range to one cell outside the grid keeps the ring bound valid (a footprint
  // further out is only further from every cell) and bounds the loop.
  const auto cellOf = [this](double v, double v0, int n) {
    const double f = std::floor((v - v0) / cell_size_m_);
    return static_cast<long long>(std::clamp(f, -1.0, static_cast<double>(n)));
  };
  const long long cx0 = cellOf(r.cx - ex, x0_, nx_), cx1 = cellOf(r.cx + ex, x0_, nx_);
  const long long cy0 = cellOf(r.cy - ey, y0_, ny_), cy1 = cellOf(r.cy + ey, y0_, ny_);
  const std::uint32_t mark = nextMark();
  for (long long k = 0;; ++k) {
    if (static_cast<double>(k - 1) * cell_size_m_ > best) break;
    const long long ax0 = cx0 - k, ax1 = cx1 + k, ay0 = cy0 - k, ay1 = cy1 + k;
    // Ring = rows ay0 and ay1 in full, plus columns ax0 and ax1 in between.
    auto run = [&](long long x_lo, long long x_hi, long long y_lo, long long y_hi) {
      if (x_hi < 0 || y_hi < 0 || x_lo >= nx_ || y_lo >= ny_ || x_lo > x_hi || y_lo > y_hi) return;
      forCells(static_cast<int>(std::max(x_lo, 0LL)), static_cast<int>(std::min<long long>(x_hi, nx_ - 1)),
               static_cast<int>(std::max(y_lo, 0LL)), static_cast<int>(std::min<long long>(y_hi, ny_ - 1)), mark, test);
    };
    if (k == 0) {
      run(ax0, ax1, ay0, ay1);
    } else {
      run(ax0, ax1, ay0, ay0);
      run(ax0, ax1, ay1, ay1);
      run(ax0, ax0, ay0 + 1, ay1 - 1);
      run(ax1, ax1, ay0 + 1, ay1 - 1);
    }
    if (best <= 0.0) return 0.0;
    if (ax0 <= 0 && ay0 <= 0 && ax1 >= nx_ - 1 && ay1 >= ny_ - 1) break;  // the whole grid is covered
  }
  return std::min(best, search_radius_m);
}

}  // namespace ibis::world
