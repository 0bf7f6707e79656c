// Recovery (robust.recovery_after_s, control/ibis_controller.h): a robot whose wheels have not
// turned for recovery_after_s in semiautonomy drives, for recovery_hold_s, the first safe move of a
// fixed list at recovery_speed_mps; before that, and with the option off, the command is the
// controller's own.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "ibis/control/footprint_guard.h"
#include "ibis/control/ibis_controller.h"
#include "robot_build.h"
#include "synthetic_world.h"

using namespace ibis;
using namespace ibis::control;

namespace {

/// The robot standing 0.3 m in front of a wall across its way (x = 1.1 .. 1.4, y -3 .. 3), the
/// goal beyond it on the left: the speed law stops it (the wall is inside the stop distance).
struct Pocket {
  SensorSuiteSpec build = test::ibisBuild();
  SensorFrame frame;
  ControllerInput in;
  Pocket() {
    const std::vector<test::Cylinder> none;
    const std::vector<test::Box> walls{{1.1, 1.4, -3.0, 3.0, 0.0, 1.2}};
    in.sensors = &frame;
    in.health.rangefinder_failed.assign(build.rangefinders.size(), false);
    in.goal_W = Vec2(5.0, 2.0);
    in.X_WB_estimate = Pose2{0, 0, 0};
    test::sense(build, in.X_WB_estimate, none, walls, frame, /*honour_min_range=*/true);
  }
  /// The wheels stand (the encoders read 0) at time t_s.
  void standAt(double t_s) {
    in.t_s = t_s;
    frame.odometry.t_s = t_s;
    frame.odometry.left_wheel_mps = frame.odometry.right_wheel_mps = 0.0;
  }
};

ControllerParams recoveryParams(double after_s) {
  ControllerParams p;
  p.detection.enabled = false;
  p.robust.footprint_guard = true;
  p.robust.recovery_after_s = after_s;
  p.robust.recovery_hold_s = 1.0;
  p.robust.recovery_speed_mps = 0.3;
  return p;
}

bool isRecoveryMove(const WheelSpeeds& u, double e) {
  auto ok = [e](double w) { return w == 0.0 || std::fabs(std::fabs(w) - e) < 1e-12; };
  return ok(u.left_mps) && ok(u.right_mps) && (u.left_mps != 0.0 || u.right_mps != 0.0);
}

}  // namespace

TEST(Recovery, AfterStandingStillItDrivesASafeMoveForTheHoldThenWaitsAgain) {
  Pocket world;
  const ControllerParams p = recoveryParams(1.0);
  ControllerParams off = p;
  off.robust.recovery_after_s = 0.0;
  IbisController c(p, world.build), plain(off, world.build);
  const FootprintGuard guard(p.robust, world.build.body, p.track_eff_factor * world.build.body.track_m);
  // The wall's points as the scanner sees them (body frame), for checking the moves' safety.
  std::vector<Vec2> wall_B;
  for (double y = -3.0; y <= 3.0; y += 0.02) wall_B.emplace_back(1.1, y);

  // The list, the goal on the left: pivot forward left, turn left on the spot, straight on, back
  // turning left, straight back, then the same to the right. The first one the guard passes.
  const double e = 0.3;
  const std::vector<WheelSpeeds> list{{0, e}, {-e, e}, {e, e}, {-e, 0}, {-e, -e}, {e, 0}, {e, -e}, {e, e}, {0, -e}, {-e, -e}};
  WheelSpeeds expected{};
  for (const WheelSpeeds& m : list)
    if (!guard.touches(wall_B, m)) {
      expected = m;
      break;
    }
  ASSERT_TRUE(isRecoveryMove(expected, e));

  const double dt = 1.0 / p.control_rate_hz;
  int recovering = 0, first_recovery_step = -1;
  for (int k = 0; k <= 60; ++k) {  // 3 s, the wheels never turn
    world.standAt(k * dt);
    const ControllerOutput a = c.step(world.in), b = plain.step(world.in);
    ASSERT_EQ(a.mode, Mode::Semiautonomy);
    const double t = k * dt;
    if (t < 1.0 - 1e-9) {  // not yet: the controller's own command
      EXPECT_EQ(a.command.left_mps, b.command.left_mps) << t;
      EXPECT_EQ(a.command.right_mps, b.command.right_mps) << t;
      continue;
    }
    const bool moving = isRecoveryMove(a.command, 0.3);
    if (moving) {
      ++recovering;
      if (first_recovery_step < 0) first_recovery_step = k;
      EXPECT_FALSE(guard.touches(wall_B, a.command)) << "a recovery move is safe, t = " << t;
      EXPECT_EQ(a.command.left_mps, expected.left_mps) << t;
      EXPECT_EQ(a.command.right_mps, expected.right_mps) << t;
    }
    if (t >= 1.0 && t < 2.0 - 1e-9) EXPECT_TRUE(moving) << "inside the hold, t = " << t;
    if (t >= 2.0 && t < 3.0 - 1e-9) {  // the hold is over; standing again, it waits another second
      EXPECT_FALSE(moving) << t;
      EXPECT_EQ(a.command.left_mps, b.command.left_mps) << t;
    }
  }
  EXPECT_EQ(first_recovery_step, 20);
  EXPECT_EQ(recovering, 21) << "the hold is 1 s: 20 steps plus the one at 3 s that starts the next";
  // The plain controller, standing, never sends a recovery move.
  IbisController again(off, world.build);
  for (int k = 0; k <= 60; ++k) {
    world.standAt(k * dt);
    EXPECT_FALSE(isRecoveryMove(again.step(world.in).command, 0.3)) << k;
  }
}

// The goal to the left: the first moves of the list turn left (u_R > u_L), and only those that
// would bring the body closer to the wall are skipped.
TEST(Recovery, TurnsTowardTheTargetsSideFirst) {
  Pocket world;
  const ControllerParams p = recoveryParams(0.5);
  IbisController c(p, world.build);
  const double dt = 1.0 / p.control_rate_hz;
  WheelSpeeds first{};
  for (int k = 0; k <= 10; ++k) {
    world.standAt(k * dt);
    first = c.step(world.in).command;
  }
  ASSERT_TRUE(isRecoveryMove(first, 0.3));
  EXPECT_GT(first.right_mps, first.left_mps) << "a left turn, toward the goal's side";
  // Mirrored world: the goal on the right, the first move turns right.
  Pocket mirrored;
  mirrored.in.goal_W = Vec2(5.0, -2.0);
  IbisController d(p, mirrored.build);
  for (int k = 0; k <= 10; ++k) {
    mirrored.standAt(k * dt);
    first = d.step(mirrored.in).command;
  }
  ASSERT_TRUE(isRecoveryMove(first, 0.3));
  EXPECT_GT(first.left_mps, first.right_mps) << "a right turn";
}

// Standing under teleoperation does not count: back in semiautonomy the recovery waits its full
// recovery_after_s again.
TEST(Recovery, TheClockStartsAgainAfterTeleoperation) {
  Pocket world;
  const ControllerParams p = recoveryParams(1.0);
  IbisController c(p, world.build);
  const double dt = 1.0 / p.control_rate_hz;
  int k = 0;
  for (; k <= 16; ++k) {  // 0.8 s standing in semiautonomy
    world.standAt(k * dt);
    EXPECT_FALSE(isRecoveryMove(c.step(world.in).command, 0.3));
  }
  c.requestTeleoperation("test");
  for (; k <= 40; ++k) {  // 1.2 s standing under teleoperation
    world.standAt(k * dt);
    EXPECT_EQ(c.step(world.in).mode, Mode::Teleoperation);
  }
  c.requestSemiautonomy();
  int first = -1;
  for (; k <= 80; ++k) {
    world.standAt(k * dt);
    if (first < 0 && isRecoveryMove(c.step(world.in).command, 0.3)) first = k;
  }
  EXPECT_EQ(first, 41 + 20) << "1 s after the return to semiautonomy, not at once";
}
