#pragma once
/// The planning clearance model. The IBIS platform turns in place (skid steer), so a plan is a
/// curve in R^2 for the body origin and the body is replaced by the disc that contains it at every
/// yaw: radius r = half-diagonal of the footprint (0.777 m for 1.3 x 0.85) + margin. The
/// configuration-space obstacles are then Minkowski sums with that disc:
///  - ground boxes, overhangs whose bottom is not above the robot's top, and holes (pits):
///    rectangles inflated by r (rounded rectangles);
///  - cylinders that reach below the robot's top: discs of radius R + r.
/// The body origin must also keep r from the world bounds (the free bounds are shrunk by r).
/// Touching (distance exactly r) counts as free: an optimal path runs along the inflated boundary.
#include <string>
#include <vector>

#include "ibis/core/geometry.h"
#include "ibis/world/contact.h"
#include "ibis/world/grid_index.h"
#include "ibis/world/world.h"

namespace ibis::planning {

/// Tolerance of the free-space tests [m]: a point at distance r - kTouchTolerance_m still counts as
/// touching (tangent points computed in floating point land within ~1e-12 m of the boundary).
constexpr double kTouchTolerance_m = 1e-9;

/// Half-diagonal of the footprint measured from the body origin (the radius of the smallest disc
/// centred at the origin that contains the body at every yaw).
[[nodiscard]] double footprintRadius(const Footprint& fp);

class InflatedObstacles {
 public:
  /// A solid oriented rectangle (box, overhang or hole) before inflation.
  struct Rect {
    std::string name;
    Vec2 centre_m{0.0, 0.0};
    double c{1.0}, s{0.0};    ///< cos/sin of the yaw
    double hx{0.5}, hy{0.5};  ///< half extents along the rectangle's own axes
    /// Corner k in W (k = 0..3, counter-clockwise from (+hx, +hy)).
    [[nodiscard]] Vec2 corner(int k) const;
  };
  /// A disc already inflated: radius = cylinder radius + r.
  struct Disc {
    std::string name;
    Vec2 centre_m{0.0, 0.0};
    double radius_m{1.0};
  };

  /// Cell size of the spatial index (world::GridIndex) that the free-space tests use by default.
  static constexpr double kDefaultIndexCell_m = 2.5;

  /// robot_height_m selects the obstacles the body can hit (z ranges overlapping [0, height],
  /// touching counts, as world::ContactChecker). The point, segment and arc tests look only at
  /// the obstacles a grid of index_cell_m cells lists near the query (the same answers as testing
  /// every obstacle, which index_cell_m = 0 does: the brute-force reference of the tests).
  InflatedObstacles(const world::World& world, double radius_m, double robot_height_m,
                    double index_cell_m = kDefaultIndexCell_m);

  [[nodiscard]] double radius() const { return radius_m_; }
  [[nodiscard]] const std::vector<Rect>& rects() const { return rects_; }
  [[nodiscard]] const std::vector<Disc>& discs() const { return discs_; }
  /// The world bounds shrunk by r: where the body origin may go.
  [[nodiscard]] const world::Bounds& freeBounds() const { return free_bounds_; }
  [[nodiscard]] const world::Bounds& worldBounds() const { return world_bounds_; }

  /// Signed clearance of the body origin: the smallest distance to an inflated obstacle boundary
  /// (>= 0 outside every obstacle; negative inside one). Bounds are not included. Every obstacle.
  [[nodiscard]] double clearance(const Vec2& p) const;
  /// Inside the free bounds and no closer than r - kTouchTolerance_m to any obstacle.
  [[nodiscard]] bool pointFree(const Vec2& p) const;
  /// Exact test of the straight segment a-b (not sampled): every point of it is free.
  [[nodiscard]] bool segmentFree(const Vec2& a, const Vec2& b) const;
  /// Exact test of the circular arc of centre c, radius rho from angle a0_rad sweeping
  /// sweep_rad (> 0 counter-clockwise, < 0 clockwise). skip_disc: index of a disc to ignore (the
  /// arc's own disc), -1 for none. Bounds are checked too.
  [[nodiscard]] bool arcFree(const Vec2& c, double rho, double a0_rad, double sweep_rad, int skip_disc = -1) const;
  /// True when the point lies deeper than kTouchTolerance_m inside rectangle `rect`'s inflation: a
  /// straight segment ending there is not free (a cheap necessary condition of segmentFree).
  [[nodiscard]] bool insideInflatedRect(std::size_t rect, const Vec2& p) const;
  /// True when some inflated obstacle reaches outside the free bounds (then the exact planner's
  /// optimality argument does not cover paths that would squeeze along the world edge).
  [[nodiscard]] bool touchesBounds() const;

 private:
  /// Obstacle ids of the index: rects 0..nr-1, then discs.
  [[nodiscard]] bool pointBlockedBy(std::uint32_t id, const Vec2& p) const;
  [[nodiscard]] bool segmentBlockedBy(std::uint32_t id, const Vec2& a, const Vec2& b) const;
  [[nodiscard]] bool arcBlockedBy(std::uint32_t id, const Vec2& c, double rho, double a0, double sweep,
                                  int skip_disc) const;

  double radius_m_;
  world::Bounds world_bounds_;
  world::Bounds free_bounds_;
  std::vector<Rect> rects_;
  std::vector<Disc> discs_;
  bool indexed_{false};
  world::GridIndex index_;
  std::vector<world::Aabb> boxes_;  ///< per id: the inflated obstacle's box as gridded
};

}  // namespace ibis::planning
