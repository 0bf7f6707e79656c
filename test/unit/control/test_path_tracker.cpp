// Regulated pure pursuit: single steps against hand-computed commands.
#include <gtest/gtest.h>

#include <cmath>

#include "ibis/control/path_tracker.h"

namespace ibis::control {
namespace {

constexpr double kTrack = 0.7;

PathTrackerParams params() {
  PathTrackerParams p;
  p.accel_max_mps2 = 1e6;  // no ramp: the speed law is visible in one step
  return p;
}

TEST(PathTracker, StraightAheadDrivesAtTheCap) {
  PathTracker t(params(), kTrack);
  const std::vector<Vec2> path{{0.0, 0.0}, {20.0, 0.0}};
  const WheelSpeeds u = t.step({0.0, 0.0, 0.0}, path, 0.05);
  EXPECT_DOUBLE_EQ(u.left_mps, 1.4);
  EXPECT_DOUBLE_EQ(u.right_mps, 1.4);
  EXPECT_NEAR(t.lookaheadPoint().x(), 1.5, 1e-12);
  EXPECT_FALSE(t.finished());
}

TEST(PathTracker, PurePursuitCurvatureAndWheelSplit) {
  // Robot at (0, -0.5) heading +x, path y = 0: the lookahead point is where the circle of radius
  // 1.5 meets y = 0 ahead: (sqrt(1.5^2 - 0.5^2), 0), i.e. body (1.414, 0.5):
  // kappa = 2 * 0.5 / 1.5^2 = 0.444 1/m, turning radius 2.25 m > 2 m: full speed before the cap.
  // Wheels v -+ v kappa B/2 with B = 1.4 * 0.7 = 0.98, then both scaled so the faster is 1.4.
  PathTracker t(params(), kTrack);
  const std::vector<Vec2> path{{-5.0, 0.0}, {20.0, 0.0}};
  const WheelSpeeds u = t.step({0.0, -0.5, 0.0}, path, 0.05);
  const double kappa = 2.0 * 0.5 / (1.5 * 1.5);
  EXPECT_NEAR(t.curvature(), kappa, 1e-12);
  EXPECT_NEAR(t.crossTrackError(), 0.5, 1e-12);
  const double v = 1.4, half = 0.5 * v * kappa * 0.98;
  const double s = 1.4 / (v + half);
  EXPECT_NEAR(u.left_mps, s * (v - half), 1e-12);
  EXPECT_NEAR(u.right_mps, s * (v + half), 1e-12);
  EXPECT_GT(u.right_mps, u.left_mps);  // turns left, toward the path
}

TEST(PathTracker, SlowsOnTightTurns) {
  // Robot 1.2 m right of the path: body lookahead (0.9, 1.2), kappa = 2.4 / 2.25 = 1.0667, R = 0.9375 m < 2 m: v = 1.4 * R / 2.
  PathTrackerParams p = params();
  PathTracker t(p, kTrack);
  const std::vector<Vec2> path{{-5.0, 0.0}, {20.0, 0.0}};
  const WheelSpeeds u = t.step({0.0, -1.2, 0.0}, path, 0.05);
  const double kappa = 2.0 * 1.2 / 2.25;
  EXPECT_NEAR(t.curvature(), kappa, 1e-12);
  const double v = 1.4 * (1.0 / kappa) / p.regulated_radius_m;
  EXPECT_NEAR(0.5 * (u.left_mps + u.right_mps), v, 1e-12);  // no wheel reaches the cap here
  EXPECT_NEAR((u.right_mps - u.left_mps) / 0.98, v * kappa, 1e-12);
}

TEST(PathTracker, RotatesInPlaceWhenThePathIsBehind) {
  PathTracker t(params(), kTrack);
  const std::vector<Vec2> path{{0.0, 0.0}, {20.0, 0.0}};
  const WheelSpeeds u = t.step({0.0, 0.0, kPi * 0.9}, path, 0.05);  // facing back
  EXPECT_TRUE(t.rotatingInPlace());
  EXPECT_NEAR(u.left_mps, -u.right_mps, 1e-12);
  // Bearing of the lookahead = -0.9 pi: turn clockwise (right wheels back) at omega_max.
  EXPECT_NEAR(u.right_mps, -0.5 * 0.8 * 0.98, 1e-12);
  // Hysteresis: at 30 deg (inside enter 60 but outside exit 15 deg) it keeps rotating...
  (void)t.step({0.0, 0.0, deg2rad(30.0)}, path, 0.05);
  EXPECT_TRUE(t.rotatingInPlace());
  // ... and drives again below 15 deg.
  const WheelSpeeds v = t.step({0.0, 0.0, deg2rad(10.0)}, path, 0.05);
  EXPECT_FALSE(t.rotatingInPlace());
  EXPECT_GT(v.left_mps + v.right_mps, 0.5);
}

TEST(PathTracker, SlowsNearTheGoalAndFinishes) {
  PathTracker t(params(), kTrack);
  const std::vector<Vec2> path{{0.0, 0.0}, {10.0, 0.0}};
  const WheelSpeeds u = t.step({8.5, 0.0, 0.0}, path, 0.05);  // 1.5 m left of 3 m slowdown
  EXPECT_NEAR(u.left_mps, 1.4 * 1.5 / 3.0, 1e-12);
  EXPECT_NEAR(t.remaining(), 1.5, 1e-12);
  const WheelSpeeds w = t.step({9.6, 0.05, 0.0}, path, 0.05);
  EXPECT_TRUE(t.finished());
  EXPECT_EQ(w.left_mps, 0.0);
  EXPECT_EQ(w.right_mps, 0.0);
  const WheelSpeeds again = t.step({9.0, 0.0, 0.0}, path, 0.05);  // latched
  EXPECT_EQ(again.left_mps, 0.0);
}

TEST(PathTracker, ProgressDoesNotJumpToANearbyLaterPart) {
  // A hairpin: out along y = 0 and back along y = 1.0. Near the start the later leg is close too,
  // but the progress search runs forward from the previous closest point.
  PathTracker t(params(), kTrack);
  const std::vector<Vec2> path{{0.0, 0.0}, {10.0, 0.0}, {10.0, 1.0}, {0.0, 1.0}};
  (void)t.step({0.0, 0.0, 0.0}, path, 0.05);
  (void)t.step({1.0, 0.55, 0.0}, path, 0.05);  // 0.45 m from the return leg, 0.55 m from the first
  EXPECT_NEAR(t.crossTrackError(), 0.55, 1e-12);
  EXPECT_NEAR(t.remaining(), 21.0 - 1.0, 1e-12);
  EXPECT_FALSE(t.finished());
}

TEST(PathTracker, SinglePointPathIsAGoal) {
  PathTracker t(params(), kTrack);
  const std::vector<Vec2> path{{10.0, 0.0}};
  const WheelSpeeds u = t.step({0.0, 0.0, 0.0}, path, 0.05);  // 10 m away: full speed
  EXPECT_DOUBLE_EQ(u.left_mps, 1.4);
  EXPECT_DOUBLE_EQ(u.right_mps, 1.4);
  (void)t.step({9.7, 0.0, 0.0}, path, 0.05);
  EXPECT_TRUE(t.finished());
  PathTracker e(params(), kTrack);
  const WheelSpeeds z = e.step({0.0, 0.0, 0.0}, {}, 0.05);
  EXPECT_TRUE(e.finished());
  EXPECT_EQ(z.left_mps, 0.0);
}

TEST(PathTracker, AccelerationRampAndSharedLimits) {
  PathTrackerParams p;  // default ramp 1 m/s^2
  PathTracker t(p, kTrack);
  const std::vector<Vec2> path{{0.0, 0.0}, {20.0, 0.0}};
  const WheelSpeeds u = t.step({0.0, 0.0, 0.0}, path, 0.1);
  EXPECT_NEAR(u.left_mps, 0.1, 1e-12);
  const WheelSpeeds v = t.step({0.0, 0.0, 0.0}, path, 0.1);
  EXPECT_NEAR(v.left_mps, 0.2, 1e-12);

  ControllerParams c;
  c.semiautonomy_speed_max_mps = 1.1;
  c.goal_reach_tolerance_m = 0.4;
  const PathTrackerParams q = pathTrackerParamsFrom(c);
  EXPECT_EQ(q.speed_max_mps, 1.1);
  EXPECT_EQ(q.goal_tolerance_m, 0.4);
  EXPECT_EQ(q.track_eff_factor, c.track_eff_factor);
}

}  // namespace
}  // namespace ibis::control
