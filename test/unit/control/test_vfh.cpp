#include <gtest/gtest.h>

#include <cmath>

#include "ibis/control/sensor_geometry.h"
#include "ibis/control/vfh.h"
#include "robot_build.h"

using namespace ibis;
using namespace ibis::control;

namespace {

/// The gains the hand geometry below is worked out for (d_max 8 m, b = 1/64, r_rs = 1.07 m,
/// s_max 40 deg), independent of the tuned defaults.
VfhParams handParams() {
  VfhParams p;
  p.d_max_m = 8.0;
  p.b = 1.0 / 64.0;
  p.robot_radius_m = 0.77;
  p.safety_distance_m = 0.3;
  p.wide_valley_rad = deg2rad(40.0);
  return p;
}


/// Flat ground: beam at in-plane angle psi from a scanner at height h pitched p down meets the
/// ground at h / (sin p cos psi) (docs/study.md#45-sub-behaviour-4-braitenberg-map-of-the-rangefinders / §10.3).
ScanReading groundScan(const ScannerSpec& s) {
  ScanReading scan;
  for (int i = 0; i < s.beams; ++i) {
    const double psi = deg2rad(-50.0 + i);
    const double r = s.mount.z_m / (std::sin(s.mount.pitch_rad) * std::cos(psi));
    scan.range_m.push_back(r <= s.range_max_m ? r : s.range_max_m);
    scan.valid.push_back(r <= s.range_max_m ? 1 : 0);
  }
  return scan;
}

}  // namespace

TEST(ScannerGeometryTest, GroundRangesFollowTheTilt) {
  const SensorSuiteSpec b = test::ibisBuild();
  const ScannerGeometry g(b.scanner);
  ASSERT_EQ(g.beams(), 101);
  EXPECT_NEAR(g.ray(50).ground_range_m, 0.70 / std::sin(deg2rad(4.0)), 1e-9);  // 10.035 m ahead
  EXPECT_NEAR(g.ray(0).ground_range_m, 0.70 / (std::sin(deg2rad(4.0)) * std::cos(deg2rad(50.0))), 1e-9);
  EXPECT_NEAR(g.ray(100).ground_range_m, g.ray(0).ground_range_m, 1e-9);
  // the centre beam's ground point: x = 0.55 + r cos 4 deg, height 0
  const double r = g.ray(50).ground_range_m;
  EXPECT_NEAR(g.ray(50).pointB(r).x(), 0.55 + r * std::cos(deg2rad(4.0)), 1e-9);
  EXPECT_NEAR(g.ray(50).heightAt(r), 0.0, 1e-12);
  EXPECT_GT(g.ray(100).yaw_B_rad, 0.0);  // beam 100 = L+50 points left
}

TEST(ScannerGeometryTest, GroundHitsAtTheirExpectedRangeAreNotObstacles) {
  const SensorSuiteSpec b = test::ibisBuild();
  const ScannerGeometry g(b.scanner);
  const ScanReading scan = groundScan(b.scanner);
  for (int i = 0; i < 101; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    EXPECT_FALSE(g.isObstacle(i, scan.range_m[ui], true, 0.5)) << i;
    EXPECT_TRUE(g.isObstacle(i, scan.range_m[ui] - 1.0, true, 0.5)) << i;   // something 1 m before the ground
    EXPECT_FALSE(g.isObstacle(i, scan.range_m[ui] - 1.0, false, 0.5)) << i;  // no return
  }
  EXPECT_FALSE(g.isObstacle(50, 0.01, true, 0.5));  // below range_min (failure sentinel)
}

TEST(VfhTest, OpenFieldSteersAtTheTarget) {
  const SensorSuiteSpec b = test::ibisBuild();
  Vfh vfh(VfhParams{}, b.scanner);
  const ScanReading scan = groundScan(b.scanner);
  const VfhResult& r = vfh.update(scan, 0.2, 0.0);
  EXPECT_TRUE(vfh.points().empty());
  for (double h : vfh.primary()) EXPECT_EQ(h, 0.0);
  EXPECT_FALSE(r.blocked);
  EXPECT_NEAR(r.direction_rad, 0.2, 1e-12);
  EXPECT_DOUBLE_EQ(r.speed_factor, 1.0);
  EXPECT_DOUBLE_EQ(r.omega_radps, 0.0);
  // target outside the span is clipped to it, and with nothing seen the correction is zero
  const VfhResult& far = vfh.update(scan, 2.5, 0.0);
  EXPECT_NEAR(far.target_rad, deg2rad(90.0), 1e-12);
  EXPECT_DOUBLE_EQ(far.omega_radps, 0.0);
  // empty scan (no data yet) behaves like an open field
  EXPECT_NEAR(vfh.update(ScanReading{}, -0.1, 0.0).direction_rad, -0.1, 1e-12);
}

TEST(VfhTest, WallOnTheRightHalfSteersLeftOfIt) {
  const SensorSuiteSpec b = test::ibisBuild();
  VfhParams p;
  Vfh vfh(p, b.scanner);
  ScanReading scan = groundScan(b.scanner);
  for (int i = 0; i <= 50; ++i) scan.range_m[static_cast<std::size_t>(i)] = 3.0;  // L-50 .. L0
  const VfhResult& r = vfh.update(scan, 0.0, 0.0);
  ASSERT_FALSE(r.blocked);
  EXPECT_GT(r.direction_rad, 0.0);
  // Independent clearance check: the chosen direction keeps every obstacle point outside its
  // enlarged disc, |dir - beta| >= asin(r_rs / d) (up to one sector of quantisation).
  const double r_rs = p.robot_radius_m + p.safety_distance_m;
  ASSERT_FALSE(vfh.points().empty());
  for (const Vec2& q : vfh.points()) {
    const double d = q.norm(), beta = std::atan2(q.y(), q.x());
    EXPECT_GE(std::fabs(wrapAngle(r.direction_rad - beta)), std::asin(std::min(1.0, r_rs / d)) - p.sector_width_rad);
  }
  EXPECT_GT(r.omega_radps, 0.0);  // correction to the left of the target
  EXPECT_LT(r.speed_factor, 1.0);  // obstacle density ahead
  const WheelSpeeds u = vfhWheels(r, 0.84, 0.98);
  EXPECT_GT(u.right_mps, u.left_mps);
}

TEST(VfhTest, DensityAheadSetsTheSpeedFactor) {
  const SensorSuiteSpec b = test::ibisBuild();
  VfhParams p = handParams();  // a = 1, b = 1/64, h_m = 6
  Vfh vfh(p, b.scanner);
  const Vec2 pt(5.0, 0.0);
  const VfhResult& r = vfh.updatePoints(&pt, 1, 0.0, 0.0);
  // m = 1 - 25/64 = 0.609 < threshold_low: free; sectors at +-2.5 deg carry it
  EXPECT_FALSE(r.blocked);
  EXPECT_NEAR(r.density_ahead, 1.0 - 25.0 / 64.0, 1e-12);
  EXPECT_NEAR(r.speed_factor, 1.0 - (1.0 - 25.0 / 64.0) / 6.0, 1e-12);
  // gamma = asin(1.07 / 5) = 12.36 deg: the sector centred at 7.5 deg is covered, 12.5 deg is not
  EXPECT_GT(vfh.primary()[static_cast<std::size_t>(vfh.sectorOf(deg2rad(7.5)))], 0.0);
  EXPECT_EQ(vfh.primary()[static_cast<std::size_t>(vfh.sectorOf(deg2rad(12.5)))], 0.0);
}

TEST(VfhTest, HysteresisKeepsThePreviousStateBetweenThresholds) {
  const SensorSuiteSpec b = test::ibisBuild();
  VfhParams p = handParams();  // low 1, high 2; a point at 4 m adds m = 1 - 16/64 = 0.75
  Vfh vfh(p, b.scanner);
  const Vec2 three[3] = {{4.0, 0.0}, {4.0, 0.0}, {4.0, 0.0}};
  const int k = vfh.sectorOf(deg2rad(2.5));
  (void)vfh.updatePoints(three, 3, 0.0, 0.0);  // 2.25 > high: blocked
  EXPECT_EQ(vfh.binary()[static_cast<std::size_t>(k)], 1);
  (void)vfh.updatePoints(three, 2, 0.0, 0.0);  // 1.5: in between, stays blocked
  EXPECT_NEAR(vfh.primary()[static_cast<std::size_t>(k)], 1.5, 1e-12);
  EXPECT_EQ(vfh.binary()[static_cast<std::size_t>(k)], 1);
  (void)vfh.updatePoints(three, 1, 0.0, 0.0);  // 0.75 < low: free
  EXPECT_EQ(vfh.binary()[static_cast<std::size_t>(k)], 0);
  (void)vfh.updatePoints(three, 2, 0.0, 0.0);  // 1.5 again: stays free
  EXPECT_EQ(vfh.binary()[static_cast<std::size_t>(k)], 0);
  EXPECT_TRUE(vfh.isFree(deg2rad(2.5)));
}

TEST(VfhTest, EverythingBlockedTurnsInPlaceTowardTheFreerSide) {
  const SensorSuiteSpec b = test::ibisBuild();
  VfhParams p = handParams();
  Vfh vfh(p, b.scanner);
  // points within r_rs: each blocks the whole +-90 deg span; more of them on the right
  std::vector<Vec2> pts;
  for (int i = 0; i < 4; ++i) pts.emplace_back(0.9, 0.3);
  for (int i = 0; i < 6; ++i) pts.emplace_back(0.9, -0.3);
  for (int i = 0; i < 6; ++i) pts.emplace_back(6.0, -3.0);  // extra density on the right only
  const VfhResult& r = vfh.updatePoints(pts.data(), pts.size(), 0.0, 0.0);
  EXPECT_TRUE(r.blocked);
  EXPECT_DOUBLE_EQ(r.speed_factor, 0.0);
  EXPECT_GT(r.omega_radps, 0.0);  // turn left
  const WheelSpeeds u = vfhWheels(r, 0.84, 0.98);
  EXPECT_NEAR(u.left_mps, -u.right_mps, 1e-12);  // in place
}

TEST(VfhTest, WideValleyCandidateSitsHalfSmaxInsideTheBorder) {
  const SensorSuiteSpec b = test::ibisBuild();
  VfhParams p = handParams();
  Vfh vfh(p, b.scanner);
  // dense cluster straight ahead at 3 m blocks around 0; target inside the blocked part
  std::vector<Vec2> pts(6, Vec2(3.0, 0.0));
  const VfhResult& r = vfh.updatePoints(pts.data(), pts.size(), deg2rad(5.0), 0.0);
  ASSERT_FALSE(r.blocked);
  // blocked sectors: centres within asin(1.07/3) = 20.9 deg -> free from +-20 deg (sector edge);
  // wide valleys [20, 90] deg and [-90, -20] deg: candidates 20 +- 40/2 = +40 deg and -40 deg;
  // the target (+5 deg) is nearer to +40.
  EXPECT_NEAR(r.direction_rad, deg2rad(40.0), 1e-9);
  EXPECT_FALSE(r.narrow);
}
