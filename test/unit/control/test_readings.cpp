// The candidate readings' sub-behaviour variants (docs/readings.md), against hand-computed values.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "ibis/control/braitenberg.h"
#include "ibis/control/sub_behaviour.h"
#include "ibis/control/vfh.h"
#include "ibis/io/yaml.h"
#include "robot_build.h"

using namespace ibis;
using namespace ibis::control;

namespace {

/// One control step's context, open field (no obstacle point), goal 100 m ahead, cap 1.4 m/s.
struct Fixture {
  ControllerParams params;
  SensorSuiteSpec build = test::ibisBuild();
  std::unique_ptr<Vfh> vfh;
  std::unique_ptr<Braitenberg> brait;
  ControllerInput input;
  SensorHealth health;
  std::vector<Vec2> points;

  Fixture() {
    params.speed.proximity_speed_min = 0.3;
    params.speed.proximity_slowdown_m = 4.0;
    params.speed.goal_slowdown_distance_m = 3.0;
    health.rangefinder_failed.assign(7, false);
  }
  std::unique_ptr<SubBehaviour> make(Slot slot, const std::string& variant) {
    vfh = std::make_unique<Vfh>(params.vfh, build.scanner);
    brait = std::make_unique<Braitenberg>(params.braitenberg, build.rangefinders);
    return SubBehaviourRegistry::instance().make(slot, variant, SubBehaviourResources{params, build, *vfh, *brait});
  }
  StepContext context() {
    StepContext ctx{input, nullptr, health, points};
    ctx.goal_distance_m = 100.0;
    ctx.v_cap_mps = 1.4;
    ctx.scanner_ok = !health.scanner_failed;
    return ctx;
  }
  double speed(const std::string& variant) {
    auto sb = make(Slot::Speed, variant);
    StepContext ctx = context();
    sb->prepare(ctx);
    return ctx.speed_mps;
  }
};

TEST(Readings, AllVariantsAreRegistered) {
  const auto& reg = SubBehaviourRegistry::instance();
  for (const char* v : {"failure_distance", "failure_distance_rf", "failure_cap", "failure_cap_rf"})
    EXPECT_TRUE(reg.has(Slot::Speed, v)) << v;
  EXPECT_TRUE(reg.has(Slot::Braitenberg, "failed_max_proximity"));
  EXPECT_FALSE(reg.doc(Slot::Braitenberg, "failed_max_proximity").empty());
}

TEST(Readings, NothingFailedEveryVariantDrivesAtTheCap) {
  Fixture f;
  for (const char* v : {"study", "failure_distance", "failure_distance_rf", "failure_cap", "failure_cap_rf"})
    EXPECT_DOUBLE_EQ(f.speed(v), 1.4) << v;
}

TEST(Readings, FailureDistanceTheSentinelReachesTheClearanceTerm) {
  Fixture f;
  f.health.rangefinder_failed[test::kFR] = true;
  // V = 1.4 * min(1, 0.3 + 0.7 * 0.01 / 4) = 1.4 * 0.30175 = 0.42245
  EXPECT_NEAR(f.speed("failure_distance"), 0.42245, 1e-12);
  EXPECT_NEAR(f.speed("failure_distance_rf"), 0.42245, 1e-12);
  EXPECT_DOUBLE_EQ(f.speed("study"), 1.4);  // today: the failed channel is just left out
}

TEST(Readings, FailureDistanceScannerOnlyInTheAnySensorVariant) {
  Fixture f;
  f.health.scanner_failed = true;
  EXPECT_NEAR(f.speed("failure_distance"), 0.42245, 1e-12);
  EXPECT_DOUBLE_EQ(f.speed("failure_distance_rf"), 1.4);
}

TEST(Readings, FailureCapScalesTheSpeedByTheFactor) {
  Fixture f;
  f.health.rangefinder_failed[test::kSL] = true;
  EXPECT_DOUBLE_EQ(f.speed("failure_cap"), 0.7);  // 0.5 * 1.4
  f.params.readings.failure_speed_factor = 0.25;
  EXPECT_DOUBLE_EQ(f.speed("failure_cap_rf"), 0.35);
  Fixture g;
  g.health.scanner_failed = true;
  EXPECT_DOUBLE_EQ(g.speed("failure_cap"), 0.7);
  EXPECT_DOUBLE_EQ(g.speed("failure_cap_rf"), 1.4);
}

TEST(Readings, FailedRangefinderReadAsMaximumProximity) {
  Fixture f;
  f.params.braitenberg.slow_gain = 0.5;
  f.params.braitenberg.turn_gain = 1.0;
  f.params.braitenberg.side_weight = 0.5;
  f.params.braitenberg.turn_speed_mps = 0.4;
  f.params.speed.avoid_speed_share = 0.6;
  auto sb = f.make(Slot::Braitenberg, "failed_max_proximity");
  StepContext ctx = f.context();
  ctx.speed_mps = 1.0;
  ControllerOutput out;
  // Nothing failed, nothing seen: sigma V on both wheels.
  WheelSpeeds u = sb->wheels(ctx, out);
  EXPECT_DOUBLE_EQ(u.left_mps, 0.6);
  EXPECT_DOUBLE_EQ(u.right_mps, 0.6);
  // FR (yaw -25 deg) failed, p = 1: f4 = 1 - 0.5 cos 25 = 0.546846; forward 0.6 f4 = 0.328108;
  // w_L = 1.0 * sin 25 * max(cos 25, 0.5) = 0.422618 * 0.906308 = 0.383022; u_L = 0.328108 - 0.4 * 0.383022.
  f.health.rangefinder_failed[test::kFR] = true;
  StepContext ctx2 = f.context();
  ctx2.speed_mps = 1.0;
  u = sb->wheels(ctx2, out);
  EXPECT_NEAR(u.right_mps, 0.328108, 1e-6);
  EXPECT_NEAR(u.left_mps, 0.328108 - 0.4 * 0.383022, 1e-6);
}

// The readings block is two rows of the controller's field table: written like every other key
// (the defaults included) and read back exactly.
TEST(Readings, ParametersParseAndRoundTrip) {
  const ControllerParams d;
  EXPECT_NE(toYaml(d).find("failure_speed_factor: 0.5"), std::string::npos);
  EXPECT_NE(toYaml(d).find("failed_proximity: 1"), std::string::npos);
  const ControllerParams p = parseControllerParams(
      io::Node::loadString("readings: {failure_speed_factor: 0.4, failed_proximity: 0.8}\n", "c.yaml"));
  EXPECT_DOUBLE_EQ(p.readings.failure_speed_factor, 0.4);
  EXPECT_DOUBLE_EQ(p.readings.failed_proximity, 0.8);
  const ControllerParams back = parseControllerParams(io::Node::loadString(toYaml(p), "back.yaml"));
  EXPECT_DOUBLE_EQ(back.readings.failure_speed_factor, 0.4);
  EXPECT_DOUBLE_EQ(back.readings.failed_proximity, 0.8);
  try {
    (void)parseControllerParams(io::Node::loadString("speed: {}\nreadings:\n  failure_speed_factor: 1.5\n", "c.yaml"));
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("c.yaml:3"), std::string::npos) << m;
    EXPECT_NE(m.find("readings.failure_speed_factor"), std::string::npos) << m;
  }
}

TEST(Readings, OverridesApplyOnTheBase) {
  ControllerParams base;
  base.semiautonomy_speed_max_mps = 1.31;
  base.speed.proximity_speed_min = 0.55;
  const ControllerParams p = parseControllerParams(
      io::Node::loadString("sub_behaviours: {speed: failure_distance}\nspeed: {avoid_speed_share: 0.5}\n", "o.yaml"), base);
  EXPECT_DOUBLE_EQ(p.semiautonomy_speed_max_mps, 1.31);
  EXPECT_DOUBLE_EQ(p.speed.proximity_speed_min, 0.55);
  EXPECT_DOUBLE_EQ(p.speed.avoid_speed_share, 0.5);
  EXPECT_EQ(p.sub_behaviours[static_cast<std::size_t>(Slot::Speed)], "failure_distance");
}

}  // namespace

// speed.passage_side_gap_m in the study's speed law: along a 1.9 m corridor (walls 0.525 m from
// each side of the body) the proximity factor holds V at (0.3 + 0.7 x 0.525 / 4) of the cap; in
// a passage it is left out and V is the cap (the walls lie outside the 0.75 m path corridor).
TEST(Readings, InAPassageTheWallsBesideDoNotSlowTheStudysSpeedLaw) {
  Fixture f;
  for (int i = -20; i <= 60; ++i) {
    f.points.emplace_back(0.1 * i, 0.95);
    f.points.emplace_back(0.1 * i, -0.95);
  }
  auto run = [&f]() {
    StepContext ctx = f.context();
    ctx.n_vfh = f.points.size();
    return studySpeed(ctx, f.params.speed, f.build);
  };
  EXPECT_NEAR(run(), 1.4 * (0.3 + 0.7 * 0.525 / 4.0), 1e-9);
  f.params.speed.passage_side_gap_m = 1.0;
  EXPECT_DOUBLE_EQ(run(), 1.4);
  f.points.erase(std::remove_if(f.points.begin(), f.points.end(), [](const Vec2& p) { return p.y() < 0.0; }),
                 f.points.end());
  EXPECT_NEAR(run(), 1.4 * (0.3 + 0.7 * 0.525 / 4.0), 1e-9) << "one wall: no passage";
}
