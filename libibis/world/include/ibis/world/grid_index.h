#pragma once
/// The one spatial index of ibis: a uniform 2D grid over a rectangle that lists, for every cell,
/// the items whose axis-aligned bounding box overlaps it. Ray casting, body contact, clearance
/// and the planner's exact free-space tests all query it; what an item is (an obstacle, an
/// inflated obstacle) is the caller's business: the grid only knows ids 0..n-1 and their boxes.
///
/// Items come in up to two layers (world::ObstacleGrid: solids, then holes), stored per cell one
/// after the other, so a query that needs only one layer never looks at the other. Items whose
/// box leaves the rectangle are not gridded: every query must test outside(layer) as well.
/// Storage is flat (CSR): one offset array and one id array, no allocation per query.
///
/// Queries return candidates, never answers: a superset of the items that can matter, so the
/// caller's exact test decides, and a result through the grid equals the brute-force result.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "ibis/world/world.h"

namespace ibis::world {

namespace detail {
/// Narrows [t_lo, t_hi] by the slab lo <= o + t d <= hi (a direction below 1e-12 is parallel);
/// false when the interval becomes empty.
inline bool clipToSlab(double o, double d, double lo, double hi, double& t_lo, double& t_hi) {
  if (std::abs(d) < 1e-12) return o >= lo && o <= hi;
  const double inv = 1.0 / d;
  double t1 = (lo - o) * inv, t2 = (hi - o) * inv;
  if (t1 > t2) std::swap(t1, t2);
  t_lo = std::max(t_lo, t1);
  t_hi = std::min(t_hi, t2);
  return t_lo <= t_hi;
}
}  // namespace detail

struct Aabb {
  double x_min_m{0.0}, x_max_m{0.0}, y_min_m{0.0}, y_max_m{0.0};
};

class GridIndex {
 public:
  static constexpr int kLayers = 2;
  GridIndex() = default;
  /// Items i = 0..boxes.size()-1 with their boxes; layer[i] in {0, 1} (empty: all in layer 0).
  /// Throws std::logic_error (IBIS_CHECK) on a non-positive cell size, empty area or > 16e6 cells.
  GridIndex(const Bounds& area, double cell_size_m, const std::vector<Aabb>& boxes,
            const std::vector<std::uint8_t>& layer = {});

  [[nodiscard]] int nx() const { return nx_; }
  [[nodiscard]] int ny() const { return ny_; }
  [[nodiscard]] double cellSize() const { return cell_m_; }
  [[nodiscard]] std::size_t itemCount() const { return n_items_; }
  [[nodiscard]] const std::vector<std::uint32_t>& outside(int layer = 0) const { return outside_[layer]; }
  [[nodiscard]] std::size_t cellIndex(int ix, int iy) const { return static_cast<std::size_t>(iy) * nx_ + ix; }
  /// Ids of the items of one cell in one layer: [begin, end).
  [[nodiscard]] const std::uint32_t* begin(std::size_t cell, int layer = 0) const {
    return items_.data() + offsets_[kLayers * cell + layer];
  }
  [[nodiscard]] const std::uint32_t* end(std::size_t cell, int layer = 0) const {
    return items_.data() + offsets_[kLayers * cell + layer + 1];
  }
  /// Cell column / row of a coordinate, clamped to [lo, hi] (e.g. -1 .. n for "one outside").
  [[nodiscard]] int column(double x, int lo, int hi) const { return clampCell((x - x0_) * inv_cell_, lo, hi); }
  [[nodiscard]] int row(double y, int lo, int hi) const { return clampCell((y - y0_) * inv_cell_, lo, hi); }
  /// The cell holding (x, y), or -1 when the point is outside the grid.
  [[nodiscard]] long long cellAt(double x, double y) const {
    const double fx = (x - x0_) * inv_cell_, fy = (y - y0_) * inv_cell_;
    if (!(fx >= 0.0 && fy >= 0.0 && fx < nx_ && fy < ny_)) return -1;
    return static_cast<long long>(cellIndex(static_cast<int>(fx), static_cast<int>(fy)));
  }

  /// Calls visit(cell) for the cells of columns [ix0, ix1] x rows [iy0, iy1] (clipped to the grid).
  template <class F>
  void forCellsInRange(int ix0, int ix1, int iy0, int iy1, F&& visit) const {
    ix0 = std::max(ix0, 0), iy0 = std::max(iy0, 0);
    ix1 = std::min(ix1, nx_ - 1), iy1 = std::min(iy1, ny_ - 1);
    for (int iy = iy0; iy <= iy1; ++iy)
      for (int ix = ix0; ix <= ix1; ++ix) visit(cellIndex(ix, iy));
  }
  /// Calls visit(cell) for every cell the box [x0, x1] x [y0, y1] overlaps.
  template <class F>
  void forCellsInBox(double x_lo, double x_hi, double y_lo, double y_hi, F&& visit) const {
    forCellsInRange(column(x_lo, -1, nx_), column(x_hi, -1, nx_), row(y_lo, -1, ny_), row(y_hi, -1, ny_), visit);
  }

  /// Walks the cells under the 2D line o + t d for t in [t_a, t_b] in order (Amanatides & Woo),
  /// calling visit(cell, t_exit) with the parameter where the line leaves the cell; visit returns
  /// false to stop. The part of [t_a, t_b] outside the grid is skipped. Every cell the line
  /// crosses is visited (a line along a cell edge visits one of the two sides: callers register
  /// items with a margin, see the constructor's users).
  template <class F>
  void walkLine(double ox, double oy, double dx, double dy, double t_a, double t_b, F&& visit) const;

 private:
  [[nodiscard]] static int clampCell(double f, int lo, int hi) {
    if (std::isnan(f)) return lo;  // a non-finite pose visits nothing (and never overflows a cast)
    return static_cast<int>(std::clamp(std::floor(f), static_cast<double>(lo), static_cast<double>(hi)));
  }
  static constexpr double kTinyDir = 1e-12;

  double cell_m_{1.0}, inv_cell_{1.0};
  double x0_{0.0}, y0_{0.0};
  int nx_{1}, ny_{1};
  std::size_t n_items_{0};
  std::vector<std::uint32_t> offsets_{0, 0, 0};  ///< kLayers * cells + 1 entries
  std::vector<std::uint32_t> items_;
  std::vector<std::uint32_t> outside_[kLayers];
};

template <class F>
void GridIndex::walkLine(double ox, double oy, double dx, double dy, double t_a, double t_b, F&& visit) const {
  const double gx1 = x0_ + nx_ * cell_m_, gy1 = y0_ + ny_ * cell_m_;
  if (!detail::clipToSlab(ox, dx, x0_, gx1, t_a, t_b) || !detail::clipToSlab(oy, dy, y0_, gy1, t_a, t_b)) return;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  int ix = clampCell((ox + t_a * dx - x0_) * inv_cell_, 0, nx_ - 1);
  int iy = clampCell((oy + t_a * dy - y0_) * inv_cell_, 0, ny_ - 1);
  const int step_x = dx > 0.0 ? 1 : -1, step_y = dy > 0.0 ? 1 : -1;
  double t_max_x = kInf, t_max_y = kInf, t_delta_x = kInf, t_delta_y = kInf;
  if (std::abs(dx) >= kTinyDir) {
    t_max_x = (x0_ + (ix + (step_x > 0 ? 1 : 0)) * cell_m_ - ox) / dx;
    t_delta_x = cell_m_ / std::abs(dx);
  }
  if (std::abs(dy) >= kTinyDir) {
    t_max_y = (y0_ + (iy + (step_y > 0 ? 1 : 0)) * cell_m_ - oy) / dy;
    t_delta_y = cell_m_ / std::abs(dy);
  }
  for (;;) {
    const double t_exit = std::min(t_max_x, t_max_y);
    if (!visit(cellIndex(ix, iy), t_exit) || t_exit >= t_b) return;
    if (t_max_x < t_max_y) {
      ix += step_x;
      if (ix < 0 || ix >= nx_) return;
      t_max_x += t_delta_x;
    } else {
      iy += step_y;
      if (iy < 0 || iy >= ny_) return;
      t_max_y += t_delta_y;
    }
  }
}

}  // namespace ibis::world
