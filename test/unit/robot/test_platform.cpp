// SkidSteerPlatform against hand-derived kinematics: arcs, lag, acceleration limit, saturation,
// encoder drift under slip.
#include <gtest/gtest.h>

#include <cmath>

#include "ibis/robot/platform.h"

using namespace ibis;
using namespace ibis::robot;

namespace {

// An ideal drive: no lag, an acceleration limit that never binds.
PlatformParams idealParams() {
  PlatformParams p;
  p.wheel_lag_tau_s = 0.0;
  p.wheel_accel_max_mps2 = 1e9;
  return p;
}

void run(SkidSteerPlatform& pf, const WheelSpeeds& cmd, double dt_s, int steps) {
  for (int i = 0; i < steps; ++i) pf.step(cmd, dt_s);
}

}  // namespace

TEST(Platform, StraightLineDistanceWithoutLag) {
  const Pose2 start{1.0, 2.0, 0.3};
  SkidSteerPlatform pf(idealParams(), start);
  run(pf, {1.2, 1.2}, 0.01, 500);  // 5 s at 1.2 m/s
  const PlatformState& s = pf.state();
  EXPECT_NEAR(s.t_s, 5.0, 1e-12);
  EXPECT_NEAR(s.X_WB.x_m, 1.0 + 6.0 * std::cos(0.3), 1e-9);
  EXPECT_NEAR(s.X_WB.y_m, 2.0 + 6.0 * std::sin(0.3), 1e-9);
  EXPECT_NEAR(s.X_WB.yaw_rad, 0.3, 1e-12);
  EXPECT_DOUBLE_EQ(s.v_mps, 1.2);
  EXPECT_DOUBLE_EQ(s.omega_radps, 0.0);
}

TEST(Platform, ConstantWheelSpeedsFollowTheAnalyticArcWithSlipTrack) {
  const PlatformParams p = idealParams();  // slip 1.4, track 0.70
  const Pose2 start{1.0, -2.0, 0.5};
  SkidSteerPlatform pf(p, start);
  const double vl = 0.5, vr = 0.9;
  const double v = 0.5 * (vl + vr);
  const double omega = (vr - vl) / (1.4 * 0.70);
  const double R = v / omega;
  // Centre of the turn: to the left of the start heading.
  const double cx = start.x_m - R * std::sin(start.yaw_rad);
  const double cy = start.y_m + R * std::cos(start.yaw_rad);
  const double dt = 0.01;
  for (int k = 1; k <= 300; ++k) {
    pf.step({vl, vr}, dt);
    const double th = start.yaw_rad + omega * k * dt;
    const Pose2& X = pf.state().X_WB;
    ASSERT_NEAR(X.x_m, cx + R * std::sin(th), 1e-9) << "step " << k;
    ASSERT_NEAR(X.y_m, cy - R * std::cos(th), 1e-9) << "step " << k;
    ASSERT_NEAR(X.yaw_rad, wrapAngle(th), 1e-9);
  }
  EXPECT_NEAR(pf.state().omega_radps, omega, 1e-15);
  EXPECT_NEAR(pf.state().v_mps, v, 1e-15);
}

TEST(Platform, LagStepResponseIsFirstOrder) {
  PlatformParams p = idealParams();
  p.wheel_lag_tau_s = 0.2;
  SkidSteerPlatform pf(p, {});
  const double u = 1.0, dt = 0.01;
  double v_prev = 0.0;
  for (int k = 1; k <= 200; ++k) {
    pf.step({u, u}, dt);
    const double expected = u * (1.0 - std::exp(-k * dt / 0.2));
    ASSERT_NEAR(pf.state().left_wheel_mps, expected, 1e-12) << "t=" << k * dt;
    ASSERT_NEAR(pf.state().right_wheel_mps, expected, 1e-12);
    ASSERT_NEAR(pf.state().accel_x_mps2, (expected - v_prev) / dt, 1e-9);
    v_prev = expected;
  }
  // After 5 tau the speed is within 1 % of the command.
  EXPECT_NEAR(pf.state().v_mps, 1.0 - std::exp(-10.0), 1e-12);
}

TEST(Platform, AccelerationLimitBoundsTheSpeedChange) {
  PlatformParams p;  // default tau 0.15, accel 1.5: the lag asks for 13 m/s^2 at first, the limit wins
  const double dt = 0.01;
  SkidSteerPlatform pf(p, {});
  double v_prev = 0.0;
  for (int k = 1; k <= 100; ++k) {
    pf.step({2.0, 2.0}, dt);
    const double v = pf.state().left_wheel_mps;
    ASSERT_LE(std::abs(v - v_prev), 1.5 * dt + 1e-12);
    ASSERT_LE(std::abs(pf.state().accel_x_mps2), 1.5 + 1e-9);
    v_prev = v;
  }
  // While binding, the ramp is exactly 1.5 m/s^2: after 0.5 s the lag (tau 0.15, gap ~1.25 m/s)
  // still asks for more than 0.015 m/s per step, so v = 0.75.
  SkidSteerPlatform pf2(p, {});
  run(pf2, {2.0, 2.0}, dt, 50);
  EXPECT_NEAR(pf2.state().v_mps, 0.75, 1e-12);

  // Braking by command is limited too (the brake() call is not).
  PlatformParams q = idealParams();
  q.wheel_accel_max_mps2 = 2.0;
  SkidSteerPlatform pf3(q, {});
  run(pf3, {1.0, 1.0}, dt, 100);
  ASSERT_NEAR(pf3.state().v_mps, 1.0, 1e-12);
  pf3.step({0.0, 0.0}, dt);
  EXPECT_NEAR(pf3.state().v_mps, 1.0 - 2.0 * dt, 1e-12);
  EXPECT_NEAR(pf3.state().accel_x_mps2, -2.0, 1e-9);
}

TEST(Platform, CommandsSaturateAtMaxWheelSpeed) {
  SkidSteerPlatform pf(idealParams(), {});
  pf.step({5.0, -7.0}, 0.01);
  EXPECT_DOUBLE_EQ(pf.state().left_wheel_mps, 2.78);
  EXPECT_DOUBLE_EQ(pf.state().right_wheel_mps, -2.78);
  EXPECT_NEAR(pf.state().v_mps, 0.0, 1e-15);
  EXPECT_NEAR(pf.state().omega_radps, -2.0 * 2.78 / (1.4 * 0.70), 1e-12);
  // With lag the saturated command is the target: the speed converges to 2.78, not 5.
  PlatformParams p;
  SkidSteerPlatform pf2(p, {});
  run(pf2, {5.0, 5.0}, 0.01, 1000);
  EXPECT_NEAR(pf2.state().v_mps, 2.78, 1e-9);
}

TEST(Platform, EncodersOverEstimateTurningUnderSlip) {
  PlatformParams p = idealParams();  // slip 1.4, encoder scale error +1 %
  const Pose2 start{3.0, 4.0, 1.0};
  SkidSteerPlatform pf(p, start);
  const double vl = 0.4, vr = 0.6, T = 2.0;
  run(pf, {vl, vr}, 0.01, 200);
  const PlatformState& s = pf.state();
  const double yaw_true = (vr - vl) / (1.4 * 0.70) * T;      // 0.408163 rad
  const double yaw_enc = 1.01 * (vr - vl) / 0.70 * T;        // 0.577143 rad
  EXPECT_NEAR(wrapAngle(s.X_WB.yaw_rad - start.yaw_rad), yaw_true, 1e-9);
  EXPECT_NEAR(s.X_OB_encoders.yaw_rad, yaw_enc, 1e-9);
  const double drift = s.X_OB_encoders.yaw_rad - wrapAngle(s.X_WB.yaw_rad - start.yaw_rad);
  EXPECT_GT(drift, 0.0);  // left turn: the encoders believe a sharper left turn
  EXPECT_NEAR(drift, 0.168980, 1e-6);
  // Encoder arc radius: 1.01*0.5 / (1.01*0.2/0.7) = 1.75 m, starting at the origin of O.
  const double R = 1.75;
  EXPECT_NEAR(s.X_OB_encoders.x_m, R * std::sin(yaw_enc), 1e-9);
  EXPECT_NEAR(s.X_OB_encoders.y_m, R * (1.0 - std::cos(yaw_enc)), 1e-9);
  EXPECT_NEAR(s.encoder_v_mps, 1.01 * 0.5, 1e-12);
  EXPECT_NEAR(s.encoder_omega_radps, 1.01 * 0.2 / 0.70, 1e-12);

  // Mirror: a right turn drifts the other way by the same amount.
  SkidSteerPlatform pr(p, start);
  run(pr, {vr, vl}, 0.01, 200);
  const double drift_r =
      pr.state().X_OB_encoders.yaw_rad - wrapAngle(pr.state().X_WB.yaw_rad - start.yaw_rad);
  EXPECT_NEAR(drift_r, -drift, 1e-9);
}

TEST(Platform, EncoderOdometryStartsAtIdentityAndScalesStraightTravel) {
  SkidSteerPlatform pf(idealParams(), {10.0, -5.0, 2.0});
  EXPECT_EQ(pf.state().X_OB_encoders.x_m, 0.0);
  EXPECT_EQ(pf.state().X_OB_encoders.yaw_rad, 0.0);
  run(pf, {1.0, 1.0}, 0.02, 100);  // 2 m true
  EXPECT_NEAR(pf.state().X_OB_encoders.x_m, 2.02, 1e-9);
  EXPECT_NEAR(pf.state().X_OB_encoders.y_m, 0.0, 1e-12);
}

TEST(Platform, BrakeStopsTheWheelsAtOnce) {
  PlatformParams p;
  SkidSteerPlatform pf(p, {});
  run(pf, {2.0, 1.5}, 0.01, 300);
  ASSERT_GT(pf.state().v_mps, 1.0);
  pf.brake();
  EXPECT_EQ(pf.state().left_wheel_mps, 0.0);
  EXPECT_EQ(pf.state().right_wheel_mps, 0.0);
  EXPECT_EQ(pf.state().v_mps, 0.0);
  EXPECT_EQ(pf.state().omega_radps, 0.0);
  const Pose2 X = pf.state().X_WB;
  pf.step({0.0, 0.0}, 0.01);
  EXPECT_EQ(pf.state().X_WB.x_m, X.x_m);
  EXPECT_EQ(pf.state().X_WB.y_m, X.y_m);
}

TEST(Platform, SetStateRestores) {
  SkidSteerPlatform pf(idealParams(), {});
  run(pf, {1.0, 0.5}, 0.01, 10);
  const PlatformState saved = pf.state();
  run(pf, {1.0, 0.5}, 0.01, 10);
  pf.setState(saved);
  EXPECT_EQ(pf.state().X_WB.x_m, saved.X_WB.x_m);
  EXPECT_EQ(pf.state().t_s, saved.t_s);
}
