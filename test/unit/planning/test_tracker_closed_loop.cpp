// The path tracker closing the loop through the skid-steer platform model (lag, acceleration
// limit, slip): bounded cross-track error on a straight line and on a circle, and the exact
// optimum of the paper world driven to the goal without touching an obstacle.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>

#include "ibis/control/path_tracker.h"
#include "ibis/planning/visibility_graph.h"
#include "ibis/robot/platform.h"
#include "ibis/world/contact.h"

namespace ibis::planning {
namespace {

/// Distance from p to the polyline.
double distanceToPath(const std::vector<Vec2>& path, const Vec2& p) {
  double best = 1e9;
  for (std::size_t i = 1; i < path.size(); ++i) {
    const Vec2 a = path[i - 1], ab = path[i] - a;
    const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
    best = std::min(best, (a + t * ab - p).norm());
  }
  return best;
}

struct LoopResult {
  double max_error_after_m{0.0};  ///< max cross-track error after the settle time
  double time_s{0.0};
  bool finished{false};
  Pose2 final_pose;
  int contacts{0};
  double min_clearance_m{1e9};  ///< smallest body-obstacle distance (world given)
};

LoopResult drive(const std::vector<Vec2>& path, const Pose2& X0, double settle_s, double t_max_s,
                 const world::World* w = nullptr) {
  const robot::PlatformParams pp;
  robot::SkidSteerPlatform robot(pp, X0);
  control::PathTracker tracker(control::PathTrackerParams{}, pp.body.track_m);
  std::optional<world::ContactChecker> checker;
  if (w) checker.emplace(*w);
  LoopResult r;
  const double dt = 0.01;
  for (double t = 0.0; t < t_max_s; t += dt) {
    const Pose2 X = robot.state().X_WB;
    const WheelSpeeds u = tracker.step(X, path, dt);
    if (tracker.finished()) {
      r.finished = true;
      r.time_s = t;
      break;
    }
    robot.step({u.left_mps, u.right_mps}, dt);
    if (t > settle_s) r.max_error_after_m = std::max(r.max_error_after_m, distanceToPath(path, robot.state().X_WB.position()));
    if (checker) {
      if (checker->inContact(robot.state().X_WB, pp.footprint())) ++r.contacts;
      r.min_clearance_m = std::min(r.min_clearance_m, checker->clearance(robot.state().X_WB, pp.footprint(), 5.0));
    }
  }
  r.final_pose = robot.state().X_WB;
  return r;
}

TEST(PathTrackerClosedLoop, StraightLineFromAnOffset) {
  // 0.5 m off the line and 0.2 rad off its heading: converges, then stays within 3 cm.
  const std::vector<Vec2> path{{0.0, 0.0}, {30.0, 0.0}};
  const LoopResult r = drive(path, {0.0, 0.5, 0.2}, 8.0, 60.0);
  EXPECT_TRUE(r.finished);
  EXPECT_LT(r.max_error_after_m, 0.03);
  EXPECT_LE((r.final_pose.position() - path.back()).norm(), 0.5);
  // 30 m at the 1.4 m/s cap is 21.4 s; the goal slowdown and the start add a few seconds.
  EXPECT_GT(r.time_s, 21.4);
  EXPECT_LT(r.time_s, 30.0);
}

TEST(PathTrackerClosedLoop, Circle) {
  // Radius 5 m, one lap sampled every 2 deg. Pure pursuit on a circle has no steady-state
  // offset (the arc through the robot tangent to its heading that meets the circle again at the
  // lookahead distance is the circle itself); what remains is the wheel lag and the slip.
  std::vector<Vec2> path;
  for (int k = 0; k <= 180; ++k) {
    const double a = -0.5 * kPi + 2.0 * kPi * k / 180.0;
    path.emplace_back(5.0 * std::cos(a), 5.0 + 5.0 * std::sin(a));
  }
  path.emplace_back(1.5, 0.0);  // a short run-out past the lap so the end is not the start
  const LoopResult r = drive(path, {0.0, 0.0, 0.0}, 3.0, 60.0);
  EXPECT_TRUE(r.finished);
  EXPECT_LT(r.max_error_after_m, 0.1);
}

TEST(PathTrackerClosedLoop, DrivesThePaperOptimumWithoutContact) {
  // The optimum touches the inflated obstacles (disc radius = half-diagonal 0.777 m). Driven
  // along it, the body's side faces an obstacle at half-width 0.425 m: 0.35 m of slack that the
  // tracking error (corner cutting, lag, slip) must not use up.
  const world::World w = world::loadWorld(std::string(IBIS_SOURCE_DIR) + "/maps/paper.yaml");
  const auto opt = exactShortestPath(w, w.start.position(), w.goal_m, footprintRadius(Footprint{}));
  ASSERT_TRUE(opt);
  const LoopResult res = drive(opt->polyline, w.start, 3.0, 100.0, &w);
  EXPECT_TRUE(res.finished);
  EXPECT_EQ(res.contacts, 0);
  EXPECT_GT(res.min_clearance_m, 0.15);
  EXPECT_LT(res.max_error_after_m, 0.2);
  EXPECT_LE((res.final_pose.position() - w.goal_m).norm(), 0.5);
  // At the 1.4 m/s cap the 26 m take 18.6 s; ramp-up and the goal slowdown add about 2 s.
  EXPECT_GT(res.time_s, opt->length_m / 1.4);
  EXPECT_LT(res.time_s, opt->length_m / 1.4 + 4.0);
}

}  // namespace
}  // namespace ibis::planning
