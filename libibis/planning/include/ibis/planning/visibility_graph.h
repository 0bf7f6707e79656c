#pragma once
/// The exact shortest path for the disc clearance model (clearance.h): the optimum against which
/// the OMPL planners and the controllers are scored.
///
/// In the plane minus convex obstacles with smooth (circular) corners, a shortest path is a
/// sequence of segments tangent to the obstacle circles and arcs along them. Every inflated
/// obstacle is a union of circles and straight edges: a rounded rectangle has four corner circles
/// of radius r (its straight sides are the outer bitangents of adjacent corners), a cylinder one
/// circle of radius R + r. The graph's edges are the bitangents between these circles and the
/// tangents from the start and to the goal (radius-0 circles), free against every inflated
/// obstacle (so tangents through overlapping obstacles are rejected), joined on each circle by
/// arcs in the same turning direction. A* (Euclidean heuristic) searches it lazily, so that the
/// cost follows the part of the world the search explores, not the square of its obstacle count:
///  - a circle's tangents are built when the search first arrives on it (in a turning direction);
///  - a tangent whose end point lies inside its own rounded rectangle (one that cannot be a
///    supporting line of it) is dropped at once: the free test would reject it anyway;
///  - the free tests of a tangent and of the arc leading to it run only when the search pops
///    that edge (most edges are never popped: their f exceeds the optimum), through the spatial
///    index of InflatedObstacles.
/// Every test is exact and the same as a search over the whole graph would make, so the path is
/// the same (bit for bit, when the optimum is unique).
///
/// Exactness: optimal over all free paths when no inflated obstacle crosses the shrunk world
/// bounds (InflatedObstacles::touchesBounds() false); otherwise it is the shortest path that does
/// not bend at a crossing of an obstacle with the world edge (still free, possibly not optimal).
#include <limits>
#include <optional>
#include <vector>

#include "ibis/core/geometry.h"
#include "ibis/planning/clearance.h"
#include "ibis/world/world.h"

namespace ibis::planning {

struct ExactPath {
  double length_m{0.0};          ///< exact length (segments + arcs)
  /// Start, tangent points, goal; each arc replaced by its circumscribed polygon with steps of at
  /// most arc_step_rad (chords tangent to the circle: the polyline stays outside the inflated
  /// obstacle it wraps; it bulges out by rho (1 / cos(step / 2) - 1), 1.2 mm for rho = 1.27 m and
  /// 5 deg, and is longer than length_m by a relative step^2 / 12 at most).
  std::vector<Vec2> polyline;
  bool provably_optimal{true};   ///< false when touchesBounds() (see above)
  std::size_t tangents{0};       ///< tangent segments built (diagnostics)
  std::size_t segments_checked{0};  ///< tangent segments tested for freedom during the search
  std::size_t arcs_checked{0};   ///< arc edges tested during the search
};

struct ExactPathOptions {
  double arc_step_rad{deg2rad(5.0)};  ///< polyline step along arcs
  /// Wall-clock budget of the search [s]; the search gives up (ExactSearch::timed_out) past it.
  double time_limit_s{std::numeric_limits<double>::infinity()};
};

struct ExactSearch {
  std::optional<ExactPath> path;  ///< nullopt: no free path (or timed out)
  bool timed_out{false};          ///< the budget ran out before the search ended
};

/// The exact search with a time budget.
[[nodiscard]] ExactSearch searchExactShortestPath(const InflatedObstacles& obstacles, const Vec2& start,
                                                  const Vec2& goal, const ExactPathOptions& options = {});
/// nullopt when the start or the goal is not free or no free path exists (no time limit unless
/// options say so; a timed-out search is nullopt too).
[[nodiscard]] std::optional<ExactPath> exactShortestPath(const InflatedObstacles& obstacles, const Vec2& start,
                                                         const Vec2& goal, const ExactPathOptions& options = {});
/// Convenience: inflates the world's obstacles by radius_m for a robot of the given height.
[[nodiscard]] std::optional<ExactPath> exactShortestPath(const world::World& world, const Vec2& start,
                                                         const Vec2& goal, double radius_m,
                                                         double robot_height_m = Footprint{}.height_m);

/// Length of a polyline.
[[nodiscard]] double polylineLength(const std::vector<Vec2>& path);

}  // namespace ibis::planning
