#pragma once
/// Route guidance for sub-behaviour 1 (robust option robust.route_guidance; docs/worlds.md).
///
/// The study's goal-heading sub-behaviour steers straight for the goal; behind a wall, at the end
/// of a bent corridor or past a U, that is the wrong way and the follow behaviours must find the
/// detour by touch. With route guidance the controller keeps its own obstacle map: every obstacle
/// point it perceives (scanner beams, kept blind-sector points, rangefinder hazards, holes
/// included), placed in the world frame with the pose estimate, marks a cell of an MRPT occupancy
/// grid. Unseen cells count as free (the free-space assumption), so the first route is the straight
/// line and a route changes only where something was seen. MRPT's wavefront planner
/// (mrpt::nav::PlannerSimple2D, obstacles grown by a disc) gives the shortest route on the grid, and
/// the controller steers for the route point `lookahead_m` along it (the "carrot") with the route's
/// remaining length as the goal distance. Everything else (the speed law, the VFH, the
/// Braitenberg map, the WaterTank) is the study's structure, unchanged.
///
/// Pure function of the perceived points and the pose estimates: no ground truth.
#include <cstddef>
#include <memory>
#include <optional>
#include <vector>

#include "ibis/control/params.h"
#include "ibis/core/geometry.h"

namespace ibis::control {

class RouteGuide {
 public:
  explicit RouteGuide(const RouteParams& params);
  ~RouteGuide();
  RouteGuide(const RouteGuide&) = delete;
  RouteGuide& operator=(const RouteGuide&) = delete;

  /// Forget the map and the route (a new navigation); the operating area stays.
  void reset();

  /// The operating area (the mission's geofence, world frame): routes keep the robot's centre
  /// inset_m inside it. Without one the map is the start-goal box grown by margin_m.
  void setArea(const Vec2& min_W, const Vec2& max_W, double inset_m);

  /// Marks the cells of obstacle points given in the body frame of X_WB (the pose estimate).
  /// The grid is laid out on the first call from X_WB and goal_W.
  void observe(const Pose2& X_WB, const Vec2& goal_W, const Vec2* points_B, std::size_t n);

  /// The carrot and the goal distance along the route from X_WB (never below the straight
  /// distance), replanning when due. nullopt: no route (outside the grid, or no free route on the
  /// map): steer for the goal as the study does.
  struct Guidance {
    Vec2 carrot_W;
    double remaining_m{0.0};
  };
  [[nodiscard]] std::optional<Guidance> guide(const Pose2& X_WB, const Vec2& goal_W, double t_s);
  /// How much this step's replan changed the goal distance at the robot's pose (new route, or the
  /// straight line when none, minus the old). The WaterTank counts progress along one route: it
  /// is shifted by this, so that a longer route found is not read as the robot falling back.
  [[nodiscard]] double distanceJump_m() const { return jump_m_; }

  /// The marked cells within r_m of X_WB (their centres, in X_WB's body frame) appended to
  /// out_B: everything perceived near the robot, however long ago (the world is static).
  void occupiedNear(const Pose2& X_WB, double r_m, std::vector<Vec2>& out_B) const;

  /// The current route, world frame, from near the robot to the goal (empty: none).
  [[nodiscard]] const std::vector<Vec2>& route() const { return route_; }
  [[nodiscard]] std::size_t occupiedCells() const { return occupied_; }
  [[nodiscard]] std::size_t plans() const { return plans_; }

 private:
  void layOut(const Pose2& X_WB, const Vec2& goal_W);
  /// A new route_ (empty when there is none).
  void plan(const Pose2& X_WB, const Vec2& goal_W);
  [[nodiscard]] bool nearRoute(const Vec2& p_W) const;
  [[nodiscard]] std::optional<Guidance> along(const Pose2& X_WB) const;

  RouteParams params_;
  bool has_area_{false};
  Vec2 area_min_W_{0.0, 0.0}, area_max_W_{0.0, 0.0};
  double area_inset_m_{0.0};
  struct Grid;  // the MRPT occupancy grid (kept out of this header)
  std::unique_ptr<Grid> grid_;
  std::vector<Vec2> route_;
  std::size_t occupied_{0}, plans_{0};
  double last_plan_t_s_{-1e300};
  bool blocked_{false};  ///< a cell marked since the last plan lies on the route
  double jump_m_{0.0};
};

}  // namespace ibis::control
