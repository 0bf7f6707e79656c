// Route guidance (control/route_guide.h; robust.route_guidance): the controller's own obstacle
// map and MRPT's wavefront route over it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "ibis/control/footprint_guard.h"
#include "ibis/control/ibis_controller.h"
#include "ibis/control/route_guide.h"
#include "robot_build.h"
#include "synthetic_world.h"

using namespace ibis;
using namespace ibis::control;

namespace {

/// Points every 5 cm along a wall x = x_m, y in [y0, y1] (world frame = body frame at the origin).
std::vector<Vec2> wall(double x_m, double y0, double y1) {
  std::vector<Vec2> p;
  for (double y = y0; y <= y1 + 1e-9; y += 0.05) p.emplace_back(x_m, y);
  return p;
}

double nearestTo(const std::vector<Vec2>& route, const std::vector<Vec2>& points) {
  double d = std::numeric_limits<double>::infinity();
  for (const Vec2& q : route)
    for (const Vec2& p : points) d = std::min(d, (q - p).norm());
  return d;
}

double length(const std::vector<Vec2>& route) {
  double s = 0.0;
  for (std::size_t i = 1; i < route.size(); ++i) s += (route[i] - route[i - 1]).norm();
  return s;
}

}  // namespace

// Nothing seen: the free-space assumption makes the route the straight line, the carrot on it.
TEST(RouteGuide, WithNothingSeenTheRouteIsTheStraightLine) {
  RouteParams rp;
  RouteGuide guide(rp);
  const Pose2 X{0, 0, 0};
  const Vec2 goal(6.0, 0.0);
  guide.observe(X, goal, nullptr, 0);
  const auto g = guide.guide(X, goal, 0.0);
  ASSERT_TRUE(g.has_value());
  EXPECT_NEAR(g->carrot_W.x(), rp.lookahead_m, 0.15);
  EXPECT_NEAR(g->carrot_W.y(), 0.0, 0.15);
  EXPECT_NEAR(g->remaining_m, 6.0, 0.2);
  // Grid cells of 0.1 m: the wavefront's route may run a cell beside the line.
  for (const Vec2& q : guide.route()) EXPECT_NEAR(q.y(), 0.0, 0.16);
}

// A wall across the straight line, open 1 m above it and 3 m below: the route goes round the
// near end, keeps the disc's clearance from every point of the wall and ends at the goal.
TEST(RouteGuide, RoutesRoundASeenWallAtTheDiscsClearance) {
  RouteParams rp;
  RouteGuide guide(rp);
  const Pose2 X{0, 0, 0};
  const Vec2 goal(6.0, 0.0);
  const std::vector<Vec2> w = wall(3.0, -3.0, 1.0);
  guide.observe(X, goal, w.data(), w.size());
  const auto g = guide.guide(X, goal, 0.0);
  ASSERT_TRUE(g.has_value());
  const std::vector<Vec2>& route = guide.route();
  ASSERT_GE(route.size(), 3U);
  EXPECT_LT((route.back() - goal).norm(), 1e-9);
  double y_max = -1e9, y_min = 1e9;
  for (const Vec2& q : route) {
    y_max = std::max(y_max, q.y());
    y_min = std::min(y_min, q.y());
  }
  EXPECT_GT(y_max, 1.0 + rp.radius_m - 0.2) << "round the upper end";
  EXPECT_GT(y_min, -0.5) << "not round the lower end";
  // The grid is 0.1 m: a cell centre may lie up to a half diagonal nearer than the disc.
  EXPECT_GT(nearestTo(route, w), rp.radius_m - 0.1);
  // Longer than two straight legs through the wall's end could be, and remaining agrees with it.
  const double lower_bound = 2.0 * std::hypot(3.0, 1.0 + rp.radius_m - 0.1);
  EXPECT_GT(length(route), lower_bound);
  EXPECT_NEAR(g->remaining_m, length(route), 0.05);
  EXPECT_GT(g->carrot_W.y(), 0.3) << "the carrot leads up toward the open end";
}

// A wall marked after the first route lies on it: the guide replans at once (not at the next
// period) and reports how much longer the goal distance became, for the WaterTank.
TEST(RouteGuide, AWallOnTheRouteReplansAtOnceAndReportsTheJump) {
  RouteParams rp;
  rp.replan_s = 100.0;
  RouteGuide guide(rp);
  const Pose2 X{0, 0, 0};
  const Vec2 goal(6.0, 0.0);
  guide.observe(X, goal, nullptr, 0);
  const auto first = guide.guide(X, goal, 0.0);
  ASSERT_TRUE(first.has_value());
  EXPECT_EQ(guide.plans(), 1U);
  const std::vector<Vec2> w = wall(3.0, -3.0, 1.0);
  guide.observe(X, goal, w.data(), w.size());
  const auto second = guide.guide(X, goal, 0.05);
  ASSERT_TRUE(second.has_value());
  EXPECT_EQ(guide.plans(), 2U) << "blocked: replanned before the period";
  EXPECT_NEAR(guide.distanceJump_m(), second->remaining_m - first->remaining_m, 1e-9);
  EXPECT_GT(guide.distanceJump_m(), 1.0);
  const auto third = guide.guide(X, goal, 0.10);
  ASSERT_TRUE(third.has_value());
  EXPECT_EQ(guide.plans(), 2U) << "nothing new: no replan";
  EXPECT_EQ(guide.distanceJump_m(), 0.0);
}

// The operating area cuts the short way round (the upper end lies at its edge): the route takes
// the long way and every point of it keeps the inset inside the area.
TEST(RouteGuide, TheOperatingAreaKeepsTheRouteInside) {
  RouteParams rp;
  RouteGuide guide(rp);
  const double inset = 0.3;
  guide.setArea(Vec2(-3.0, -6.0), Vec2(9.0, 1.5), inset);
  const Pose2 X{0, 0, 0};
  const Vec2 goal(6.0, 0.0);
  const std::vector<Vec2> w = wall(3.0, -3.0, 1.0);
  guide.observe(X, goal, w.data(), w.size());
  ASSERT_TRUE(guide.guide(X, goal, 0.0).has_value());
  double y_min = 1e9;
  for (const Vec2& q : guide.route()) {
    EXPECT_LT(q.y(), 1.5 - inset - rp.radius_m + 0.1);
    y_min = std::min(y_min, q.y());
  }
  EXPECT_LT(y_min, -3.0) << "round the lower end";
}

// Walled in: no route; the controller then steers for the goal as the study does.
TEST(RouteGuide, NoRouteWhenTheGoalIsWalledIn) {
  RouteParams rp;
  RouteGuide guide(rp);
  const Pose2 X{0, 0, 0};
  const Vec2 goal(6.0, 0.0);
  std::vector<Vec2> box;
  for (double a = 0.0; a < 2.0 * kPi; a += 0.02) box.emplace_back(6.0 + 1.5 * std::cos(a), 1.5 * std::sin(a));
  guide.observe(X, goal, box.data(), box.size());
  EXPECT_FALSE(guide.guide(X, goal, 0.0).has_value());
  EXPECT_TRUE(guide.route().empty());
}

// In the controller: a wall across the way to the goal, open at its far (right) end. The study's
// sub-behaviour 1 pulls left toward the goal's side; with route guidance it turns right, toward
// the wall's open end, and the goal distance it reports stays the true one.
TEST(RouteGuide, TheControllerSteersForTheOpenEndOfAWall) {
  SensorSuiteSpec build = test::ibisBuild();
  const std::vector<test::Cylinder> none;
  const std::vector<test::Box> walls{{3.85, 4.15, -2.0, 7.0, 0.0, 1.2}};  // x = 4, y from -2 to 7
  SensorFrame frame;
  ControllerInput in;
  in.sensors = &frame;
  in.health.rangefinder_failed.assign(7, false);
  in.goal_W = Vec2(8.0, 1.0);
  in.X_WB_estimate = Pose2{0, 0, 0};
  test::sense(build, in.X_WB_estimate, none, walls, frame, /*honour_min_range=*/true);
  double turn[2] = {0.0, 0.0};
  for (const bool route : {false, true}) {
    ControllerParams p;
    p.detection.enabled = false;
    p.robust.route_guidance = route;
    IbisController c(p, build);
    const ControllerOutput out = c.step(in);
    turn[route ? 1 : 0] = out.sub_behaviour[0].right_mps - out.sub_behaviour[0].left_mps;  // > 0: left
    EXPECT_NEAR(out.goal_distance_m, (in.goal_W - in.X_WB_estimate.position()).norm(), 1e-12);
    if (route) {
      EXPECT_GT(c.routeGuide().occupiedCells(), 10U);
      ASSERT_FALSE(c.routeGuide().route().empty());
    }
  }
  EXPECT_GT(turn[0], 0.0) << "the study turns left, toward the goal";
  EXPECT_LT(turn[1], 0.0) << "the route turns right, round the open end";
}

// The footprint guard (control/footprint_guard.h; robust.footprint_guard).
namespace {
RobustParams guardParams() {
  RobustParams p;
  p.footprint_guard = true;
  return p;
}
}  // namespace

/// The reach of the guard's sweep straight ahead: the grown front after the stopping time of v
/// (v / decel + latency), as RobustParams documents it.
double straightReach_m(const BodySpec& body, const RobustParams& p, double v_mps) {
  return body.halfLength_m() + p.footprint_guard_margin_m +
         v_mps * (v_mps / p.footprint_guard_decel_mps2 + p.footprint_guard_latency_s);
}

// A wall 0.4 m ahead of the front face: driving on at 0.8 m/s would reach it within the stopping
// time. The guard keeps the turn and as much forward speed as stops in time (a quarter of it:
// 0.2 m/s reaches 0.89 m < 1.05 m; half, 0.4 m/s, reaches 1.11 m). Driving away is left alone.
TEST(FootprintGuard, KeepsTheTurnAndTheForwardShareThatStopsInTime) {
  const BodySpec body;  // 1.3 x 0.85 m
  const RobustParams p = guardParams();
  const FootprintGuard guard(p, body, 1.0);
  const double wall_x = body.halfLength_m() + 0.4;
  const std::vector<Vec2> ahead = wall(wall_x, -1.0, 1.0);
  const WheelSpeeds forward{1.0, 1.0}, turn_forward{0.6, 1.0}, backward{-0.5, -0.5};
  EXPECT_TRUE(guard.touches(ahead, forward));
  EXPECT_FALSE(guard.touches(ahead, backward));
  ASSERT_LT(straightReach_m(body, p, 0.2), wall_x);
  ASSERT_GT(straightReach_m(body, p, 0.4), wall_x);
  const WheelSpeeds g = guard.guard(ahead, turn_forward);
  EXPECT_NEAR(0.5 * (g.left_mps + g.right_mps), 0.25 * 0.8, 1e-12) << "a quarter of the forward speed";
  EXPECT_NEAR(g.right_mps - g.left_mps, turn_forward.right_mps - turn_forward.left_mps, 1e-12) << "the turn is kept";
  EXPECT_FALSE(guard.touches(ahead, g));
  const WheelSpeeds b = guard.guard(ahead, backward);
  EXPECT_EQ(b.left_mps, backward.left_mps);
  EXPECT_EQ(b.right_mps, backward.right_mps);
  // 1.2 m ahead: three quarters of 1 m/s stop in time (1.69 m), the full speed does not (2.25 m).
  const double farther_x = body.halfLength_m() + 1.2;
  ASSERT_LT(straightReach_m(body, p, 0.75), farther_x);
  ASSERT_GT(straightReach_m(body, p, 1.0), farther_x);
  const WheelSpeeds h = guard.guard(wall(farther_x, -1.0, 1.0), forward);
  EXPECT_NEAR(h.left_mps, 0.75, 1e-12);
  EXPECT_NEAR(h.right_mps, 0.75, 1e-12);
}

// A wall 0.2 m beside the rear half of the right side: the turn to the left swings the rear right
// corner into it, the turn to the right swings it away. The guard passes the second and replaces
// the first by a slower turn to the left whose sweep keeps off the wall. A point already inside
// the margin does not veto a motion that keeps its distance or moves away from it, only one that
// brings the body closer.
TEST(FootprintGuard, TheTurnOnTheSpotSweepsTheCorners) {
  const BodySpec body;
  const FootprintGuard guard(guardParams(), body, 1.0);
  std::vector<Vec2> beside;
  for (double x = -1.5; x <= -0.3; x += 0.05) beside.emplace_back(x, -(body.halfWidth_m() + 0.2));
  const WheelSpeeds left{-0.4, 0.4}, right{0.4, -0.4};
  EXPECT_TRUE(guard.touches(beside, left));
  EXPECT_FALSE(guard.touches(beside, right));
  const WheelSpeeds g = guard.guard(beside, left);
  EXPECT_NEAR(g.left_mps + g.right_mps, 0.0, 1e-12) << "still on the spot";
  EXPECT_GT(g.right_mps - g.left_mps, 0.0) << "still to the left";
  EXPECT_LT(g.right_mps - g.left_mps, left.right_mps - left.left_mps) << "but slower";
  EXPECT_FALSE(guard.touches(beside, g));
  // Within the 0.1 m margin, beside the front half of the left side: it may not come closer.
  const std::vector<Vec2> inside{Vec2(0.4, body.halfWidth_m() + 0.05)};
  EXPECT_FALSE(guard.touches(inside, WheelSpeeds{0.5, 0.5})) << "driving along it";
  EXPECT_FALSE(guard.touches(inside, WheelSpeeds{0.3, 0.0})) << "turning right: the front swings away from it";
  EXPECT_TRUE(guard.touches(inside, WheelSpeeds{0.0, 0.3})) << "turning left: the front swings toward it";
  const std::vector<Vec2> in_front{Vec2(body.halfLength_m() + 0.05, 0.0)};  // within the margin, ahead
  EXPECT_TRUE(guard.touches(in_front, WheelSpeeds{0.3, 0.3})) << "driving into it";
  EXPECT_FALSE(guard.touches(in_front, WheelSpeeds{-0.3, -0.3})) << "backing off it";
}

// In a passage 0.12 m wider than the body on each side (0.02 m more than the margin), a turn on
// the spot (either way) swings the grown corners into the walls at any rate (a quarter of it turns
// 0.1 rad in the stopping time: the grown corners move 7 cm out). With footprint_guard_creep_mps the guard creeps straight on
// (the walls end 1 m ahead, where the turn is free); without it, it stops. Something ahead
// vetoes the creep as well.
TEST(FootprintGuard, CreepsOnWhereTheWallsBesideBlockEveryTurn) {
  const BodySpec body;
  std::vector<Vec2> passage;
  for (double x = -2.0; x <= body.halfLength_m() + 1.0; x += 0.05)
    for (double side : {-1.0, 1.0}) passage.emplace_back(x, side * (body.halfWidth_m() + 0.12));
  RobustParams p = guardParams();
  const WheelSpeeds spin_left{-0.4, 0.4}, spin_right{0.4, -0.4};
  const FootprintGuard stopping(p, body, 1.0);
  for (const WheelSpeeds& spin : {spin_left, spin_right}) {
    const WheelSpeeds s = stopping.guard(passage, spin);
    EXPECT_EQ(s.left_mps, 0.0);
    EXPECT_EQ(s.right_mps, 0.0);
  }
  p.footprint_guard_creep_mps = 0.3;
  const FootprintGuard creeping(p, body, 1.0);
  const WheelSpeeds c = creeping.guard(passage, spin_left);
  EXPECT_EQ(c.left_mps, 0.3);
  EXPECT_EQ(c.right_mps, 0.3);
  std::vector<Vec2> closed = passage;
  for (const Vec2& q : wall(body.halfLength_m() + 0.2, -0.4, 0.4)) closed.push_back(q);
  const WheelSpeeds d = creeping.guard(closed, spin_left);
  EXPECT_EQ(d.left_mps, 0.0) << "a wall 0.2 m ahead: no creep";
  EXPECT_EQ(d.right_mps, 0.0);
}

// In the controller, with route guidance: the map keeps a wall the live points no longer show,
// and the guard checks against it.
TEST(FootprintGuard, WithRouteGuidanceTheMapKeepsWhatTheScanNoLongerShows) {
  RouteGuide guide(RouteParams{});
  const Pose2 X{0, 0, 0};
  const std::vector<Vec2> w = wall(0.0, -3.0, 3.0);  // a wall through the body's centre line x = 0 ...
  std::vector<Vec2> shifted;
  for (const Vec2& p : w) shifted.emplace_back(p.x() - 1.0, p.y());  // ... 1 m behind it
  guide.observe(X, Vec2(6.0, 0.0), shifted.data(), shifted.size());
  std::vector<Vec2> near;
  guide.occupiedNear(X, 1.2, near);
  ASSERT_FALSE(near.empty());
  for (const Vec2& p : near) {
    EXPECT_NEAR(p.x(), -1.0, 0.06);
    EXPECT_LE(p.norm(), 1.2);
  }
  const FootprintGuard guard(guardParams(), BodySpec{}, 1.0);
  EXPECT_TRUE(guard.touches(near, WheelSpeeds{-0.6, -0.6})) << "backing into the mapped wall";
  EXPECT_FALSE(guard.touches({}, WheelSpeeds{-0.6, -0.6})) << "without the map nothing is behind";
}
