#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "ibis/core/geometry.h"
#include "ibis/core/rng.h"

namespace ibis {

TEST(Rng, SameSeedSameSequence) {
  Rng a(42), b(42);
  for (int i = 0; i < 1000; ++i) ASSERT_EQ(a.uniform01(), b.uniform01());
}

TEST(Rng, ChildStreamsAreIndependentOfSiblingsAndDrawOrder) {
  const Rng master(7);
  Rng gps_first = master.child("sensor/gps");
  // Drawing from another stream must not change the gps stream.
  Rng scanner = master.child("sensor/scanner");
  for (int i = 0; i < 100; ++i) (void)scanner.uniform01();
  Rng gps_second = master.child("sensor/gps");
  for (int i = 0; i < 100; ++i) ASSERT_EQ(gps_first.uniform01(), gps_second.uniform01());
  EXPECT_NE(master.child("sensor/gps").seed(), master.child("sensor/scanner").seed());
  EXPECT_NE(Rng(7).child("run/0").seed(), Rng(8).child("run/0").seed());
}

TEST(Rng, GaussianMomentsMatch) {
  Rng r(123);
  const int n = 200000;
  double sum = 0, sum_sq = 0;
  for (int i = 0; i < n; ++i) {
    const double v = r.gaussian(2.0, 0.5);
    sum += v;
    sum_sq += v * v;
  }
  const double mean = sum / n, var = sum_sq / n - mean * mean;
  EXPECT_NEAR(mean, 2.0, 0.005);
  EXPECT_NEAR(std::sqrt(var), 0.5, 0.005);
}

TEST(Rng, UniformInUnitInterval) {
  Rng r(1);
  double lo = 1, hi = 0;
  for (int i = 0; i < 100000; ++i) {
    const double u = r.uniform01();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    lo = std::min(lo, u);
    hi = std::max(hi, u);
  }
  EXPECT_LT(lo, 1e-3);
  EXPECT_GT(hi, 1.0 - 1e-3);
}

TEST(Geometry, WrapAngle) {
  EXPECT_NEAR(wrapAngle(3 * kPi), kPi, 1e-12);
  EXPECT_NEAR(wrapAngle(-kPi), kPi, 1e-12);  // (-pi, pi]
  EXPECT_NEAR(wrapAngle(0.5), 0.5, 1e-15);
  EXPECT_NEAR(wrapAngle(-7.0), -7.0 + 2 * kPi, 1e-12);
}

TEST(Geometry, PoseCompositionAndInverse) {
  const Pose2 X_WB{1.0, 2.0, kPi / 2};
  const Pose2 X_BC{1.0, 0.0, 0.0};
  const Pose2 X_WC = X_WB * X_BC;
  EXPECT_NEAR(X_WC.x_m, 1.0, 1e-12);  // 1 m forward of a robot facing +y
  EXPECT_NEAR(X_WC.y_m, 3.0, 1e-12);
  const Pose2 I = X_WB * X_WB.inverse();
  EXPECT_NEAR(I.x_m, 0.0, 1e-12);
  EXPECT_NEAR(I.y_m, 0.0, 1e-12);
  EXPECT_NEAR(I.yaw_rad, 0.0, 1e-12);
  const Vec2 p = X_WB.inverseTransformPoint(X_WB.transformPoint(Vec2(0.3, -0.7)));
  EXPECT_NEAR(p.x(), 0.3, 1e-12);
  EXPECT_NEAR(p.y(), -0.7, 1e-12);
}

TEST(Geometry, DownTiltedMountPointsDown) {
  // MRPT convention: positive pitch turns the sensor's x axis towards -z.
  MountPose m;
  m.pitch_rad = deg2rad(10.0);
  const Vec3 x_axis = m.rotation() * Vec3::UnitX();
  EXPECT_NEAR(x_axis.z(), -std::sin(deg2rad(10.0)), 1e-12);
  EXPECT_NEAR(x_axis.x(), std::cos(deg2rad(10.0)), 1e-12);
}

}  // namespace ibis
