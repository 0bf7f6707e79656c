// The robust options of the controller (params.robust, docs/worlds.md#the-robust-controller):
// each test shows what the option changes against the study's behaviour, which stays the default.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "ibis/control/ibis_controller.h"
#include "ibis/control/water_tank.h"
#include "robot_build.h"
#include "synthetic_world.h"

using namespace ibis;
using namespace ibis::control;

namespace {

using test::Box;
using test::Cylinder;

/// Exact readings; a rangefinder echo closer than its minimum range is none (as the simulated units).
void sense(const SensorSuiteSpec& b, const Pose2& X_WB, const std::vector<Cylinder>& cyl, const std::vector<Box>& boxes,
           SensorFrame& f) {
  test::sense(b, X_WB, cyl, boxes, f, /*honour_min_range=*/true);
}

struct Fixture {
  SensorSuiteSpec build = test::ibisBuild();
  ControllerParams params;
  SensorFrame frame;
  ControllerInput in;
  Fixture() {
    in.sensors = &frame;
    in.health.rangefinder_failed.assign(7, false);
    params.detection.enabled = false;
  }
  ControllerOutput stepAt(IbisController& c, const Pose2& X, double t, const std::vector<Cylinder>& cyl,
                          const std::vector<Box>& boxes = {}) {
    sense(build, X, cyl, boxes, frame);
    in.t_s = t;
    in.X_WB_estimate = X;
    return c.step(in);
  }
};

/// Obstacle points (world frame) within r of c.
int pointsNear(const IbisController& c, const Pose2& X, const Vec2& centre, double r) {
  int n = 0;
  for (const Vec2& p : c.obstaclePoints()) n += (X.transformPoint(p) - centre).norm() < r ? 1 : 0;
  return n;
}

}  // namespace

// 1. Obstacle memory for the blind sectors: a cylinder seen at 45 deg, then beside the robot
// (out of the scanner's +-50 deg, between the side rangefinders' beams) is still an obstacle.
TEST(RobustOptions, BlindSectorMemoryKeepsAnObstacleThatLeftTheScannersView) {
  const std::vector<Cylinder> cyl{{Vec2(2.2, 1.5), 0.25, 1.0}};
  const Pose2 X0{0, 0, 0}, X1{1.5, 0, 0};  // at X1 the cylinder is 84 deg off the scanner, 1.25 m beside
  for (const bool memory : {false, true}) {
    Fixture fx;
    fx.in.goal_W = Vec2(30.0, 0.0);
    fx.params.robust.blind_memory_s = memory ? 10.0 : 0.0;
    IbisController ctrl(fx.params, fx.build);
    (void)fx.stepAt(ctrl, X0, 0.0, cyl);
    EXPECT_GT(pointsNear(ctrl, X0, cyl[0].c, 0.3), 0) << "seen from the start";
    (void)fx.stepAt(ctrl, Pose2{0.75, 0, 0}, 0.6, cyl);
    const ControllerOutput out = fx.stepAt(ctrl, X1, 1.2, cyl);
    if (memory) {
      EXPECT_GT(pointsNear(ctrl, X1, cyl[0].c, 0.3), 0) << "kept in the world frame";
      EXPECT_GT(ctrl.blindSectorPoints(), 0u);
    } else {
      EXPECT_EQ(pointsNear(ctrl, X1, cyl[0].c, 0.3), 0) << "the study forgets it";
      EXPECT_NEAR(out.speed_law_mps, 1.4, 1e-9) << "and drives on at the cap";
    }
  }
}

TEST(RobustOptions, BlindSectorMemorySlowsBesideTheObstacleAndForgetsIt) {
  const std::vector<Cylinder> cyl{{Vec2(2.2, 1.2), 0.25, 1.0}};
  Fixture fx;
  fx.in.goal_W = Vec2(30.0, 0.0);
  fx.params.robust.blind_memory_s = 2.0;
  IbisController ctrl(fx.params, fx.build);
  (void)fx.stepAt(ctrl, Pose2{0, 0, 0}, 0.0, cyl);
  const ControllerOutput beside = fx.stepAt(ctrl, Pose2{1.6, 0, 0}, 1.0, cyl);
  EXPECT_LT(beside.speed_law_mps, 1.4) << "the kept obstacle slows the robot (proximity)";
  // Past the memory time, and far behind, it is forgotten.
  (void)fx.stepAt(ctrl, Pose2{9.0, 0, 0}, 4.0, cyl);
  EXPECT_EQ(ctrl.blindSectorPoints(), 0u);
}

// 2. Body contact anywhere as a bumper event: the encoders read a stalled drive while the wheels
// are commanded forward (a side contact blocks the body and trips no bumper).
TEST(RobustOptions, StalledDriveIsABumperEventOnlyWithTheOption) {
  for (const bool option : {false, true}) {
    Fixture fx;
    fx.in.goal_W = Vec2(30.0, 0.0);
    fx.params.robust.contact_stop = option;
    IbisController ctrl(fx.params, fx.build);
    Mode last = Mode::Semiautonomy;
    double stopped_at = -1.0;
    for (int k = 0; k < 40; ++k) {
      const double t = 0.05 * k;
      fx.frame.odometry.t_s = t;
      fx.frame.odometry.left_wheel_mps = fx.frame.odometry.right_wheel_mps = 0.0;  // blocked
      last = fx.stepAt(ctrl, Pose2{}, t, {}).mode;
      if (last == Mode::EmergencyStop && stopped_at < 0.0) stopped_at = t;
    }
    if (option) {
      EXPECT_EQ(last, Mode::EmergencyStop);
      // Commanded from the first step (t = 0); stalled for 0.5 s from the second.
      EXPECT_NEAR(stopped_at, 0.55, 0.051);
    } else {
      EXPECT_EQ(last, Mode::Semiautonomy) << "the study stops only on the bumpers";
    }
  }
}

TEST(RobustOptions, ADriveThatFollowsItsCommandIsNoStall) {
  Fixture fx;
  fx.in.goal_W = Vec2(30.0, 0.0);
  fx.params.robust.contact_stop = true;
  IbisController ctrl(fx.params, fx.build);
  WheelSpeeds cmd;
  for (int k = 0; k < 100; ++k) {
    const double t = 0.05 * k;
    fx.frame.odometry.t_s = t;
    // a drive with a lag: half-way to the last command every step, from rest
    fx.frame.odometry.left_wheel_mps = 0.5 * (fx.frame.odometry.left_wheel_mps + cmd.left_mps);
    fx.frame.odometry.right_wheel_mps = 0.5 * (fx.frame.odometry.right_wheel_mps + cmd.right_mps);
    const ControllerOutput out = fx.stepAt(ctrl, Pose2{}, t, {});
    ASSERT_EQ(out.mode, Mode::Semiautonomy) << t;
    cmd = out.command;
  }
}

// 3. Leaving a follow behaviour on progress (best distance, DistBug): farther from the goal than
// at the switch, but with the way free far enough toward it, the robot hands back.
TEST(RobustOptions, BestDistanceRuleHandsBackWhereTheStudyKeepsFollowing) {
  for (const LeaveRule rule : {LeaveRule::Study, LeaveRule::BestDistance}) {
    WaterTankParams p;
    WaterTank tank(p, rule);
    (void)tank.update(10.0, 1.0, 0.05, Situation{});
    tank.setBehaviour(Behaviour::FollowObstacleLeft, 10.0);
    Situation s;
    s.obstacle_ahead = false;
    s.speed_mps = 0.8;
    s.goal_bearing_clear = false;  // along the wall: the goal is behind it
    s.goal_free_m = 0.8;
    (void)tank.update(9.0, 1.0, 0.05, s);  // best so far: 9 m
    (void)tank.update(11.0, 1.0, 0.05, s);  // round the wall's end, farther than at the switch
    s.goal_bearing_clear = true;             // past the end: the goal in sight, 6 m free
    s.goal_free_m = 6.0;
    const Behaviour b = tank.update(11.5, 1.0, 0.05, s);
    if (rule == LeaveRule::Study) {
      EXPECT_EQ(b, Behaviour::FollowObstacleLeft) << "11.5 m is not below the 10 m of the switch";
    } else {
      EXPECT_EQ(b, Behaviour::GoToGoalAvoid) << "11.5 - 6 = 5.5 m < best 9 m - 0.5";
      EXPECT_TRUE(tank.switchedLastStep());
    }
  }
}

TEST(RobustOptions, BestDistanceRuleDoesNotLeaveTowardAWallItMet) {
  WaterTank tank(WaterTankParams{}, LeaveRule::BestDistance);
  (void)tank.update(10.0, 1.0, 0.05, Situation{});
  tank.setBehaviour(Behaviour::FollowObstacleRight, 10.0);
  Situation s;
  s.speed_mps = 0.8;
  (void)tank.update(8.0, 1.0, 0.05, s);  // the hit point of a U's back wall: best 8 m
  s.goal_bearing_clear = true;           // at the U's mouth, 12 m out; the back wall 4 m ahead
  s.goal_free_m = 4.0;
  EXPECT_EQ(tank.update(12.0, 1.0, 0.05, s), Behaviour::FollowObstacleRight);  // 12 - 4 = 8, not < 7.5
  EXPECT_DOUBLE_EQ(tank.bestGoalDistance(), 8.0);
}

// The controller hands the free distance toward the goal to the WaterTank under the option.
TEST(RobustOptions, FollowLeaveOptionSelectsTheRule) {
  Fixture fx;
  fx.params.robust.follow_leave = "best_distance";
  fx.in.goal_W = Vec2(20.0, 0.0);
  IbisController ctrl(fx.params, fx.build);
  EXPECT_EQ(fx.stepAt(ctrl, Pose2{}, 0.0, {}).behaviour, Behaviour::GoToGoalAvoid);
}

// 4. The up-tilted rangefinder inside its minimum range: an overhang (a beam 0.72-0.9 m above the
// ground, below the robot's top, that the scanner passes under) seen near the minimum range,
// then lost under it, is kept, and the robot backs off instead of turning into it.
TEST(RobustOptions, OverhangLostInsideTheMinimumRangeIsKeptAndTheRobotBacksOff) {
  const std::vector<Box> beam{{1.55, 1.62, -2.0, 2.0, 0.72, 0.9}};
  for (const bool option : {false, true}) {
    Fixture fx;
    fx.in.goal_W = Vec2(0.0, 20.0);  // to the left: the robot wants to turn
    fx.params.robust.overhang_keep = option;
    IbisController ctrl(fx.params, fx.build);
    // FU (x 0.62, z 0.55, 20 deg up) meets the beam's face x = 1.55 at 0.99 m (> 0.5 m) from x = 0 ...
    const ControllerOutput far = fx.stepAt(ctrl, Pose2{0.0, 0, 0}, 0.0, {}, beam);
    EXPECT_EQ(ctrl.braitenberg().hazard(test::kFU).kind, HazardKind::Overhang);
    // ... near its minimum range at x = 0.4 (0.53 horizontal), and under it at x = 0.6.
    (void)fx.stepAt(ctrl, Pose2{0.4, 0, 0}, 0.4, {}, beam);
    EXPECT_EQ(ctrl.braitenberg().hazard(test::kFU).kind, HazardKind::Overhang);
    EXPECT_GT(ctrl.rememberedOverhangs(), 0u) << "the study remembers the overhang it saw";
    const ControllerOutput close = fx.stepAt(ctrl, Pose2{0.6, 0, 0}, 0.6, {}, beam);
    EXPECT_EQ(ctrl.braitenberg().hazard(test::kFU).kind, HazardKind::None) << "lost under the minimum range";
    (void)far;
    if (option) {
      EXPECT_TRUE(ctrl.backingOffOverhang()) << "kept inside the minimum range, in the turning sweep";
      EXPECT_LT(close.command.left_mps, 0.0);
      EXPECT_DOUBLE_EQ(close.command.left_mps, close.command.right_mps) << "straight back, no turn";
    } else {
      EXPECT_FALSE(ctrl.backingOffOverhang());
      EXPECT_GT(close.command.right_mps - close.command.left_mps, 0.1) << "the study turns toward the goal";
    }
  }
}

// 5. A deadlock: the robot makes no progress (held in place) with nothing in the path corridor
// ahead and an obstacle beside it on the left (seen by the side rangefinder only). The tank
// overflows; the study stays in goal-seeking (nothing ahead to follow), with robust.deadlock_follow
// the robot follows the obstacle beside it, on its own side.
TEST(RobustOptions, DeadlockFollowsTheObstacleBesideTheRobot) {
  const std::vector<Cylinder> beside{{Vec2(0.0, 1.6), 0.3, 1.0}};
  for (const bool option : {false, true}) {
    Fixture fx;
    fx.params.robust.deadlock_follow = option;
    fx.in.goal_W = Vec2(20.0, 0.0);
    IbisController ctrl(fx.params, fx.build);
    Behaviour last = Behaviour::GoToGoalAvoid;
    bool overflowed = false;
    double prev_level = 0.0;
    for (int k = 0; k <= 600 && last == Behaviour::GoToGoalAvoid; ++k) {
      const ControllerOutput out = fx.stepAt(ctrl, Pose2{}, 0.05 * k, beside);
      overflowed = overflowed || out.water_tank_level < prev_level;  // emptied on an overflow
      prev_level = out.water_tank_level;
      last = out.behaviour;
    }
    if (option) {
      EXPECT_EQ(last, Behaviour::FollowObstacleLeft);
    } else {
      EXPECT_TRUE(overflowed) << "the tank filled and overflowed";
      EXPECT_EQ(last, Behaviour::GoToGoalAvoid) << "nothing ahead: the study keeps seeking the goal";
    }
  }
}
