#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "ibis/control/goal_heading.h"
#include "ibis/control/speed.h"

using namespace ibis;
using namespace ibis::control;

TEST(GoalHeading, BearingErrorIsWrappedAndSigned) {
  EXPECT_NEAR(goalHeadingError(Pose2{0, 0, 0}, Vec2(10, 10)), kPi / 4, 1e-12);
  EXPECT_NEAR(goalHeadingError(Pose2{0, 0, kPi / 2}, Vec2(-10, 0)), kPi / 2, 1e-12);  // goal on the left
  EXPECT_NEAR(goalHeadingError(Pose2{1, 1, 0}, Vec2(1, -5)), -kPi / 2, 1e-12);        // goal on the right
  // yaw 3.0, bearing -3.0: the short way is +0.283 rad, not -6.0
  EXPECT_NEAR(goalHeadingError(Pose2{0, 0, 3.0}, Vec2(std::cos(-3.0), std::sin(-3.0))), 2 * kPi - 6.0, 1e-12);
}

TEST(GoalHeading, GoalToTheLeftMakesTheRightWheelFaster) {
  HeadingParams p;  // K = 1 /s
  const double B = 0.98;
  const WheelSpeeds u = goalHeadingWheels(0.3, p, B);
  EXPECT_GT(u.right_mps, u.left_mps);
  EXPECT_NEAR(u.right_mps, 0.5 * 1.0 * 0.3 * B, 1e-12);
  EXPECT_NEAR(u.left_mps, -u.right_mps, 1e-12);  // no forward part
  const WheelSpeeds r = goalHeadingWheels(-0.2, p, B);
  EXPECT_GT(r.left_mps, r.right_mps);
  const WheelSpeeds sat = goalHeadingWheels(2.0, p, B);  // saturates at omega_max
  EXPECT_NEAR(sat.right_mps - sat.left_mps, p.omega_max_radps * B, 1e-12);
}

TEST(Speed, FullInTheOpenReducedNearGoalAndObstacles) {
  SpeedParams p;  // goal slowdown 3 m, obstacle stop 1.2 m / slowdown 6 m (pinned below)
  p.obstacle_slowdown_distance_m = 6.0;
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_DOUBLE_EQ(speedLaw(20.0, inf, 1.4, p), 1.4);
  EXPECT_DOUBLE_EQ(speedLaw(20.0, 7.0, 1.4, p), 1.4);            // obstacle beyond the slowdown distance
  EXPECT_NEAR(speedLaw(1.5, inf, 1.4, p), 0.7, 1e-12);           // 1.5 / 3
  EXPECT_NEAR(speedLaw(20.0, 3.6, 1.4, p), 0.7, 1e-12);          // (3.6 - 1.2) / 4.8
  EXPECT_NEAR(speedLaw(1.5, 3.6, 1.4, p), 0.35, 1e-12);          // both
  EXPECT_DOUBLE_EQ(speedLaw(20.0, 1.0, 1.4, p), 0.0);            // inside the stop distance
  EXPECT_GT(speedLaw(0.5, inf, 1.4, p), 0.0);                    // still moving at the reach radius
  // Proximity beside the path: m + (1 - m) c / c1, here m = 0.3, c1 = 4 m.
  p.proximity_speed_min = 0.3;
  p.proximity_slowdown_m = 4.0;
  EXPECT_NEAR(speedLaw(20.0, inf, 1.0, 1.4, p), 1.4 * (0.3 + 0.7 * 0.25), 1e-12);
  EXPECT_NEAR(speedLaw(20.0, 3.6, 3.0, 1.4, p), 0.7, 1e-12);  // the corridor factor 0.5 is lower
  EXPECT_DOUBLE_EQ(speedLaw(20.0, inf, inf, 1.4, p), 1.4);
  // Footprint clearance: beside the body (|y| - 0.425), ahead of it (x - 0.65), corner (hypot);
  // points behind the centre do not count.
  const Vec2 side(0.2, 1.425), corner(1.65, 1.425), behind(-1.0, 0.5);
  EXPECT_NEAR(nearestClearance(&side, 1, 0.65, 0.425), 1.0, 1e-12);
  EXPECT_NEAR(nearestClearance(&corner, 1, 0.65, 0.425), std::sqrt(2.0), 1e-12);
  EXPECT_TRUE(std::isinf(nearestClearance(&behind, 1, 0.65, 0.425)));
  const WheelSpeeds u = speedWheels(1.4, p);
  EXPECT_NEAR(u.left_mps, 0.4 * 1.4, 1e-12);  // (1 - sigma) V, sigma = 0.6
  EXPECT_DOUBLE_EQ(u.left_mps, u.right_mps);
}

// The goal ramp's floor (speed.goal_speed_factor_min): off, V falls linearly to 0 at the goal;
// with a floor of 0.5 it keeps half the speed inside half the slowdown distance, and the ramp
// above it is the study's. The obstacle and proximity factors still apply on top.
TEST(Speed, TheGoalRampsFloorKeepsTheLastMetresMoving) {
  SpeedParams p;  // goal slowdown 3 m
  p.goal_slowdown_distance_m = 3.0;
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_NEAR(speedLaw(0.6, inf, 1.4, p), 1.4 * 0.2, 1e-12);  // 0.6 / 3
  p.goal_speed_factor_min = 0.5;
  EXPECT_NEAR(goalSpeedFactor(0.6, p), 0.5, 1e-12);
  EXPECT_NEAR(goalSpeedFactor(0.0, p), 0.5, 1e-12);
  EXPECT_NEAR(goalSpeedFactor(2.4, p), 0.8, 1e-12);  // above the floor: the study's ramp
  EXPECT_DOUBLE_EQ(goalSpeedFactor(20.0, p), 1.0);
  EXPECT_NEAR(speedLaw(0.6, inf, 1.4, p), 1.4 * 0.5, 1e-12);
  EXPECT_DOUBLE_EQ(speedLaw(0.6, 1.0, 1.4, p), 0.0) << "an obstacle inside the stop distance still stops it";
}

// speed.passage_side_gap_m: walls beside the body on both sides (a 1.9 m corridor: 0.525 m from
// each side) make a passage; one wall alone, a wall farther than the gap, or points only ahead
// or behind the body's length do not.
TEST(Speed, APassageNeedsObstaclesBesideTheBodyOnBothSides) {
  const double hl = 0.65, hw = 0.425;
  std::vector<Vec2> left, right;
  for (int i = -10; i <= 10; ++i) {
    left.emplace_back(0.1 * i, 0.95);
    right.emplace_back(0.1 * i, -0.95);
  }
  std::vector<Vec2> both = left;
  both.insert(both.end(), right.begin(), right.end());
  EXPECT_TRUE(inPassage(both.data(), both.size(), hl, hw, 0.6));
  EXPECT_FALSE(inPassage(both.data(), both.size(), hl, hw, 0.5)) << "0.525 m from each side";
  EXPECT_FALSE(inPassage(left.data(), left.size(), hl, hw, 1.5)) << "one side only";
  const std::vector<Vec2> ahead_behind{{1.0, 0.9}, {-1.0, -0.9}};
  EXPECT_FALSE(inPassage(ahead_behind.data(), ahead_behind.size(), hl, hw, 1.5)) << "not beside the body";
  EXPECT_FALSE(inPassage(both.data(), 0, hl, hw, 1.5));
}

TEST(Speed, NearestObstacleOnlyInThePathCorridor) {
  const Vec2 pts[] = {{3.0, 0.5}, {2.0, 1.0}, {-1.0, 0.0}, {5.0, -0.7}, {1.5, -0.76}};
  EXPECT_DOUBLE_EQ(nearestInCorridor(pts, 5, 0.75), 3.0);
  EXPECT_TRUE(std::isinf(nearestInCorridor(pts, 0, 0.75)));
  EXPECT_DOUBLE_EQ(nearestInCorridor(pts, 5, 1.0), 1.5);
}
