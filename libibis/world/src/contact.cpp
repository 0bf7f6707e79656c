// Robot-body contact and clearance, exact in 2D on the oriented footprint rectangle.
//
// Height rule: a box or cylinder counts only when its z range [z_min, z_min + height] overlaps the
// body's [0, footprint.height_m] (touching counts), so an overhang above the robot's top is no
// obstacle and one below it is. A hole is a contact (kind 3) when the footprint centre is over the
// pit rectangle: the robot tips in. For clearance, holes count by rectangle-to-rectangle distance.
//
// The world's ObstacleGrid (shared with the ray caster) lists each obstacle in the cells its 2D
// bounding box covers;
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

using Kind = ObstacleGrid::Kind;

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

/// Calls the handler of obstacle `id`'s kind with the obstacle.
template <class OnBox, class OnCylinder, class OnHole>
auto dispatch(const ObstacleGrid& g, std::uint32_t id, OnBox&& on_box, OnCylinder&& on_cylinder, OnHole&& on_hole) {
  const World& world = g.world();
  const std::uint32_t i = g.indexOf(id);
  switch (g.kind(id)) {
    case Kind::Box:
      return on_box(world.boxes[i]);
    case Kind::Cylinder:
      return on_cylinder(world.cylinders[i]);
    case Kind::Hole:
      break;
  }
  return on_hole(world.holes[i]);
}

/// Whether the footprint rectangle r (body height height_m) touches obstacle `id`: boxes and
/// cylinders whose vertical extent meets [0, height_m], or a pit under the body's centre.
bool overlaps(const ObstacleGrid& g, std::uint32_t id, const detail::OrientedRect& r, double height_m) {
  return dispatch(
      g, id,
      [&](const Box& b) { return heightRelevant(b.z_min_m, b.height_m, height_m) && detail::rectsOverlap(r, boxRect(b)); },
      [&](const Cylinder& c) {
        return heightRelevant(c.z_min_m, c.height_m, height_m) &&
               detail::pointRectDistance(r, c.centre_m.x(), c.centre_m.y()) <= c.radius_m + 1e-9;
      },
      [&](const Hole& h) { return detail::pointInRect(holeRect(h), r.cx, r.cy); });
}

/// Exact 2D distance from the footprint to obstacle `id` (infinity when its height is irrelevant).
double distanceTo(const ObstacleGrid& g, std::uint32_t id, const detail::OrientedRect& r, double height_m) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  return dispatch(
      g, id,
      [&](const Box& b) {
        return heightRelevant(b.z_min_m, b.height_m, height_m) ? detail::rectRectDistance(r, boxRect(b)) : kInf;
      },
      [&](const Cylinder& c) {
        return heightRelevant(c.z_min_m, c.height_m, height_m)
                   ? detail::rectCircleDistance(r, c.centre_m.x(), c.centre_m.y(), c.radius_m)
                   : kInf;
      },
      [&](const Hole& h) { return detail::rectRectDistance(r, holeRect(h)); });
}

}  // namespace

ContactChecker::ContactChecker(const World& world, double cell_size_m)
    : ContactChecker(makeObstacleGrid(world, cell_size_m)) {}

ContactChecker::ContactChecker(std::shared_ptr<const ObstacleGrid> grid)
    : grid_(std::move(grid)), world_(grid_->world()), index_(grid_->index()) {
  stamp_.assign(grid_->size(), 0);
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
  index_.forCellsInRange(ix0, ix1, iy0, iy1, [&](std::size_t cell) {
    for (int layer = 0; layer < GridIndex::kLayers; ++layer) {
      for (const std::uint32_t* q = index_.begin(cell, layer); q != index_.end(cell, layer); ++q) {
        if (stamp_[*q] == mark) continue;
        stamp_[*q] = mark;
        f(*q);
      }
    }
  });
}

template <class F>
void ContactChecker::forFootprintCells(double cx, double cy, double ex, double ey, F&& f) const {
  for (int layer = 0; layer < GridIndex::kLayers; ++layer)
    for (std::uint32_t id : index_.outside(layer)) f(id);
  const int nx = index_.nx(), ny = index_.ny();
  forCells(index_.column(cx - ex, -1, nx), index_.column(cx + ex, -1, nx), index_.row(cy - ey, -1, ny),
           index_.row(cy + ey, -1, ny), nextMark(), f);
}

std::vector<Contact> ContactChecker::contacts(const Pose2& X_WB, const Footprint& fp) const {
  std::vector<Contact> out;
  const detail::OrientedRect r = footprintRect(X_WB, fp);
  double ex, ey;
  detail::rectAabbHalf(r, ex, ey);
  forFootprintCells(r.cx, r.cy, ex, ey, [&](std::uint32_t id) {
    if (overlaps(*grid_, id, r, fp.height_m))
      out.push_back(Contact{static_cast<int>(grid_->kind(id)), static_cast<int>(grid_->indexOf(id))});
  });
  std::sort(out.begin(), out.end(),
            [](const Contact& a, const Contact& b) { return a.kind != b.kind ? a.kind < b.kind : a.index < b.index; });
  return out;
}

bool ContactChecker::inContact(const Pose2& X_WB, const Footprint& fp) const {
  // Same tests as contacts(), without building the list.
  const detail::OrientedRect r = footprintRect(X_WB, fp);
  double ex, ey;
  detail::rectAabbHalf(r, ex, ey);
  bool any = false;
  forFootprintCells(r.cx, r.cy, ex, ey, [&](std::uint32_t id) { any = any || overlaps(*grid_, id, r, fp.height_m); });
  return any;
}

double ContactChecker::holeFraction(const Pose2& X_WB, const Footprint& fp) const {
  if (world_.holes.empty()) return 0.0;
  const detail::OrientedRect r = footprintRect(X_WB, fp);
  double ex, ey;
  detail::rectAabbHalf(r, ex, ey);
  std::vector<std::uint32_t> holes;
  forFootprintCells(r.cx, r.cy, ex, ey, [&](std::uint32_t id) {
    if (grid_->kind(id) == Kind::Hole) holes.push_back(grid_->indexOf(id));
  });
  if (holes.empty()) return 0.0;
  // Sample points at the centres of a kHoleSamplesX x kHoleSamplesY grid of equal cells; a point
  // over several overlapping pits counts once.
  int over = 0;
  for (int i = 0; i < kHoleSamplesX; ++i) {
    const double lx = (-0.5 + (i + 0.5) / kHoleSamplesX) * 2.0 * r.hx;
    for (int j = 0; j < kHoleSamplesY; ++j) {
      const double ly = (-0.5 + (j + 0.5) / kHoleSamplesY) * 2.0 * r.hy;
      const double px = r.cx + r.c * lx - r.s * ly, py = r.cy + r.s * lx + r.c * ly;
      for (const std::uint32_t h : holes)
        if (detail::pointInRect(holeRect(world_.holes[h]), px, py)) {
          ++over;
          break;
        }
    }
  }
  return static_cast<double>(over) / (kHoleSamplesX * kHoleSamplesY);
}

double ContactChecker::clearance(const Pose2& X_WB, const Footprint& fp, double search_radius_m) const {
  const detail::OrientedRect r = footprintRect(X_WB, fp);
  double best = search_radius_m;
  auto test = [&](std::uint32_t id) { best = std::min(best, distanceTo(*grid_, id, r, fp.height_m)); };
  // A world of a few obstacles: testing them all is cheaper than walking rings of cells (and
  // gives the same minimum: the rings only skip obstacles farther than it).
  constexpr std::uint32_t kScanAll = 32;
  if (grid_->size() <= kScanAll) {
    for (std::uint32_t id = 0; id < grid_->size() && best > 0.0; ++id) test(id);
    return best <= 0.0 ? 0.0 : std::min(best, search_radius_m);
  }
  for (int layer = 0; layer < GridIndex::kLayers; ++layer)
    for (std::uint32_t id : index_.outside(layer)) test(id);
  if (best <= 0.0) return 0.0;

  // Rings of cells around the footprint's cell range: a cell k rings out is at least (k - 1) cells
  // away from the footprint's bounding box, so once that exceeds `best` nothing closer remains.
  // Clamping the range to one cell outside the grid keeps the ring bound valid (a footprint
  // further out is only further from every cell) and bounds the loop.
  double ex, ey;
  detail::rectAabbHalf(r, ex, ey);
  const int nx = index_.nx(), ny = index_.ny();
  const long long cx0 = index_.column(r.cx - ex, -1, nx), cx1 = index_.column(r.cx + ex, -1, nx);
  const long long cy0 = index_.row(r.cy - ey, -1, ny), cy1 = index_.row(r.cy + ey, -1, ny);
  const double cell_m = index_.cellSize();
  const std::uint32_t mark = nextMark();
  for (long long k = 0;; ++k) {
    if (static_cast<double>(k - 1) * cell_m > best) break;
    const long long ax0 = cx0 - k, ax1 = cx1 + k, ay0 = cy0 - k, ay1 = cy1 + k;
    // Ring = rows ay0 and ay1 in full, plus columns ax0 and ax1 in between.
    auto run = [&](long long x_lo, long long x_hi, long long y_lo, long long y_hi) {
      if (x_hi < 0 || y_hi < 0 || x_lo >= nx || y_lo >= ny || x_lo > x_hi || y_lo > y_hi) return;
      forCells(static_cast<int>(std::max(x_lo, 0LL)), static_cast<int>(std::min<long long>(x_hi, nx - 1)),
               static_cast<int>(std::max(y_lo, 0LL)), static_cast<int>(std::min<long long>(y_hi, ny - 1)), mark, test);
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
    if (ax0 <= 0 && ay0 <= 0 && ax1 >= nx - 1 && ay1 >= ny - 1) break;  // the whole grid is covered
  }
  return std::min(best, search_radius_m);
}

ClearanceBound::ClearanceBound(const Footprint& fp)
    : corner_radius_m_(fp.cornerRadius_m()),
      clearance_last_m_(-std::numeric_limits<double>::infinity()) {}

void ClearanceBound::set(const Pose2& X_WB, double clearance_m) {
  X_last_ = X_WB;
  clearance_last_m_ = clearance_m;
}

bool ClearanceBound::above(const Pose2& X_WB, double level_m) const {
  // The turn is at most |dyaw| and at most pi (wrapping the difference would be exact but costs
  // an fmod per call; the looser bound only matters at the +-pi seam).
  const double turn_rad = std::min(std::abs(X_WB.yaw_rad - X_last_.yaw_rad), kPi);
  const double moved_m = (X_WB.position() - X_last_.position()).norm() + corner_radius_m_ * turn_rad;
  // The margin covers the rounding of the exact clearances (far below a micrometre).
  constexpr double kMargin_m = 1e-9;
  return clearance_last_m_ - moved_m - kMargin_m > level_m;
}

bool ContactGuard::inContact(const ContactChecker& checker, const Pose2& X_WB) {
  if (bound_.above(X_WB, 0.0)) return false;
  if (plain_calls_left_ > 0) {
    --plain_calls_left_;
    return checker.inContact(X_WB, fp_);
  }
  const double clearance_m = checker.clearance(X_WB, fp_, kProbe_m);
  bound_.set(X_WB, clearance_m);
  if (clearance_m >= kNear_m) return false;
  plain_calls_left_ = kPlainCallsNear;
  return checker.inContact(X_WB, fp_);
}

}  // namespace ibis::world
