#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <new>

#include "ibis/control/ibis_controller.h"
#include "ibis/core/error.h"
#include "robot_build.h"
#include "synthetic_world.h"

// Counts heap allocations while g_count_allocs is set (step() must not allocate).
namespace {
std::atomic<long> g_allocs{0};
std::atomic<bool> g_count_allocs{false};
}  // namespace
void* operator new(std::size_t n) {
  if (g_count_allocs) ++g_allocs;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

using namespace ibis;
using namespace ibis::control;

namespace {

constexpr double kTrack = 0.70;

/// Test world: flat ground and vertical cylinders (synthetic_world.h); every rangefinder hit is an echo.
using test::Cylinder;
void sense(const SensorSuiteSpec& b, const Pose2& X_WB, const std::vector<Cylinder>& cyl, SensorFrame& f) {
  test::sense(b, X_WB, cyl, {}, f, /*honour_min_range=*/false);
}

/// Footprint (1.3 x 0.85 m) to cylinder surface distance.
double clearance(const Pose2& X_WB, const Cylinder& c) {
  const Vec2 p = X_WB.inverseTransformPoint(c.c);
  const Vec2 q(std::clamp(p.x(), -0.65, 0.65), std::clamp(p.y(), -0.425, 0.425));
  return (p - q).norm() - c.r_m;
}

struct Fixture {
  SensorSuiteSpec build = test::ibisBuild();
  ControllerParams params;
  SensorFrame frame;
  ControllerInput in;
  Fixture() {
    in.sensors = &frame;
    in.health.rangefinder_failed.assign(7, false);
  }
};

struct LoopResult {
  bool reached{false};
  double t_s{0.0};
  double min_clearance_m{1e9};
  double vmax_mps{0.0};
};

/// fail_at_s: from then on the health flags below hold (failure detected at t0 = 1 s).
LoopResult closedLoop(Fixture& fx, const std::vector<Cylinder>& cyl, const Vec2& goal, double t_max_s = 100.0,
                      const SensorHealth* after_failure = nullptr, double fail_at_s = 1.0) {
  IbisController ctrl(fx.params, fx.build);
  const double B = fx.params.track_eff_factor * kTrack, dt = 0.05;
  Pose2 X{0, 0, 0};
  LoopResult res;
  fx.in.goal_W = goal;
  for (double t = 0; t < t_max_s; t += dt) {
    if (after_failure != nullptr && t >= fail_at_s) fx.in.health = *after_failure;
    sense(fx.build, X, cyl, fx.frame);
    fx.in.t_s = t;
    fx.in.X_WB_estimate = X;
    const ControllerOutput out = ctrl.step(fx.in);
    if (out.mode == Mode::GoalReached) {
      res.reached = true;
      res.t_s = t;
      break;
    }
    const double v = 0.5 * (out.command.left_mps + out.command.right_mps);
    const double w = (out.command.right_mps - out.command.left_mps) / B;
    if (t >= fail_at_s) res.vmax_mps = std::max(res.vmax_mps, v);  // vmax over [t0, T] (paper §6)
    X = Pose2{X.x_m + v * dt * std::cos(X.yaw_rad + 0.5 * w * dt), X.y_m + v * dt * std::sin(X.yaw_rad + 0.5 * w * dt),
              wrapAngle(X.yaw_rad + w * dt)};
    for (const Cylinder& c : cyl) res.min_clearance_m = std::min(res.min_clearance_m, clearance(X, c));
  }
  return res;
}

}  // namespace

// NaN guard: a non-finite estimate is never turned into wheel speeds.
TEST(IbisControllerTest, NonFiniteInputStopsTheRun) {
  for (int k = 0; k < 3; ++k) {
    Fixture fx;
    IbisController ctrl(fx.params, fx.build);
    sense(fx.build, Pose2{}, {}, fx.frame);
    fx.in.goal_W = Vec2(20.0, 0.0);
    if (k == 0) fx.in.X_WB_estimate.x_m = std::nan("");
    if (k == 1) fx.in.X_WB_estimate.yaw_rad = std::numeric_limits<double>::infinity();
    if (k == 2) fx.in.speed_mps = -std::nan("");
    EXPECT_THROW((void)ctrl.step(fx.in), RunError) << k;
  }
}

TEST(IbisControllerTest, OpenFieldGoalAheadDrivesAtTheSpeedCap) {
  Fixture fx;
  IbisController ctrl(fx.params, fx.build);
  sense(fx.build, Pose2{}, {}, fx.frame);
  fx.in.goal_W = Vec2(20.0, 0.0);
  const ControllerOutput out = ctrl.step(fx.in);
  EXPECT_EQ(out.mode, Mode::Semiautonomy);
  EXPECT_EQ(out.behaviour, Behaviour::GoToGoalAvoid);
  EXPECT_NEAR(out.command.left_mps, 1.4, 1e-9);
  EXPECT_NEAR(out.command.right_mps, 1.4, 1e-9);
  EXPECT_TRUE(std::isinf(out.nearest_obstacle_m));  // ground returns are not obstacles
  EXPECT_DOUBLE_EQ(out.weights[2], 0.6);
  EXPECT_NEAR(out.goal_distance_m, 20.0, 1e-12);
}

TEST(IbisControllerTest, FailuresLowerTheOpenFieldSpeed) {
  Fixture fx;
  sense(fx.build, Pose2{}, {}, fx.frame);
  fx.in.goal_W = Vec2(20.0, 0.0);
  {
    fx.in.health.scanner_failed = true;  // c3 = 0: (1 - 0.6) + 0.4 * 0.6 = 0.64 of the cap
    IbisController ctrl(fx.params, fx.build);
    const ControllerOutput out = ctrl.step(fx.in);
    EXPECT_NEAR(out.command.left_mps, 0.64 * 1.4, 1e-9);
    EXPECT_NEAR(out.command.right_mps, 0.64 * 1.4, 1e-9);
  }
  {
    fx.in.health.scanner_failed = false;
    fx.in.health.rangefinder_failed[test::kFR] = true;  // c4 = 0.4 alpha(1)
    IbisController ctrl(fx.params, fx.build);
    const ControllerOutput out = ctrl.step(fx.in);
    const double alpha1 = 1.0 - std::pow(0.13, 0.88);
    EXPECT_NEAR(out.command.left_mps, (0.4 + 0.6 * (0.6 + 0.4 * alpha1)) * 1.4, 1e-9);
    EXPECT_LT(out.command.left_mps, 1.4);
  }
}

TEST(IbisControllerTest, GoalToTheLeftTurnsLeftWithinTheCap) {
  Fixture fx;
  IbisController ctrl(fx.params, fx.build);
  sense(fx.build, Pose2{}, {}, fx.frame);
  fx.in.goal_W = Vec2(10.0, 10.0);
  const ControllerOutput out = ctrl.step(fx.in);
  EXPECT_GT(out.command.right_mps, out.command.left_mps);
  EXPECT_LE(std::max(std::fabs(out.command.left_mps), std::fabs(out.command.right_mps)), 1.4 + 1e-12);
  EXPECT_NEAR(std::max(out.command.left_mps, out.command.right_mps), 1.4, 1e-9);  // scaled, turn kept
  // sub-behaviour 1: omega = K * pi/4 = 0.785 rad/s (below omega_max 0.8), wheel difference omega B
  const double B = 1.4 * kTrack;
  EXPECT_NEAR(out.sub_behaviour[0].right_mps - out.sub_behaviour[0].left_mps, 1.0 * kPi / 4 * B, 1e-9);
  // in the open the VFH adds no correction: its wheel difference is zero
  EXPECT_NEAR(out.sub_behaviour[2].right_mps - out.sub_behaviour[2].left_mps, 0.0, 1e-12);
}

TEST(IbisControllerTest, ObstacleAheadRightSlowsAndTurnsLeft) {
  Fixture fx;
  IbisController ctrl(fx.params, fx.build);
  sense(fx.build, Pose2{}, {Cylinder{Vec2(4.0, -0.4), 0.5, 1.5}}, fx.frame);
  fx.in.goal_W = Vec2(20.0, 0.0);
  const ControllerOutput out = ctrl.step(fx.in);
  EXPECT_GT(out.command.right_mps, out.command.left_mps);
  EXPECT_LT(0.5 * (out.command.left_mps + out.command.right_mps), 1.0);
  EXPECT_LT(out.nearest_obstacle_m, 4.0);
  EXPECT_GT(out.vfh_direction_rad, 0.0);
}

TEST(IbisControllerTest, BumperContactLatchesEmergencyStop) {
  Fixture fx;
  IbisController ctrl(fx.params, fx.build);
  sense(fx.build, Pose2{}, {}, fx.frame);
  fx.in.goal_W = Vec2(20.0, 0.0);
  EXPECT_GT(ctrl.step(fx.in).command.left_mps, 0.0);
  fx.frame.bumpers[0].contact = true;
  ControllerOutput out = ctrl.step(fx.in);
  EXPECT_EQ(out.mode, Mode::EmergencyStop);
  EXPECT_DOUBLE_EQ(out.command.left_mps, 0.0);
  EXPECT_DOUBLE_EQ(out.command.right_mps, 0.0);
  fx.frame.bumpers[0].contact = false;  // contact gone: still stopped
  ctrl.requestTeleoperation("operator");
  fx.in.operator_command = {0.5, 0.5};
  out = ctrl.step(fx.in);
  EXPECT_EQ(out.mode, Mode::EmergencyStop);
  EXPECT_DOUBLE_EQ(out.command.left_mps, 0.0);
  ctrl.reset();
  EXPECT_EQ(ctrl.step(fx.in).mode, Mode::Semiautonomy);
}

TEST(IbisControllerTest, GoalReachedStopsAndLatches) {
  Fixture fx;
  IbisController ctrl(fx.params, fx.build);
  sense(fx.build, Pose2{}, {}, fx.frame);
  fx.in.goal_W = Vec2(0.45, 0.0);
  ControllerOutput out = ctrl.step(fx.in);
  EXPECT_EQ(out.mode, Mode::GoalReached);
  EXPECT_DOUBLE_EQ(out.command.left_mps, 0.0);
  EXPECT_DOUBLE_EQ(out.command.right_mps, 0.0);
  fx.in.goal_W = Vec2(2.0, 0.0);
  out = ctrl.step(fx.in);
  EXPECT_EQ(out.mode, Mode::GoalReached);
  EXPECT_DOUBLE_EQ(out.command.left_mps, 0.0);
  fx.in.goal_W = Vec2(0.51, 0.0);
  IbisController fresh(fx.params, fx.build);
  EXPECT_EQ(fresh.step(fx.in).mode, Mode::Semiautonomy);  // 0.51 m > 0.5 m
}

TEST(IbisControllerTest, TeleoperationPassesTheOperatorCommand) {
  Fixture fx;
  IbisController ctrl(fx.params, fx.build);
  sense(fx.build, Pose2{}, {}, fx.frame);
  fx.in.goal_W = Vec2(20.0, 0.0);
  ctrl.requestTeleoperation("gps: no fix");
  fx.in.operator_command = {0.3, -0.2};
  ControllerOutput out = ctrl.step(fx.in);
  EXPECT_EQ(out.mode, Mode::Teleoperation);
  EXPECT_EQ(ctrl.teleoperationReason(), "gps: no fix");
  EXPECT_DOUBLE_EQ(out.command.left_mps, 0.3);
  EXPECT_DOUBLE_EQ(out.command.right_mps, -0.2);
  ctrl.requestSemiautonomy();
  out = ctrl.step(fx.in);
  EXPECT_EQ(out.mode, Mode::Semiautonomy);
  EXPECT_NEAR(out.command.left_mps, 1.4, 1e-9);
}

TEST(IbisControllerTest, OperatorAbortAtTheConfiguredTime) {
  Fixture fx;
  fx.params.operator_abort_t_s = 5.0;
  IbisController ctrl(fx.params, fx.build);
  sense(fx.build, Pose2{}, {}, fx.frame);
  fx.in.goal_W = Vec2(20.0, 0.0);
  fx.in.t_s = 4.95;
  EXPECT_EQ(ctrl.step(fx.in).mode, Mode::Semiautonomy);
  fx.in.t_s = 5.0;
  const ControllerOutput out = ctrl.step(fx.in);
  EXPECT_EQ(out.mode, Mode::Aborted);
  EXPECT_DOUBLE_EQ(out.command.left_mps, 0.0);
}

TEST(IbisControllerTest, StepDoesNotAllocate) {
  Fixture fx;
  IbisController ctrl(fx.params, fx.build);
  sense(fx.build, Pose2{}, {Cylinder{Vec2(4.0, -0.4), 0.5, 1.5}, Cylinder{Vec2(6.0, 1.5), 0.5, 1.5}}, fx.frame);
  fx.in.goal_W = Vec2(20.0, 0.0);
  (void)ctrl.step(fx.in);
  g_allocs = 0;
  g_count_allocs = true;
  double sink = 0.0;
  for (int i = 1; i < 100; ++i) {
    fx.in.t_s = 0.05 * i;
    sink += ctrl.step(fx.in).command.left_mps;
  }
  g_count_allocs = false;
  EXPECT_EQ(g_allocs.load(), 0);
  EXPECT_TRUE(std::isfinite(sink));
}

TEST(IbisControllerTest, ClosedLoopOpenFieldReachesTheGoal) {
  Fixture fx;
  const LoopResult r = closedLoop(fx, {}, Vec2(20.0, 5.0));
  ASSERT_TRUE(r.reached);
  // straight-line 20.6 m at <= 1.4 m/s takes at least 14.7 s
  EXPECT_GT(r.t_s, 20.6 / 1.4 - 0.5);
  EXPECT_LT(r.t_s, 30.0);
  EXPECT_LE(r.vmax_mps, 1.4 + 1e-9);
}

TEST(IbisControllerTest, ClosedLoopAvoidsACylinderOnTheLine) {
  Fixture fx;
  const std::vector<Cylinder> cyl{{Vec2(10.0, 0.3), 0.5, 1.5}};
  const LoopResult r = closedLoop(fx, cyl, Vec2(20.0, 0.0));
  EXPECT_TRUE(r.reached);
  EXPECT_GT(r.min_clearance_m, 0.1);  // never touches the obstacle
  EXPECT_LT(r.t_s, 60.0);
}

// The paper's qualitative targets (docs/study.md#5-the-studys-simulations-and-their-reproduction) in a world like its scenario: four cylinders
// staggered about the 25.5 m start-goal line. Every run reaches the goal without contact; the
// failure runs are slower (lower vmax, longer T).
TEST(IbisControllerTest, ClosedLoopPaperLikeWorldUnderFailures) {
  const std::vector<Cylinder> cyl{{Vec2(5, 0.8), 0.6, 1.5}, {Vec2(10, -0.6), 0.9, 1.5},
                                  {Vec2(14, 1.0), 0.5, 1.5}, {Vec2(20, -0.5), 0.8, 1.5}};
  const Vec2 goal(25.5, 0.0);
  Fixture nominal;
  const LoopResult r1 = closedLoop(nominal, cyl, goal);
  Fixture fr;
  SensorHealth fr_failed = fr.in.health;
  fr_failed.rangefinder_failed[test::kFR] = true;
  const LoopResult r2 = closedLoop(fr, cyl, goal, 100.0, &fr_failed);
  Fixture sc;
  SensorHealth scanner_failed = sc.in.health;
  scanner_failed.scanner_failed = true;
  const LoopResult r3 = closedLoop(sc, cyl, goal, 100.0, &scanner_failed);
  for (const LoopResult* r : {&r1, &r2, &r3}) {
    EXPECT_TRUE(r->reached);
    EXPECT_GT(r->min_clearance_m, 0.1);
  }
  EXPECT_LE(r1.t_s, r2.t_s);
  EXPECT_LT(r1.t_s, r3.t_s);
  EXPECT_GE(r1.vmax_mps, r2.vmax_mps);
  EXPECT_LT(r3.vmax_mps, 0.65 * 1.4 + 1e-9);  // c3 = 0: top speed (0.4 + 0.4 * 0.6) V_cap
}

TEST(IbisControllerTest, ScannerFailedGoalHeadingSteersForTheClearDirection) {
  // With the scanner failed (c3 = 0) nothing else steers around an obstacle on the line to the
  // goal: sub-behaviour 1 aims at the clear direction nearest the goal bearing instead of the goal
  // itself, so it turns the same way as the Braitenberg map. Obstacle ahead, slightly right.
  Fixture fx;
  fx.in.health.scanner_failed = true;
  IbisController ctrl(fx.params, fx.build);
  sense(fx.build, Pose2{}, {Cylinder{Vec2(2.6, -0.2), 0.45, 1.2}}, fx.frame);
  ASSERT_TRUE(fx.frame.ranges[test::kFC].echo) << "the centre rangefinder must see the cylinder";
  fx.in.goal_W = Vec2(20.0, 0.0);  // straight ahead: the plain goal heading would not turn at all
  const ControllerOutput out = ctrl.step(fx.in);
  EXPECT_DOUBLE_EQ(out.weights[2], 0.0);
  EXPECT_GT(out.sub_behaviour[0].right_mps - out.sub_behaviour[0].left_mps, 0.05) << "turns left, away from it";
  EXPECT_GT(out.command.right_mps, out.command.left_mps);
}
