#include <gtest/gtest.h>

#include <cmath>

#include "ibis/control/braitenberg.h"
#include "robot_build.h"

using namespace ibis;
using namespace ibis::control;
using test::groundRange;

namespace {

RangeReading echo(double r) {
  RangeReading x;
  x.fresh = true;
  x.echo = true;
  x.range_m = r;
  return x;
}
RangeReading noEcho() {
  RangeReading x;
  x.fresh = true;
  return x;
}

/// Every down-tilted unit sees the flat ground at h / sin(7 deg); FU sees nothing.
std::vector<RangeReading> groundReadings() {
  std::vector<RangeReading> r(7, echo(groundRange(0.50, 7.0)));
  r[test::kFU] = noEcho();
  return r;
}

constexpr double kShare = 0.84;  // sigma V = 0.6 * 1.4

}  // namespace

TEST(RangefinderGeometryTest, ClassifiesGroundObstaclesHolesAndOverhangs) {
  const SensorSuiteSpec b = test::ibisBuild();
  const RangeClassifyParams p;  // tol 0.4, clearance 1.05 m
  const RangefinderGeometry fc(b.rangefinders[test::kFC]);
  const double dg = groundRange(0.50, 7.0);  // 4.103 m
  EXPECT_NEAR(fc.ray().ground_range_m, dg, 1e-9);
  EXPECT_TRUE(fc.expectsGround(p.ground_tolerance_m));
  EXPECT_EQ(fc.classify(echo(dg), p).kind, HazardKind::None);
  EXPECT_EQ(fc.classify(echo(dg + 0.3), p).kind, HazardKind::None);
  const RangeHazard near = fc.classify(echo(2.0), p);
  EXPECT_EQ(near.kind, HazardKind::Convex);
  EXPECT_NEAR(near.horizontal_m, 2.0 * std::cos(deg2rad(7.0)), 1e-9);
  EXPECT_NEAR(near.point_B.x(), 0.62 + 2.0 * std::cos(deg2rad(7.0)), 1e-9);
  EXPECT_EQ(fc.classify(echo(6.0), p).kind, HazardKind::Concave);  // ground is lower: a hole
  const RangeHazard hole = fc.classify(noEcho(), p);
  EXPECT_EQ(hole.kind, HazardKind::Concave);
  EXPECT_NEAR(hole.point_B.x(), 0.62 + dg * std::cos(deg2rad(7.0)), 1e-9);
  EXPECT_EQ(fc.classify(echo(0.01), p).kind, HazardKind::None);  // failure sentinel: not a reading

  const RangefinderGeometry fu(b.rangefinders[test::kFU]);  // 0.55 m high, 20 deg up
  EXPECT_TRUE(fu.upTilted());
  // echo at 1 m: overhang at 0.55 + sin 20 = 0.89 m < 1.05 m
  EXPECT_EQ(fu.classify(echo(1.0), p).kind, HazardKind::Overhang);
  // echo at 3 m: 0.55 + 3 sin 20 = 1.58 m, the robot passes under
  EXPECT_EQ(fu.classify(echo(3.0), p).kind, HazardKind::None);
  EXPECT_EQ(fu.classify(noEcho(), p).kind, HazardKind::None);

  // a level unit never expects ground: any echo is an obstacle, silence is fine
  const RangefinderGeometry level(test::rangefinder("L", 0.0, 0.4, 0.5, 90.0, 0.0));
  EXPECT_FALSE(level.expectsGround(p.ground_tolerance_m));
  EXPECT_EQ(level.classify(echo(9.0), p).kind, HazardKind::Convex);
  EXPECT_EQ(level.classify(noEcho(), p).kind, HazardKind::None);
}

TEST(BraitenbergTest, GroundReadingsHaveNoEffect) {
  Braitenberg br(BraitenbergParams{}, test::ibisBuild().rangefinders);
  const BraitenbergResult& r = br.update(groundReadings(), {}, kShare);
  EXPECT_EQ(r.hazards, 0);
  EXPECT_DOUBLE_EQ(r.u.left_mps, kShare);
  EXPECT_DOUBLE_EQ(r.u.right_mps, kShare);
}

TEST(BraitenbergTest, FrontRightObstacleTurnsLeft) {
  BraitenbergParams p;
  Braitenberg br(p, test::ibisBuild().rangefinders);
  auto rd = groundReadings();
  rd[test::kFR] = echo(1.5);
  const BraitenbergResult& r = br.update(rd, {}, kShare);
  EXPECT_LT(r.u.left_mps, r.u.right_mps);  // left slower: turn LEFT, away from it
  // documented law by hand: yaw -25 deg, p = (4 - 1.5 cos 7) / 3.5
  const double prox = (4.0 - 1.5 * std::cos(deg2rad(7.0))) / 3.5;
  const double c = std::cos(deg2rad(25.0)), s = std::sin(deg2rad(25.0));
  const double v = kShare * (1.0 - c * prox);
  EXPECT_NEAR(br.proximity(test::kFR), prox, 1e-9);
  EXPECT_NEAR(r.u.right_mps, v, 1e-9);
  EXPECT_NEAR(r.u.left_mps, v - p.turn_speed_mps * std::min(1.0, p.turn_gain * s * c * prox), 1e-9);
  EXPECT_LT(r.u.right_mps, kShare);  // and it slows
}

TEST(BraitenbergTest, FrontLeftObstacleTurnsRightAndCentreSlowsBoth) {
  const BraitenbergParams p;
  Braitenberg br(p, test::ibisBuild().rangefinders);
  auto rd = groundReadings();
  rd[test::kFL] = echo(1.5);
  const BraitenbergResult& l = br.update(rd, {}, kShare);
  EXPECT_LT(l.u.right_mps, l.u.left_mps);

  rd = groundReadings();
  rd[test::kFC] = echo(1.0);
  const BraitenbergResult& c = br.update(rd, {}, kShare);
  EXPECT_LT(c.u.left_mps, kShare);
  EXPECT_LT(c.u.right_mps, kShare);
  EXPECT_LE(c.u.left_mps, c.u.right_mps);  // the centre bias breaks the tie to the left
  const double prox = (4.0 - 1.0 * std::cos(deg2rad(7.0))) / 3.5;
  EXPECT_NEAR(c.u.right_mps, kShare * (1.0 - prox), 1e-9);  // slow weight cos 0 = 1
  EXPECT_NEAR(c.u.right_mps - c.u.left_mps, p.turn_speed_mps * std::min(1.0, p.centre_bias * prox), 1e-9);
}

TEST(BraitenbergTest, HolesAndOverhangsAreHazards) {
  Braitenberg br(BraitenbergParams{}, test::ibisBuild().rangefinders);
  auto rd = groundReadings();
  rd[test::kFC] = echo(7.0);  // ground missing ahead
  const BraitenbergResult& h = br.update(rd, {}, kShare);
  EXPECT_EQ(br.hazard(test::kFC).kind, HazardKind::Concave);
  EXPECT_DOUBLE_EQ(br.proximity(test::kFC), 0.8);
  EXPECT_LT(h.u.left_mps, kShare);

  rd = groundReadings();
  rd[test::kFR] = noEcho();  // no return where ground is expected: hole to the front right
  (void)br.update(rd, {}, kShare);
  EXPECT_EQ(br.hazard(test::kFR).kind, HazardKind::Concave);
  EXPECT_LT(br.result().u.left_mps, br.result().u.right_mps);  // turns away from it

  rd = groundReadings();
  rd[test::kFU] = echo(1.0);  // low overhang ahead
  const BraitenbergResult& o = br.update(rd, {}, kShare);
  EXPECT_EQ(br.hazard(test::kFU).kind, HazardKind::Overhang);
  EXPECT_LT(o.speed_factor, 1.0);
}

TEST(BraitenbergTest, FailedSensorAndRearSensorAreIgnored) {
  Braitenberg br(BraitenbergParams{}, test::ibisBuild().rangefinders);
  auto rd = groundReadings();
  rd[test::kFR] = echo(1.0);
  std::vector<bool> failed(7, false);
  failed[test::kFR] = true;
  const BraitenbergResult& r = br.update(rd, failed, kShare);
  EXPECT_EQ(r.hazards, 0);
  EXPECT_DOUBLE_EQ(r.u.left_mps, kShare);
  EXPECT_DOUBLE_EQ(r.u.right_mps, kShare);

  rd = groundReadings();
  rd[test::kB] = echo(1.0);  // obstacle behind: nothing to avoid going forward
  const BraitenbergResult& b = br.update(rd, {}, kShare);
  EXPECT_EQ(b.hazards, 1);
  EXPECT_NEAR(b.u.left_mps, kShare, 1e-12);
  EXPECT_NEAR(b.u.right_mps, kShare, 1e-12);
}

TEST(BraitenbergTest, WeightOverridesByNameAndUnknownNames) {
  BraitenbergParams p;
  p.sensors.push_back({"FR", 0.0, 0.0, 0.5, {}});  // rewired: FR slows the right wheels
  Braitenberg br(p, test::ibisBuild().rangefinders);
  EXPECT_DOUBLE_EQ(br.rightWeight(test::kFR), 0.5);
  EXPECT_DOUBLE_EQ(br.leftWeight(test::kFR), 0.0);
  auto rd = groundReadings();
  rd[test::kFR] = echo(1.5);
  const BraitenbergResult& r = br.update(rd, {}, kShare);
  EXPECT_LT(r.u.right_mps, r.u.left_mps);

  BraitenbergParams bad;
  bad.sensors.push_back({"XX", 0.0, 0.0, 0.0, Where{"ctrl.yaml", 9, "braitenberg.sensors.XX"}});
  try {
    Braitenberg b2(bad, test::ibisBuild().rangefinders);
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("ctrl.yaml:9: braitenberg.sensors.XX"), std::string::npos);
  }
}

// wheelsWithin (the goal-aware variant): a convex hazard farther than the limit is dropped from the
// map, one within it counts as in wheels(); result() is left as classify() and wheels() made it.
TEST(BraitenbergTest, WheelsWithinDropsOnlyConvexHazardsBeyondTheLimit) {
  BraitenbergParams p;
  Braitenberg br(p, test::ibisBuild().rangefinders);
  auto rd = groundReadings();
  rd[test::kFR] = echo(1.5);
  const WheelSpeeds all = br.update(rd, {}, kShare).u;
  const double h = br.hazard(test::kFR).horizontal_m;
  ASSERT_EQ(br.hazard(test::kFR).kind, HazardKind::Convex);
  const WheelSpeeds within = br.wheelsWithin(kShare, h + 0.01);
  EXPECT_DOUBLE_EQ(within.left_mps, all.left_mps);
  EXPECT_DOUBLE_EQ(within.right_mps, all.right_mps);
  const WheelSpeeds beyond = br.wheelsWithin(kShare, h - 0.01);
  EXPECT_DOUBLE_EQ(beyond.left_mps, kShare) << "nothing else is seen: the free-field command";
  EXPECT_DOUBLE_EQ(beyond.right_mps, kShare);
  EXPECT_DOUBLE_EQ(br.result().u.left_mps, all.left_mps) << "result() unchanged";
  // A hole counts at any limit.
  rd = groundReadings();
  rd[test::kFL] = echo(groundRange(0.50, 7.0) + 2.0);
  const WheelSpeeds hole = br.update(rd, {}, kShare).u;
  ASSERT_EQ(br.hazard(test::kFL).kind, HazardKind::Concave);
  const WheelSpeeds hole_within = br.wheelsWithin(kShare, 0.0);
  EXPECT_DOUBLE_EQ(hole_within.left_mps, hole.left_mps);
  EXPECT_DOUBLE_EQ(hole_within.right_mps, hole.right_mps);
  EXPECT_LT(hole.right_mps, kShare);
}
