#include <gtest/gtest.h>

#include <cmath>

#include "ibis/control/wall_follow.h"
#include "ibis/control/water_tank.h"

using namespace ibis;
using namespace ibis::control;

namespace {
Situation blockedAhead(double bearing) { return Situation{true, bearing, false}; }
}  // namespace

TEST(WaterTankTest, FillsUnderNoProgressAndOverflowsAfterTheExpectedSteps) {
  WaterTankParams p;
  p.capacity_m = 2.9;
  p.k_exp = 0.5;
  p.leak_mps = 0.1;
  WaterTank tank(p);
  const double dt = 0.05, v_ref = 1.4;
  // net inflow per step with no progress: 0.5 * 1.4 * 0.05 - 0.1 * 0.05 = 0.03 m
  // -> overflow when 0.03 k >= 2.9, at k = 97 (after the first step, which only records e)
  (void)tank.update(10.0, v_ref, dt, blockedAhead(-0.3));
  int k = 0;
  Behaviour b = Behaviour::GoToGoalAvoid;
  while (b == Behaviour::GoToGoalAvoid && k < 1000) {
    b = tank.update(10.0, v_ref, dt, blockedAhead(-0.3));
    ++k;
    if (k == 50) EXPECT_NEAR(tank.level(), 1.5, 1e-9);
  }
  EXPECT_EQ(k, 97);
  EXPECT_EQ(b, Behaviour::FollowObstacleLeft);  // obstacle ahead, goal ahead-right
  EXPECT_TRUE(tank.switchedLastStep());
  EXPECT_DOUBLE_EQ(tank.level(), 0.0);  // emptied on the switch
  EXPECT_DOUBLE_EQ(tank.goalDistanceAtSwitch(), 10.0);
}

TEST(WaterTankTest, GoodProgressKeepsItEmptyAndLeakDrains) {
  WaterTank tank(WaterTankParams{});
  double e = 20.0;
  (void)tank.update(e, 1.4, 0.05, Situation{});
  for (int i = 0; i < 200; ++i) {
    e -= 1.4 * 0.05;  // full speed straight at the goal: progress > expected
    (void)tank.update(e, 1.4, 0.05, Situation{});
  }
  EXPECT_DOUBLE_EQ(tank.level(), 0.0);
  // partial progress: inflow 0.035 - 0.02 = 0.015 per step, minus leak 0.005 -> 0.01
  for (int i = 0; i < 10; ++i) {
    e -= 0.02;
    (void)tank.update(e, 1.4, 0.05, Situation{});
  }
  EXPECT_NEAR(tank.level(), 0.1, 1e-9);
}

TEST(WaterTankTest, SelectionByTheQualitativeSituation) {
  EXPECT_EQ(WaterTank::select(blockedAhead(-0.4)), Behaviour::FollowObstacleLeft);
  EXPECT_EQ(WaterTank::select(blockedAhead(0.4)), Behaviour::FollowObstacleRight);
  EXPECT_EQ(WaterTank::select(Situation{false, -0.4, true}), Behaviour::GoToGoalAvoid);

  WaterTankParams p;
  p.capacity_m = 0.1;
  WaterTank tank(p);
  (void)tank.update(10.0, 1.4, 0.05, Situation{});
  Behaviour b = Behaviour::GoToGoalAvoid;
  for (int i = 0; i < 10; ++i) b = tank.update(10.0, 1.4, 0.05, Situation{false, -0.4, false});
  EXPECT_EQ(b, Behaviour::GoToGoalAvoid);  // overflowed (no obstacle ahead): stays, tank emptied
  EXPECT_LT(tank.level(), 0.1);
  for (int i = 0; i < 10 && b == Behaviour::GoToGoalAvoid; ++i) b = tank.update(10.0, 1.4, 0.05, blockedAhead(0.4));
  EXPECT_EQ(b, Behaviour::FollowObstacleRight);
}

TEST(WaterTankTest, LeaveConditionReturnsToGoToGoalAvoid) {
  WaterTank tank(WaterTankParams{});  // leave_progress 0.5 m
  (void)tank.update(10.0, 1.4, 0.05, Situation{});
  tank.setBehaviour(Behaviour::FollowObstacleLeft, 10.0);
  EXPECT_EQ(tank.update(9.8, 1.4, 0.05, Situation{false, 0.2, true}), Behaviour::FollowObstacleLeft);  // too little progress
  EXPECT_EQ(tank.update(9.4, 1.4, 0.05, Situation{true, 0.2, false}), Behaviour::FollowObstacleLeft);  // goal not clear
  EXPECT_EQ(tank.update(9.4, 1.4, 0.05, Situation{false, 0.2, true}), Behaviour::GoToGoalAvoid);
  EXPECT_TRUE(tank.switchedLastStep());
  EXPECT_DOUBLE_EQ(tank.level(), 0.0);
}

TEST(WaterTankTest, OverflowWhileFollowingReturnsToGoToGoalAfterTheLargerCapacity) {
  WaterTankParams p;
  p.capacity_m = 0.29;
  p.follow_capacity_factor = 2.0;
  p.leak_mps = 0.0;
  WaterTank tank(p);
  (void)tank.update(10.0, 1.0, 0.1, Situation{});
  tank.setBehaviour(Behaviour::FollowObstacleRight, 10.0);
  // inflow 0.5 * 1.0 * 0.1 = 0.05 per step; follow capacity 0.58 -> overflow on step 12
  int k = 0;
  Behaviour b = Behaviour::FollowObstacleRight;
  while (b == Behaviour::FollowObstacleRight && k < 100) {
    b = tank.update(10.0, 1.0, 0.1, blockedAhead(0.3));
    ++k;
  }
  EXPECT_EQ(k, 12);
  EXPECT_EQ(b, Behaviour::GoToGoalAvoid);
}

TEST(WallFollowTest, KeepsTheObstacleAtTheSetDistanceOnItsSide) {
  FollowParams p;  // set 1.3 m, gain 0.6 rad/m, max 45 deg
  const double hw = 0.75;
  // wall on the left at 2.0 m: too far, turn toward it (left)
  const Vec2 far_wall[] = {{0.0, 2.0}, {1.0, 2.0}, {2.0, 2.1}};
  FollowResult r = followDirection(+1, far_wall, 3, p, hw);
  EXPECT_TRUE(r.wall_seen);
  EXPECT_NEAR(r.side_distance_m, 2.0, 1e-12);
  EXPECT_NEAR(r.direction_rad, 0.6 * 0.7, 1e-12);
  // wall on the left at 1.0 m: too close, turn away (right)
  const Vec2 near_wall[] = {{0.5, 1.0}};
  EXPECT_NEAR(followDirection(+1, near_wall, 1, p, hw).direction_rad, -0.6 * 0.3, 1e-12);
  // mirrored for follow-right
  const Vec2 right_wall[] = {{0.5, -2.0}};
  EXPECT_NEAR(followDirection(-1, right_wall, 1, p, hw).direction_rad, -0.6 * 0.7, 1e-12);
  // blocked ahead while following left: turn right, away
  const Vec2 ahead[] = {{2.0, 0.1}, {0.0, 1.3}};
  r = followDirection(+1, ahead, 2, p, hw);
  EXPECT_TRUE(r.front_blocked);
  EXPECT_NEAR(r.direction_rad, -deg2rad(60.0), 1e-12);
  // wall lost: arc toward its side
  EXPECT_NEAR(followDirection(+1, nullptr, 0, p, hw).direction_rad, deg2rad(30.0), 1e-12);
  EXPECT_NEAR(followDirection(-1, nullptr, 0, p, hw).direction_rad, -deg2rad(30.0), 1e-12);
}

// While following, the progress is the distance driven: a follow behaviour that keeps moving (even
// away from the goal, as out of a U-shaped trap) does not overflow; one that stalls does.
TEST(WaterTankTest, FollowingFillsOnlyWhenTheRobotStopsMoving) {
  WaterTankParams p;
  p.capacity_m = 0.29;
  p.follow_capacity_factor = 2.0;
  p.leak_mps = 0.0;
  WaterTank tank(p);
  (void)tank.update(10.0, 1.0, 0.1, Situation{});
  tank.setBehaviour(Behaviour::FollowObstacleRight, 10.0);
  Situation moving = blockedAhead(0.3);
  moving.speed_mps = 0.6;  // drives 0.06 m per step > expected 0.5 * 1.0 * 0.1 = 0.05
  double e = 10.0;
  for (int k = 0; k < 100; ++k) {
    e += 0.06;  // moving away from the goal
    EXPECT_EQ(tank.update(e, 1.0, 0.1, moving), Behaviour::FollowObstacleRight);
  }
  EXPECT_DOUBLE_EQ(tank.level(), 0.0);
  moving.speed_mps = 0.2;  // 0.02 m per step: inflow 0.03 per step, capacity 0.58 -> overflow on step 20
  int k = 0;
  Behaviour b = Behaviour::FollowObstacleRight;
  while (b == Behaviour::FollowObstacleRight && k < 100) {
    b = tank.update(e, 1.0, 0.1, moving);
    ++k;
  }
  EXPECT_EQ(k, 20);
  EXPECT_EQ(b, Behaviour::GoToGoalAvoid);
}
