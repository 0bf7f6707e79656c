// SensorSuite against analytic geometry (tilted fans, tilted single beams, overhangs, radar cones,
// bumper strips), geodesy formulas, noise statistics, sampling rates and determinism.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "ibis/robot/platform.h"
#include "ibis/sensors/robot_file.h"
#include "ibis/sensors/sensor_suite.h"

using namespace ibis;
using namespace ibis::sensors;

namespace {

constexpr double kDeg = kPi / 180.0;

world::World openWorld() {
  world::World w;
  w.name = "open";
  w.bounds = {-50.0, 50.0, -50.0, 50.0};
  return w;
}

// The default suite with every noise switched off and no sensors in lists.
SensorSuiteSpec quietSpec() {
  SensorSuiteSpec s;
  s.scanner.noise_std_m = 0.0;
  s.gps.noise_std_m = 0.0;
  s.gps.noise_vertical_std_m = 0.0;
  s.compass.noise_std_rad = 0.0;
  s.inclinometer.noise_std_rad = 0.0;
  s.imu.gyro_noise_std_radps = 0.0;
  s.imu.accel_noise_std_mps2 = 0.0;
  return s;
}

robot::PlatformState at(const Pose2& X) {
  robot::PlatformState st;
  st.X_WB = X;
  return st;
}

RangefinderSpec rangefinder(const std::string& name, const MountPose& m) {
  RangefinderSpec r;
  r.name = name;
  r.mount = m;
  r.noise_std_m = 0.0;
  return r;
}

world::Box box(Vec2 centre, Vec2 size, double height, double z_min = 0.0, double yaw = 0.0) {
  world::Box b;
  b.centre_m = centre;
  b.size_m = size;
  b.height_m = height;
  b.z_min_m = z_min;
  b.yaw_rad = yaw;
  return b;
}

}  // namespace

TEST(Scanner, TiltedFanMeetsFlatGroundAtExactRanges) {
  const world::World w = openWorld();
  for (const double pitch_deg : {4.0, 10.0}) {
    SensorSuiteSpec spec = quietSpec();
    spec.scanner.mount = {0.55, 0.10, 0.70, 0.0, pitch_deg * kDeg, 0.0};
    SensorSuite suite(spec, w, Rng(1));
    SensorFrame f = suite.makeFrame();
    suite.sampleAll(at({2.0, -3.0, 0.7}), 0.0, f);
    ASSERT_EQ(f.scan.range_m.size(), 101u);
    EXPECT_TRUE(f.scan.fresh);
    const double h = 0.70, p = pitch_deg * kDeg;
    for (int i = 0; i < 101; ++i) {
      const double psi = (-50.0 + i) * kDeg;  // 1 deg spacing, rightmost first
      // The fan lies in the tilted plane: direction (cos p cos psi, sin psi, -sin p cos psi).
      const double expected = h / (std::sin(p) * std::cos(psi));
      EXPECT_NEAR(f.scan.range_m[i], expected, 1e-9) << "beam " << i << " pitch " << pitch_deg;
      EXPECT_EQ(f.scan.valid[i], 1);
    }
    // Hand value: centre beam 0.70/sin(4 deg) = 0.70/0.0697565 = 10.0349 m.
    if (pitch_deg == 4.0) EXPECT_NEAR(f.scan.range_m[50], 10.0349, 1e-4);
  }
}

TEST(Scanner, LevelScannerInOpenSpaceHasNoReturns) {
  const world::World w = openWorld();
  SensorSuiteSpec spec = quietSpec();
  spec.scanner.mount.pitch_rad = 0.0;
  SensorSuite suite(spec, w, Rng(1));
  SensorFrame f = suite.makeFrame();
  suite.sampleAll(at({}), 0.0, f);
  for (int i = 0; i < 101; ++i) {
    EXPECT_EQ(f.scan.valid[i], 0);
    EXPECT_EQ(f.scan.range_m[i], 80.0);
  }
}

TEST(Scanner, BoxInFrontIsReadByTheCentreBeam) {
  world::World w = openWorld();
  // Robot at (1, 1) facing north; the box's near face is the plane y = 6.5.
  w.boxes.push_back(box({1.0, 7.0}, {4.0, 1.0}, 2.0));
  SensorSuiteSpec spec = quietSpec();  // default mount: x 0.55, z 0.70, pitch 4 deg
  SensorSuite suite(spec, w, Rng(1));
  SensorFrame f = suite.makeFrame();
  suite.sampleAll(at({1.0, 1.0, kPi / 2}), 0.0, f);
  const double D = 6.5 - (1.0 + 0.55);  // horizontal distance from the scanner to the face: 4.95 m
  const double p = 4.0 * kDeg;
  EXPECT_NEAR(f.scan.range_m[50], D / std::cos(p), 1e-9);
  EXPECT_EQ(f.scan.valid[50], 1);
  // L+10 and L-10 still land on the face (lateral offset 4.95 tan 10 = 0.87 m < 2 m).
  EXPECT_NEAR(f.scan.range_m[60], D / (std::cos(p) * std::cos(10 * kDeg)), 1e-9);
  EXPECT_NEAR(f.scan.range_m[40], D / (std::cos(p) * std::cos(10 * kDeg)), 1e-9);
  // L+50 misses the box (lateral offset 5.9 m) and sees the ground instead.
  EXPECT_NEAR(f.scan.range_m[100], 0.70 / (std::sin(p) * std::cos(50 * kDeg)), 1e-9);
}

TEST(Scanner, UpsideDownMountIsCastRayByRayAndReadsTheMirroredScan) {
  // Rolled 180 deg, the fan turns clockwise: not a RayFan, so the suite casts its beams one by
  // one. Level, it must read beam i where the upright scanner reads beam n-1-i, obstacles and
  // misses alike, through the suite's one obstacle grid (which a contact checker can share).
  world::World w = openWorld();
  w.boxes.push_back(box({1.0, 7.0}, {4.0, 1.0}, 2.0));
  w.cylinders.push_back({"c", {-2.0, 4.0}, 0.5, 0.0, 1.0});
  SensorSuiteSpec up = quietSpec();
  up.scanner.mount.pitch_rad = 0.0;
  SensorSuiteSpec flipped = up;
  flipped.scanner.mount.roll_rad = kPi;
  SensorSuite a(up, w, Rng(1)), b(flipped, w, Rng(1));
  SensorFrame fa = a.makeFrame(), fb = b.makeFrame();
  a.sampleAll(at({1.0, 1.0, kPi / 2}), 0.0, fa);
  b.sampleAll(at({1.0, 1.0, kPi / 2}), 0.0, fb);
  const int n = up.scanner.beams;
  int returns = 0;
  for (int i = 0; i < n; ++i) {
    EXPECT_EQ(fb.scan.valid[i], fa.scan.valid[n - 1 - i]) << i;
    EXPECT_NEAR(fb.scan.range_m[i], fa.scan.range_m[n - 1 - i], 1e-9) << i;
    returns += fa.scan.valid[i];
  }
  EXPECT_GT(returns, 20);  // the box and the cylinder
  EXPECT_LT(returns, n);   // and misses
  ASSERT_TRUE(a.obstacleGrid());
  const world::ContactChecker shared(a.obstacleGrid());
  EXPECT_TRUE(shared.inContact({1.0, 6.2, 0.0}, Footprint{}));  // body y up to 6.625 > 6.5
  EXPECT_FALSE(shared.inContact({1.0, 4.0, 0.0}, Footprint{}));
}

TEST(Scanner, NoiseIsAddedAndClamped) {
  world::World w = openWorld();
  w.boxes.push_back(box({5.0, 0.0}, {1.0, 30.0}, 2.0));  // face at x = 4.5
  SensorSuiteSpec spec = quietSpec();
  spec.scanner.mount.pitch_rad = 0.0;
  spec.scanner.noise_std_m = 0.05;
  SensorSuite suite(spec, w, Rng(7));
  SensorFrame f = suite.makeFrame();
  suite.sampleAll(at({}), 0.0, f);
  double sum = 0.0, sum2 = 0.0;
  for (int i = 0; i < 101; ++i) {
    const double psi = (-50.0 + i) * kDeg;
    const double e = f.scan.range_m[i] - (4.5 - 0.55) / std::cos(psi);
    sum += e;
    sum2 += e * e;
  }
  const double sd = std::sqrt(sum2 / 101);
  EXPECT_GT(sd, 0.03);
  EXPECT_LT(sd, 0.07);
  EXPECT_LT(std::abs(sum / 101), 0.02);
}

TEST(Rangefinder, DownTiltedUnitReadsFlatGroundAtHOverSinDelta) {
  const world::World w = openWorld();
  SensorSuiteSpec spec = quietSpec();
  spec.rangefinders.push_back(rangefinder("FL", {0.62, 0.30, 0.50, 25 * kDeg, 8 * kDeg, 0.0}));
  spec.rangefinders.push_back(rangefinder("SR", {0.0, -0.40, 0.50, -80 * kDeg, 10 * kDeg, 0.0}));
  spec.rangefinders.push_back(rangefinder("FU", {0.62, 0.0, 0.70, 0.0, -20 * kDeg, 0.0}));
  SensorSuite suite(spec, w, Rng(1));
  SensorFrame f = suite.makeFrame();
  ASSERT_EQ(f.ranges.size(), 3u);
  suite.sampleAll(at({-4.0, 2.0, -2.0}), 0.0, f);
  EXPECT_TRUE(f.ranges[0].echo);
  EXPECT_NEAR(f.ranges[0].range_m, 0.50 / std::sin(8 * kDeg), 1e-9);  // 3.593 m
  EXPECT_TRUE(f.ranges[1].echo);
  EXPECT_NEAR(f.ranges[1].range_m, 0.50 / std::sin(10 * kDeg), 1e-9);  // 2.879 m
  EXPECT_FALSE(f.ranges[2].echo);  // FU: open sky
}

TEST(Rangefinder, UpwardUnitReadsTheOverhang) {
  world::World w = openWorld();
  // Overhang with its underside at 1.20 m, spanning x in [1, 5] in front of the robot.
  w.boxes.push_back(box({3.0, 0.0}, {4.0, 3.0}, 0.5, 1.20));
  SensorSuiteSpec spec = quietSpec();
  spec.rangefinders.push_back(rangefinder("FU", {0.62, 0.0, 0.70, 0.0, -20 * kDeg, 0.0}));
  SensorSuite suite(spec, w, Rng(1));
  SensorFrame f = suite.makeFrame();
  suite.sampleAll(at({}), 0.0, f);
  ASSERT_TRUE(f.ranges[0].echo);
  // Climbs 0.50 m to the underside: range 0.50 / sin 20 = 1.462 m (hits x = 0.62 + 1.374 = 1.99).
  EXPECT_NEAR(f.ranges[0].range_m, 0.50 / std::sin(20 * kDeg), 1e-9);
}

TEST(Rangefinder, EchoOnlyWithinItsRangeWindow) {
  world::World w = openWorld();
  w.boxes.push_back(box({1.12, 5.0}, {0.2, 1.0}, 2.0));  // near face x = 1.02: 0.40 m from a level unit at x 0.62
  SensorSuiteSpec spec = quietSpec();
  spec.rangefinders.push_back(rangefinder("near", {0.62, 0.0, 0.50, 0.0, 0.0, 0.0}));
  SensorSuite suite(spec, w, Rng(1));
  SensorFrame f = suite.makeFrame();
  suite.sampleAll(at({0.0, 5.0, 0.0}), 0.0, f);
  EXPECT_FALSE(f.ranges[0].echo);  // 0.40 m < range_min 0.5
  suite.sampleAll(at({-0.2, 5.0, 0.0}), 0.0, f);
  EXPECT_TRUE(f.ranges[0].echo);  // 0.60 m
  EXPECT_NEAR(f.ranges[0].range_m, 0.60, 1e-9);
  suite.sampleAll(at({-9.8, 5.0, 0.0}), 0.0, f);
  EXPECT_FALSE(f.ranges[0].echo);  // 10.20 m > range_max 10
  EXPECT_EQ(f.ranges[0].range_m, 10.0);
}

TEST(Radar, PresenceTogglesAtTheFifteenMetreEdge) {
  world::World w = openWorld();
  // A wall across the cone, its face the plane x = 20: a ray at angle theta off the axis meets it
  // at D / cos(theta), D = 20 - (x + 0.6) the axial distance.
  w.boxes.push_back(box({20.5, 0.0}, {1.0, 20.0}, 1.5));
  SensorSuiteSpec spec = quietSpec();
  RadarSpec r;
  r.name = "radar_front";
  r.mount = {0.60, 0.0, 0.40, 0.0, 0.0, 0.0};
  spec.radars.push_back(r);
  SensorSuite suite(spec, w, Rng(1));
  SensorFrame f = suite.makeFrame();
  ASSERT_EQ(f.radars.size(), 1u);
  auto presenceAt = [&](double x) {
    suite.sampleAll(at({x, 0.0, 0.0}), 0.0, f);
    return f.radars[0].presence;
  };
  EXPECT_FALSE(presenceAt(0.0));   // D = 19.4 m
  EXPECT_FALSE(presenceAt(4.2));   // D = 15.2 m: every ray is beyond 15 m
  EXPECT_TRUE(presenceAt(4.5));    // D = 14.9 m: the axis ray is inside
  EXPECT_TRUE(presenceAt(10.0));   // D = 9.4 m
  EXPECT_TRUE(presenceAt(17.2));   // D = 2.2 m
  EXPECT_FALSE(presenceAt(17.6));  // D = 1.8 m: even the cone edge reads 1.8/cos 15 = 1.86 < 2
  // The obstacle leaves again when the robot backs off.
  EXPECT_FALSE(presenceAt(3.0));
}

TEST(Radar, ConeEdgesAndGroundIsIgnored) {
  world::World w = openWorld();
  SensorSuiteSpec spec = quietSpec();
  RadarSpec r;
  r.name = "radar";
  r.mount = {0.60, 0.0, 0.40, 0.0, 0.0, 0.0};
  spec.radars.push_back(r);
  RadarSpec down = r;
  down.name = "radar_down";
  down.mount.pitch_rad = 10 * kDeg;  // meets the ground at 0.4 / sin 10 = 2.3 m, inside [2, 15]
  spec.radars.push_back(down);
  // A 0.3 m pole 8 m from the radar at bearing 14 deg (inside the 15 deg cone), another at -20 deg.
  auto pole = [](double bearing_deg) {
    world::Cylinder c;
    c.centre_m = {0.6 + 8.0 * std::cos(bearing_deg * kDeg), 8.0 * std::sin(bearing_deg * kDeg)};
    c.radius_m = 0.3;
    c.height_m = 1.5;
    return c;
  };
  w.cylinders.push_back(pole(14.0));
  SensorSuite in(spec, w, Rng(1));
  SensorFrame f = in.makeFrame();
  in.sampleAll(at({}), 0.0, f);
  EXPECT_TRUE(f.radars[0].presence);

  w.cylinders = {pole(-20.0)};
  SensorSuite out(spec, w, Rng(1));
  out.sampleAll(at({}), 0.0, f);
  EXPECT_FALSE(f.radars[0].presence);
  EXPECT_FALSE(f.radars[1].presence);  // the ground is not a radar target
}

TEST(Bumper, FrontStripTouchesABoxButNotTenCentimetresAway) {
  SensorSuiteSpec spec = quietSpec();
  BumperSpec front;
  front.name = "bumper_front";
  BumperSpec rear;
  rear.name = "bumper_rear";
  rear.front = false;
  spec.bumpers = {front, rear};
  // Robot at the origin facing +x: its front face is x = 0.65, the strip reaches x = 0.70.
  auto contactWithBoxAt = [&](double face_x, std::vector<bool>& out) {
    world::World w = openWorld();
    w.boxes.push_back(box({face_x + 0.5, 0.0}, {1.0, 2.0}, 1.0));
    SensorSuite suite(spec, w, Rng(1));
    SensorFrame f = suite.makeFrame();
    suite.sample(at({}), 0.0, f);
    out = {f.bumpers[0].contact, f.bumpers[1].contact};
    EXPECT_TRUE(f.bumpers[0].fresh);
  };
  std::vector<bool> c;
  contactWithBoxAt(0.65 + 0.03, c);
  EXPECT_TRUE(c[0]);
  EXPECT_FALSE(c[1]);
  contactWithBoxAt(0.65 + 0.10, c);
  EXPECT_FALSE(c[0]);
  EXPECT_FALSE(c[1]);
  // Behind: the rear strip, not the front one.
  contactWithBoxAt(-0.65 - 0.03 - 1.0, c);
  EXPECT_FALSE(c[0]);
  EXPECT_TRUE(c[1]);
}

TEST(Bumper, APitUnderTheStripIsNotAContact) {
  world::World w = openWorld();
  world::Hole h;
  h.centre_m = {0.9, 0.0};  // covers the front strip's centre (0.65, 0)
  h.size_m = {1.0, 2.0};
  w.holes.push_back(h);
  SensorSuiteSpec spec = quietSpec();
  BumperSpec front;
  front.name = "bumper_front";
  spec.bumpers = {front};
  SensorSuite suite(spec, w, Rng(1));
  SensorFrame f = suite.makeFrame();
  suite.sample(at({}), 0.0, f);
  EXPECT_FALSE(f.bumpers[0].contact);
}

TEST(Gps, EnuGeodeticRoundTripAndWgs84Radii) {
  const GeodeticOrigin o;  // Warsaw, 100 m
  for (const Vec3& p : {Vec3(10.0, 20.0, 0.5), Vec3(-300.0, 150.0, 2.0), Vec3(1000.0, -2000.0, 30.0)}) {
    double lat = 0, lon = 0, h = 0;
    enuToGeodetic(o, p, lat, lon, h);
    const Vec3 back = geodeticToEnu(o, lat, lon, h);
    EXPECT_NEAR((back - p).norm(), 0.0, 1e-3) << p.transpose();
  }
  // Independent oracle for a small offset: WGS-84 meridian and prime-vertical radii.
  const double a = 6378137.0, f = 1.0 / 298.257223563, e2 = f * (2.0 - f);
  const double phi = o.latitude_deg * kDeg;
  const double w = 1.0 - e2 * std::sin(phi) * std::sin(phi);
  const double M = a * (1.0 - e2) / std::pow(w, 1.5);
  const double N = a / std::sqrt(w);
  double lat = 0, lon = 0, h = 0;
  enuToGeodetic(o, Vec3(10.0, 20.0, 0.5), lat, lon, h);
  // The origin is 100 m above the ellipsoid: the local radii grow by that height.
  EXPECT_NEAR(lat - o.latitude_deg, 20.0 / (M + o.height_m) / kDeg, 2e-9);  // 2e-9 deg ~ 0.2 mm
  EXPECT_NEAR(lon - o.longitude_deg, 10.0 / ((N + o.height_m) * std::cos(phi)) / kDeg, 2e-9);
  EXPECT_NEAR(h, o.height_m + 0.5, 1e-4);  // plus ~4e-5 m of earth curvature over 22 m
}

TEST(Gps, SuiteReportsTheAntennaPosition) {
  world::World w = openWorld();
  w.origin = {36.7150, -4.4780, 50.0};
  SensorSuiteSpec spec = quietSpec();
  spec.gps.antenna = {-0.30, 0.0, 1.10, 0.0, 0.0, 0.0};
  SensorSuite suite(spec, w, Rng(1));
  SensorFrame f = suite.makeFrame();
  suite.sampleAll(at({3.0, 4.0, 0.5}), 0.0, f);
  EXPECT_TRUE(f.gps.fresh);
  EXPECT_EQ(f.gps.fix_quality, 1);
  EXPECT_EQ(f.gps.satellites, 9);
  EXPECT_EQ(f.gps.hdop, 0.9);
  const Vec3 enu = geodeticToEnu(w.origin, f.gps.latitude_deg, f.gps.longitude_deg, f.gps.altitude_m);
  EXPECT_NEAR(enu.x(), 3.0 - 0.3 * std::cos(0.5), 1e-3);
  EXPECT_NEAR(enu.y(), 4.0 - 0.3 * std::sin(0.5), 1e-3);
  EXPECT_NEAR(enu.z(), 1.10, 1e-3);
}

TEST(Gps, NoiseStatisticsMatchTheSpec) {
  const world::World w = openWorld();
  SensorSuiteSpec spec;  // default noise: 0.3 m horizontal, 0.6 m vertical
  spec.gps.antenna = {};
  SensorSuite suite(spec, w, Rng(42));
  SensorFrame f = suite.makeFrame();
  const int n = 2000;
  Vec3 sum = Vec3::Zero(), sum2 = Vec3::Zero();
  for (int i = 0; i < n; ++i) {
    suite.sampleAll(at({5.0, -5.0, 0.0}), 0.0, f);
    const Vec3 e = geodeticToEnu(w.origin, f.gps.latitude_deg, f.gps.longitude_deg, f.gps.altitude_m) -
                   Vec3(5.0, -5.0, 0.0);
    sum += e;
    sum2 += e.cwiseProduct(e);
  }
  const Vec3 mean = sum / n;
  const Vec3 sd = ((sum2 / n) - mean.cwiseProduct(mean)).cwiseSqrt() * std::sqrt(n / (n - 1.0));
  EXPECT_NEAR(sd.x(), 0.3, 0.03);
  EXPECT_NEAR(sd.y(), 0.3, 0.03);
  EXPECT_NEAR(sd.z(), 0.6, 0.06);
  // Unbiased: within 4 standard errors.
  EXPECT_LT(std::abs(mean.x()), 4 * 0.3 / std::sqrt(n));
  EXPECT_LT(std::abs(mean.y()), 4 * 0.3 / std::sqrt(n));
  EXPECT_LT(std::abs(mean.z()), 4 * 0.6 / std::sqrt(n));
}

TEST(Rates, FiveHertzGpsInAHundredHertzLoop) {
  const world::World w = openWorld();
  const SensorSuiteSpec spec = quietSpec();
  SensorSuite suite(spec, w, Rng(1));
  SensorFrame f = suite.makeFrame();
  std::vector<double> gps_times;
  int scans = 0, imus = 0, odos = 0;
  double last_gps_t = -1.0;
  for (int i = 0; i < 1000; ++i) {
    const double t = i * 0.01;
    suite.sample(at({}), t, f);
    EXPECT_EQ(f.t_s, t);
    if (f.gps.fresh) gps_times.push_back(f.gps.t_s);
    if (!f.gps.fresh) EXPECT_EQ(f.gps.t_s, last_gps_t);  // a stale reading keeps its sample time
    last_gps_t = f.gps.t_s;
    scans += f.scan.fresh;
    imus += f.imu.fresh;
    odos += f.odometry.fresh;
  }
  ASSERT_EQ(gps_times.size(), 50u);
  for (std::size_t k = 0; k < gps_times.size(); ++k) EXPECT_NEAR(gps_times[k], 0.2 * k, 1e-9);
  EXPECT_NEAR(gps_times.back(), 9.8, 1e-9);
  EXPECT_EQ(scans, 200);  // 20 Hz
  EXPECT_EQ(imus, 1000);  // 100 Hz
  EXPECT_EQ(odos, 500);   // 50 Hz
}

TEST(Rates, AccumulatedLoopTimeDoesNotDrop) {
  // A loop that sums dt (t drifts by rounding) still gets every 5 Hz sample.
  const world::World w = openWorld();
  SensorSuite suite(quietSpec(), w, Rng(1));
  SensorFrame f = suite.makeFrame();
  int n = 0;
  double t = 0.0;
  for (int i = 0; i < 1000; ++i, t += 0.01) {
    suite.sample(at({}), t, f);
    n += f.gps.fresh;
  }
  EXPECT_EQ(n, 50);
}

TEST(StateSensors, CompassImuInclinometerOdometry) {
  const world::World w = openWorld();
  SensorSuiteSpec spec = quietSpec();
  SensorSuite suite(spec, w, Rng(1));
  SensorFrame f = suite.makeFrame();
  robot::PlatformParams pp;
  robot::SkidSteerPlatform pf(pp, {1.0, 2.0, 3.1});
  for (int i = 0; i < 100; ++i) pf.step({1.0, 1.4}, 0.01);
  const robot::PlatformState& s = pf.state();
  suite.sampleAll(s, s.t_s, f);
  EXPECT_NEAR(f.compass.yaw_rad, s.X_WB.yaw_rad, 1e-15);
  EXPECT_LE(std::abs(f.compass.yaw_rad), kPi);
  EXPECT_NEAR(f.imu.gyro_z_radps, s.omega_radps + spec.imu.gyro_bias_radps, 1e-15);
  EXPECT_NEAR(f.imu.accel_x_mps2, s.accel_x_mps2, 1e-15);
  EXPECT_NEAR(f.imu.accel_y_mps2, s.v_mps * s.omega_radps, 1e-15);
  EXPECT_EQ(f.inclinometer.roll_rad, 0.0);
  EXPECT_EQ(f.inclinometer.pitch_rad, 0.0);
  EXPECT_EQ(f.odometry.X_OB.x_m, s.X_OB_encoders.x_m);
  EXPECT_EQ(f.odometry.X_OB.yaw_rad, s.X_OB_encoders.yaw_rad);
  EXPECT_NEAR(f.odometry.v_mps, 1.01 * s.v_mps, 1e-12);  // encoder scale error
  EXPECT_NEAR(f.odometry.omega_radps, 1.01 * (s.right_wheel_mps - s.left_wheel_mps) / 0.70, 1e-12);
}

TEST(Determinism, SameSeedSameFramesDifferentSeedDiffers) {
  world::World w = openWorld();
  w.boxes.push_back(box({6.0, 1.0}, {1.0, 1.0}, 1.0));
  const RobotDescription d = loadRobot(std::string(IBIS_SOURCE_DIR) + "/experiments/robots/ibis.yaml");
  SensorSuite a(d.sensors, w, Rng(123)), b(d.sensors, w, Rng(123)), c(d.sensors, w, Rng(124));
  SensorFrame fa = a.makeFrame(), fb = b.makeFrame(), fc = c.makeFrame();
  robot::SkidSteerPlatform pf(d.platform, {});
  bool any_diff = false;
  for (int i = 0; i < 200; ++i) {
    const double t = i * 0.01;
    pf.step({1.0, 0.8}, 0.01);
    a.sample(pf.state(), t, fa);
    b.sample(pf.state(), t, fb);
    c.sample(pf.state(), t, fc);
    ASSERT_EQ(fa.scan.range_m, fb.scan.range_m);
    ASSERT_EQ(fa.scan.valid, fb.scan.valid);
    for (std::size_t k = 0; k < fa.ranges.size(); ++k) {
      ASSERT_EQ(fa.ranges[k].range_m, fb.ranges[k].range_m);
      ASSERT_EQ(fa.ranges[k].echo, fb.ranges[k].echo);
    }
    ASSERT_EQ(fa.gps.latitude_deg, fb.gps.latitude_deg);
    ASSERT_EQ(fa.gps.longitude_deg, fb.gps.longitude_deg);
    ASSERT_EQ(fa.gps.altitude_m, fb.gps.altitude_m);
    ASSERT_EQ(fa.compass.yaw_rad, fb.compass.yaw_rad);
    ASSERT_EQ(fa.imu.gyro_z_radps, fb.imu.gyro_z_radps);
    ASSERT_EQ(fa.imu.accel_x_mps2, fb.imu.accel_x_mps2);
    ASSERT_EQ(fa.inclinometer.roll_rad, fb.inclinometer.roll_rad);
    any_diff = any_diff || fa.scan.range_m != fc.scan.range_m || fa.gps.latitude_deg != fc.gps.latitude_deg ||
               fa.compass.yaw_rad != fc.compass.yaw_rad;
  }
  EXPECT_TRUE(any_diff);
  EXPECT_NE(fa.scan.range_m, fc.scan.range_m);
}

TEST(Frame, MakeFrameSizesEveryVector) {
  const RobotDescription d = loadRobot(std::string(IBIS_SOURCE_DIR) + "/experiments/robots/ibis.yaml");
  const world::World w = openWorld();
  SensorSuite suite(d.sensors, w, Rng(1));
  const SensorFrame f = suite.makeFrame();
  EXPECT_EQ(f.scan.range_m.size(), 101u);
  EXPECT_EQ(f.scan.valid.size(), 101u);
  EXPECT_EQ(f.ranges.size(), 7u);
  EXPECT_EQ(f.radars.size(), 3u);
  EXPECT_EQ(f.bumpers.size(), 2u);
}
