// Operator models: commands by hand geometry, a closed loop with the platform model, YAML parsing.
#include <gtest/gtest.h>

#include "support/temp_dir.h"

#include <cmath>
#include <filesystem>
#include <fstream>

#include "ibis/core/error.h"
#include "ibis/io/yaml.h"
#include "ibis/localisation/localisation_metrics.h"
#include "ibis/teleop/operator_model.h"
#include "ibis/robot/platform.h"

namespace ibis::teleop {
namespace {

TEST(StopOperator, AlwaysCommandsZero) {
  StopOperator op;
  for (double t : {0.0, 5.0, 100.0}) {
    const WheelSpeeds w = op.command(t, Pose2{1, 2, 0.3}, Vec2(50, 0));
    EXPECT_EQ(w.left_mps, 0.0);
    EXPECT_EQ(w.right_mps, 0.0);
  }
  EXPECT_TRUE(op.started());
  EXPECT_EQ(op.startTime_s(), 0.0);  // the first command counts as the handover
}

TEST(ScriptOperator, ReplaysTheScriptAtSimulationTime) {
  ScriptOperator op(teleop::TeleopScript::parseString("t_s,left_mps,right_mps\n0,0.5,0.5\n4,0.3,0.6\n", "s.csv"));
  const WheelSpeeds a = op.command(2.0, Pose2{}, Vec2(0, 0));
  EXPECT_EQ(a.left_mps, 0.5);
  EXPECT_EQ(a.right_mps, 0.5);
  const WheelSpeeds b = op.command(5.0, Pose2{}, Vec2(0, 0));
  EXPECT_EQ(b.left_mps, 0.3);
  EXPECT_EQ(b.right_mps, 0.6);
}

TEST(DriveOnOperator, WaitsThenSteersProportionallyToTheGoal) {
  DriveOnParams p;
  p.reaction_delay_s = 2.0;
  p.speed_mps = 0.5;
  p.heading_gain_mps_per_rad = 0.5;
  p.goal_tolerance_m = 0.5;
  DriveOnOperator op(p);
  op.startTeleoperation(10.0);
  const Pose2 X{0.0, 0.0, 0.0};
  auto cmd = [&](double t, const Vec2& g) { return op.command(t, X, g); };
  // Still reacting at 11.9 s.
  EXPECT_EQ(cmd(11.9, Vec2(10, 0)).left_mps, 0.0);
  EXPECT_EQ(cmd(11.9, Vec2(10, 0)).right_mps, 0.0);
  // Goal straight ahead: both wheels at the set speed.
  EXPECT_DOUBLE_EQ(cmd(12.5, Vec2(10, 0)).left_mps, 0.5);
  EXPECT_DOUBLE_EQ(cmd(12.5, Vec2(10, 0)).right_mps, 0.5);
  // 45 deg left: v = 0.5 cos 45 = 0.35355, turn = 0.5 * pi/4 = 0.39270.
  const WheelSpeeds d = cmd(13.0, Vec2(10, 10));
  EXPECT_NEAR(d.left_mps, 0.353553 - 0.392699, 1e-6);
  EXPECT_NEAR(d.right_mps, 0.353553 + 0.392699, 1e-6);
  // 90 deg right: turn on the spot (clamped at the speed), right wheel backwards.
  const WheelSpeeds r = cmd(13.0, Vec2(0, -10));
  EXPECT_NEAR(r.left_mps, 0.5, 1e-12);
  EXPECT_NEAR(r.right_mps, -0.5, 1e-12);
  // Goal behind: no forward speed.
  const WheelSpeeds b = cmd(13.0, Vec2(-10, 0.1));
  EXPECT_NEAR(0.5 * (b.left_mps + b.right_mps), 0.0, 1e-12);
  // Within the tolerance: stop.
  EXPECT_EQ(cmd(13.0, Vec2(0.3, 0.3)).left_mps, 0.0);
}

TEST(DriveOnOperator, DrivesThePlatformToTheGoal) {
  robot::SkidSteerPlatform platform(robot::PlatformParams{}, Pose2{0.0, 0.0, 0.0});
  DriveOnParams p;
  p.reaction_delay_s = 1.0;
  p.speed_mps = 0.5;
  DriveOnOperator op(p);
  const Vec2 goal(6.0, 8.0);  // 10 m away, 53 deg left
  op.startTeleoperation(0.0);
  localisation::LocalisationMetrics metrics;
  for (int k = 0; k < 6000; ++k) {
    const double t = k * 0.01;
    const Pose2 X = platform.state().X_WB;
    if (t < 1.0) ASSERT_EQ(X.position().norm(), 0.0) << t;  // stopped during the reaction delay
    const WheelSpeeds w = op.command(t, X, goal);
    platform.step({w.left_mps, w.right_mps}, 0.01);
    metrics.add(t, X, X, true);
  }
  const double e = (goal - platform.state().X_WB.position()).norm();
  EXPECT_LT(e, p.goal_tolerance_m + 0.05);
  // Drove (nearly) straight after turning: path length close to the 10 m minus the tolerance.
  EXPECT_GT(metrics.summary().teleop_distance_m, 9.4);
  EXPECT_LT(metrics.summary().teleop_distance_m, 10.5);
}

class OperatorParse : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = tmp_.path();
    std::ofstream(dir_ / "drive.csv") << "t_s,left_mps,right_mps\n0,0.4,0.4\n";
    std::ofstream(dir_ / "bad.csv") << "t_s,left_mps,right_mps\n0,9,0.4\n";
  }
  io::Node yaml(const std::string& text) const {
    const auto f = dir_ / "exp.yaml";
    std::ofstream(f) << text;
    return io::Node::loadFile(f.string());
  }
  test::TempDir tmp_;
  std::filesystem::path dir_;
};

TEST_F(OperatorParse, ParsesEachModel) {
  const OperatorModelSpec s = parseOperatorModelSpec(yaml("model: script\nteleop_file: drive.csv\n"));
  EXPECT_EQ(s.kind, OperatorKind::Script);
  EXPECT_EQ(std::filesystem::path(s.teleop_file), (dir_ / "drive.csv").lexically_normal());
  const auto op = makeOperatorModel(s);
  EXPECT_STREQ(op->name(), "script");
  EXPECT_EQ(op->command(1.0, Pose2{}, Vec2(0, 0)).left_mps, 0.4);

  const OperatorModelSpec d = parseOperatorModelSpec(yaml("model: drive_on\nreaction_delay_s: 3\nspeed_mps: 0.8\n"));
  EXPECT_EQ(d.kind, OperatorKind::DriveOn);
  EXPECT_EQ(d.drive_on.reaction_delay_s, 3.0);
  EXPECT_EQ(d.drive_on.speed_mps, 0.8);
  EXPECT_STREQ(makeOperatorModel(d)->name(), "drive_on");

  EXPECT_EQ(parseOperatorModelSpec(yaml("model: stop\n")).kind, OperatorKind::Stop);
  // The runner's older form: a teleop_file alone means the scripted operator; its own keys pass.
  EXPECT_EQ(parseOperatorModelSpec(yaml("teleop_file: drive.csv\nstart_mode: semiautonomy\n"), {"start_mode"}).kind,
            OperatorKind::Script);
}

TEST_F(OperatorParse, IsStrict) {
  auto expectError = [&](const std::string& text, const std::string& fragment) {
    try {
      (void)parseOperatorModelSpec(yaml(text));
      ADD_FAILURE() << "no error for " << text;
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
  };
  expectError("model: drive_on\nteleop_file: drive.csv\n", "teleop_file");  // key of another model
  expectError("model: stop\nspeed_mps: 1\n", "speed_mps");
  expectError("model: script\n", "teleop_file");                            // required
  expectError("model: script\nteleop_file: missing.csv\n", "exp.yaml:2");   // not found, at its line
  expectError("model: script\nteleop_file: bad.csv\n", "bad.csv:2");       // 9 m/s is a typo
  expectError("model: joystick\n", "model");
  expectError("model: drive_on\nspeed_mps: -1\n", "speed_mps");
  expectError("model: drive_on\nreaction_delay: 1\n", "exp.yaml:2");
}

}  // namespace
}  // namespace ibis::teleop
