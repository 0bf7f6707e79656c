#include "ibis/control/route_guide.h"

#include <algorithm>
#include <cmath>
#include <deque>

#include <mrpt/maps/COccupancyGridMap2D.h>
#include <mrpt/math/TPoint2D.h>
#include <mrpt/nav/planners/PlannerSimple2D.h>
#include <mrpt/poses/CPose2D.h>

#include "ibis/core/error.h"

namespace ibis::control {

namespace {
constexpr float kFree = 1.0F;      // an unseen cell: free (the free-space assumption)
constexpr float kOccupied = 0.0F;  // a cell with an obstacle point
// MRPT's planner grows obstacles only inside a two-cell rim of the grid and cannot start or end
// on it; the layout keeps the start, the goal and the route well inside.
constexpr int kRimCells = 3;
}  // namespace

struct RouteGuide::Grid {
  mrpt::maps::COccupancyGridMap2D map;
  [[nodiscard]] bool inside(const Vec2& p_W) const {
    const int cx = map.x2idx(p_W.x()), cy = map.y2idx(p_W.y());
    return cx >= kRimCells && cy >= kRimCells && cx < static_cast<int>(map.getSizeX()) - kRimCells &&
           cy < static_cast<int>(map.getSizeY()) - kRimCells;
  }
};

RouteGuide::RouteGuide(const RouteParams& params) : params_(params) {
  IBIS_CHECK(params.resolution_m > 0.0 && params.radius_m >= 0.0 && params.margin_m > 0.0 && params.lookahead_m > 0.0,
             "route guidance: resolution, margin and look-ahead must be > 0, the radius >= 0");
  route_.reserve(256);
}

RouteGuide::~RouteGuide() = default;

void RouteGuide::reset() {
  grid_.reset();
  route_.clear();
  occupied_ = plans_ = 0;
  last_plan_t_s_ = -1e300;
  blocked_ = false;
  jump_m_ = 0.0;
}

void RouteGuide::setArea(const Vec2& min_W, const Vec2& max_W, double inset_m) {
  IBIS_CHECK(min_W.x() < max_W.x() && min_W.y() < max_W.y() && inset_m >= 0.0, "route guidance: an empty operating area");
  has_area_ = true;
  area_min_W_ = min_W;
  area_max_W_ = max_W;
  area_inset_m_ = inset_m;
  grid_.reset();  // laid out again at the next step
}

void RouteGuide::layOut(const Pose2& X_WB, const Vec2& goal_W) {
  // The box of the start and the goal grown by the margin (the detours the map can hold), cut to
  // the operating area; the cells outside the area's inset are obstacles.
  const Vec2 p = X_WB.position();
  Vec2 lo = p.cwiseMin(goal_W) - Vec2::Constant(params_.margin_m);
  Vec2 hi = p.cwiseMax(goal_W) + Vec2::Constant(params_.margin_m);
  const bool cut = has_area_ && (lo.cwiseMax(area_min_W_).array() < hi.cwiseMin(area_max_W_).array()).all();
  if (cut) {
    lo = lo.cwiseMax(area_min_W_);
    hi = hi.cwiseMin(area_max_W_);
  }
  const double pad = (kRimCells + 2) * params_.resolution_m;
  grid_ = std::make_unique<Grid>();
  auto& map = grid_->map;
  map.setSize(static_cast<float>(lo.x() - pad), static_cast<float>(hi.x() + pad), static_cast<float>(lo.y() - pad),
              static_cast<float>(hi.y() + pad), static_cast<float>(params_.resolution_m), kFree);
  if (!cut) return;
  const Vec2 in_lo = area_min_W_ + Vec2::Constant(area_inset_m_), in_hi = area_max_W_ - Vec2::Constant(area_inset_m_);
  for (int cy = 0; cy < static_cast<int>(map.getSizeY()); ++cy)
    for (int cx = 0; cx < static_cast<int>(map.getSizeX()); ++cx) {
      const double x = map.idx2x(cx), y = map.idx2y(cy);
      if (x < in_lo.x() || x > in_hi.x() || y < in_lo.y() || y > in_hi.y()) map.setCell(cx, cy, kOccupied);
    }
}

bool RouteGuide::nearRoute(const Vec2& p_W) const {
  const double r = params_.radius_m + params_.resolution_m;
  return std::any_of(route_.begin(), route_.end(), [&](const Vec2& q) { return (q - p_W).squaredNorm() <= r * r; });
}

void RouteGuide::observe(const Pose2& X_WB, const Vec2& goal_W, const Vec2* points_B, std::size_t n) {
  if (!grid_) layOut(X_WB, goal_W);
  auto& map = grid_->map;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 p_W = X_WB.transformPoint(points_B[i]);
    const int cx = map.x2idx(p_W.x()), cy = map.y2idx(p_W.y());
    if (cx < 0 || cy < 0 || cx >= static_cast<int>(map.getSizeX()) || cy >= static_cast<int>(map.getSizeY())) continue;
    if (map.getCell(cx, cy) <= 0.5F) continue;  // marked before
    map.setCell(cx, cy, kOccupied);
    ++occupied_;
    if (!blocked_ && nearRoute(p_W)) blocked_ = true;
  }
}

void RouteGuide::occupiedNear(const Pose2& X_WB, double r_m, std::vector<Vec2>& out_B) const {
  if (!grid_) return;
  const auto& map = grid_->map;
  const Vec2 p = X_WB.position();
  const int x0 = std::max(0, map.x2idx(p.x() - r_m)), x1 = std::min(static_cast<int>(map.getSizeX()) - 1, map.x2idx(p.x() + r_m));
  const int y0 = std::max(0, map.y2idx(p.y() - r_m)), y1 = std::min(static_cast<int>(map.getSizeY()) - 1, map.y2idx(p.y() + r_m));
  for (int cy = y0; cy <= y1; ++cy)
    for (int cx = x0; cx <= x1; ++cx)
      if (map.getCell(cx, cy) <= 0.5F) {
        const Vec2 c(map.idx2x(cx), map.idx2y(cy));
        if ((c - p).squaredNorm() <= r_m * r_m) out_B.push_back(X_WB.inverseTransformPoint(c));
      }
}

void RouteGuide::plan(const Pose2& X_WB, const Vec2& goal_W) {
  ++plans_;
  route_.clear();
  if (!grid_->inside(X_WB.position()) || !grid_->inside(goal_W)) return;
  mrpt::nav::PlannerSimple2D planner;
  planner.occupancyThreshold = 0.5F;
  planner.minStepInReturnedPath = static_cast<float>(std::max(params_.resolution_m, 0.2));
  std::deque<mrpt::math::TPoint2D> path;
  // The robot beside a wall (or the goal close to one) sits inside the grown obstacles, where the
  // wavefront cannot start: try once more with half the disc before giving up.
  for (const double r : {params_.radius_m, 0.5 * params_.radius_m}) {
    planner.robotRadius = static_cast<float>(r);
    bool not_found = true;
    planner.computePath(grid_->map, mrpt::poses::CPose2D(X_WB.x_m, X_WB.y_m, 0.0),
                        mrpt::poses::CPose2D(goal_W.x(), goal_W.y(), 0.0), path, not_found);
    if (!not_found && !path.empty()) {
      route_.emplace_back(X_WB.position());
      for (const auto& q : path) route_.emplace_back(q.x, q.y);
      return;
    }
  }
}

std::optional<RouteGuide::Guidance> RouteGuide::along(const Pose2& X_WB) const {
  if (route_.size() < 2) return std::nullopt;  // no plan yet, or the last found no route
  // The route point nearest the robot, then the carrot lookahead_m further along.
  const Vec2 here = X_WB.position();
  std::size_t k = 0;
  double best = (route_[0] - here).squaredNorm();
  for (std::size_t i = 1; i < route_.size(); ++i) {
    const double d = (route_[i] - here).squaredNorm();
    if (d < best) {
      best = d;
      k = i;
    }
  }
  Guidance g;
  g.carrot_W = route_.back();
  bool carrot_set = false;
  double s_m = 0.0;
  for (std::size_t i = k; i + 1 < route_.size(); ++i) {
    const double seg = (route_[i + 1] - route_[i]).norm();
    if (!carrot_set && s_m + seg >= params_.lookahead_m) {
      g.carrot_W = route_[i] + (params_.lookahead_m - s_m) / seg * (route_[i + 1] - route_[i]);
      carrot_set = true;
    }
    s_m += seg;
  }
  g.remaining_m = std::sqrt(best) + s_m;
  return g;
}

std::optional<RouteGuide::Guidance> RouteGuide::guide(const Pose2& X_WB, const Vec2& goal_W, double t_s) {
  if (!grid_) layOut(X_WB, goal_W);
  const double straight_m = (goal_W - X_WB.position()).norm();
  auto distance = [&](const std::optional<Guidance>& g) { return g ? std::max(straight_m, g->remaining_m) : straight_m; };
  jump_m_ = 0.0;
  if (t_s - last_plan_t_s_ >= params_.replan_s || blocked_) {
    const double before_m = distance(along(X_WB));
    plan(X_WB, goal_W);
    last_plan_t_s_ = t_s;
    blocked_ = false;
    std::optional<Guidance> g = along(X_WB);
    jump_m_ = distance(g) - before_m;
    if (g) g->remaining_m = distance(g);
    return g;
  }
  std::optional<Guidance> g = along(X_WB);
  if (g) g->remaining_m = distance(g);
  return g;
}

}  // namespace ibis::control
