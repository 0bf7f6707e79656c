// GPS/INS EKF: consistency (NEES) and accuracy on a long closed run of the real platform model and
// sensor suite, lever arm, sigma defaults from the robot file, WGS-84 round trip, YAML parsing.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "ibis/core/error.h"
#include "ibis/io/yaml.h"
#include "ibis/localisation/gps_ins_ekf.h"
#include "ibis/localisation/localisation_metrics.h"
#include "ibis/robot/platform.h"
#include "ibis/sensors/robot_file.h"
#include "ibis/sensors/sensor_suite.h"

namespace ibis::localisation {
namespace {

const std::string kSrc = IBIS_SOURCE_DIR;

world::World emptyWorld() {
  world::World w;
  w.name = "empty";
  w.bounds = {-500.0, 500.0, -500.0, 500.0};
  return w;
}

// chi-square quantile by Wilson-Hilferty (accurate to <0.1 % for k in the hundreds).
double chi2Quantile(double k, double z) {
  const double a = 2.0 / (9.0 * k);
  return k * std::pow(1.0 - a + z * std::sqrt(a), 3.0);
}

struct RunResult {
  double ekf_rmse_m{0.0}, ekf_max_m{0.0}, dr_rmse_m{0.0};
  double frac_nees_below_99{0.0};  // 10 Hz samples with NEES_xy < chi2(2, 0.99)
  double mean_nees{0.0};           // time average of NEES_xy at 10 Hz
  double mean_yaw_nees{0.0};
  double bias_est_radps{0.0};
  double scale_est{0.0};
  double gyro_scale_est{0.0};
  double final_yaw_err_rad{0.0};
  GpsInsLocaliser::Counters counters;
};

// 300 s figure-of-eight at 1 m/s (one full circle of radius ~10 m to the left, one to the right,
// ...), driven through the platform model of the robot file (wheel lag, skid-steer slip, 1 %
// encoder scale error) and sensed by its full sensor suite, all in an empty world.
RunResult figureEight(double duration_s, std::uint64_t seed, int update_every = 1) {
  const sensors::RobotDescription robot = sensors::loadRobot(kSrc + "/experiments/robots/ibis.yaml");
  const world::World w = emptyWorld();
  const Pose2 X0{2.0, -1.0, deg2rad(30.0)};
  robot::SkidSteerPlatform platform(robot.platform, X0);
  sensors::SensorSuite suite(robot.sensors, w, Rng(seed));
  SensorFrame frame = suite.makeFrame();
  GpsInsLocaliser loc(LocalisationParams{}, robot.sensors, w.origin, X0);

  const double dt = 0.01;
  const double v = 1.0, dv = 0.05;
  const double omega = 2.0 * dv / (robot.platform.slip_track_factor * robot.platform.body.track_m);
  const double lap_s = 2.0 * kPi / omega;

  // Dead reckoning as a plain INS would do it: encoder travel, raw gyro heading (bias uncorrected).
  Pose2 dr = X0;
  Pose2 last_odo;
  bool have_odo = false;
  double last_imu_t = 0.0;
  bool have_imu = false;
  double se_dr = 0.0;
  long n_dr = 0;

  LocalisationMetrics metrics;
  long n10 = 0, below = 0;
  double nees_sum = 0.0, yaw_nees_sum = 0.0;
  suite.sample(platform.state(), 0.0, frame);
  loc.update(frame, 0.0);
  const long steps = std::lround(duration_s / dt);
  for (long k = 1; k <= steps; ++k) {
    const double t = k * dt;
    const double sign = (static_cast<long>(t / lap_s) % 2 == 0) ? 1.0 : -1.0;
    platform.step({v - sign * dv, v + sign * dv}, dt);
    suite.sample(platform.state(), t, frame);
    if (k % update_every == 0) loc.update(frame, t);

    if (frame.imu.fresh) {
      if (have_imu) dr.yaw_rad = wrapAngle(dr.yaw_rad + frame.imu.gyro_z_radps * (frame.imu.t_s - last_imu_t));
      have_imu = true;
      last_imu_t = frame.imu.t_s;
    }
    if (frame.odometry.fresh) {
      if (have_odo) {
        const double d = (frame.odometry.X_OB.position() - last_odo.position()).norm();
        dr.x_m += d * std::cos(dr.yaw_rad);
        dr.y_m += d * std::sin(dr.yaw_rad);
      }
      have_odo = true;
      last_odo = frame.odometry.X_OB;
    }

    if (k % 10 == 0) {  // the 10 Hz control rate
      const Pose2& truth = platform.state().X_WB;
      const Pose2 est = loc.estimate();
      se_dr += std::pow(dr.x_m - truth.x_m, 2) + std::pow(dr.y_m - truth.y_m, 2);
      ++n_dr;
      metrics.add(t, est, truth, false);
      if (t < 5.0) continue;  // let the calibration states settle before judging consistency
      const Eigen::Vector2d e(est.x_m - truth.x_m, est.y_m - truth.y_m);
      const Eigen::Matrix3d P = loc.covariance();
      const double nees = e.dot(P.topLeftCorner<2, 2>().ldlt().solve(e));
      const double eyaw = wrapAngle(est.yaw_rad - truth.yaw_rad);
      ++n10;
      nees_sum += nees;
      yaw_nees_sum += eyaw * eyaw / P(2, 2);
      if (nees < 9.2103) ++below;  // chi2(2 dof, 0.99)
    }
  }
  RunResult r;
  const LocalisationSummary s = metrics.summary();
  r.ekf_rmse_m = s.loc_rmse_m;
  r.ekf_max_m = s.loc_max_error_m;
  r.dr_rmse_m = std::sqrt(se_dr / static_cast<double>(n_dr));
  r.frac_nees_below_99 = static_cast<double>(below) / static_cast<double>(n10);
  r.mean_nees = nees_sum / static_cast<double>(n10);
  r.mean_yaw_nees = yaw_nees_sum / static_cast<double>(n10);
  r.bias_est_radps = loc.gyroBias_radps();
  r.scale_est = loc.odometryScale();
  r.gyro_scale_est = loc.gyroScale();
  r.final_yaw_err_rad = wrapAngle(loc.estimate().yaw_rad - platform.state().X_WB.yaw_rad);
  r.counters = loc.counters();
  return r;
}

// The filter's own prediction-only and observation-only stages against MRPT's whole
// runOneKalmanIteration(): the same estimate and covariance bit for bit at every step, over a
// drive with turns, gated GPS outliers and compass updates.
TEST(GpsInsEkf, OwnStagesMatchMrptsWholeIterationBitForBit) {
  const sensors::RobotDescription robot = sensors::loadRobot(kSrc + "/experiments/robots/ibis.yaml");
  const world::World w = emptyWorld();
  const Pose2 X0{2.0, -1.0, deg2rad(30.0)};
  robot::SkidSteerPlatform platform(robot.platform, X0);
  sensors::SensorSuite suite(robot.sensors, w, Rng(4));
  SensorFrame frame = suite.makeFrame();
  LocalisationParams p;
  p.gps_gate_chi2 = 13.8;
  p.use_lever_arm = true;
  GpsInsLocaliser own(p, robot.sensors, w.origin, X0), whole(p, robot.sensors, w.origin, X0);
  whole.useWholeMrptIterations(true);
  suite.sample(platform.state(), 0.0, frame);
  own.update(frame, 0.0);
  whole.update(frame, 0.0);
  for (long k = 1; k <= 6000; ++k) {  // 60 s
    const double t = 0.01 * static_cast<double>(k);
    const double turn = 0.3 * std::sin(0.2 * t);
    platform.step({1.0 - turn, 1.0 + turn}, 0.01);
    suite.sample(platform.state(), t, frame);
    if (frame.gps.fresh && k % 700 < 50) frame.gps.latitude_deg += 2e-4;  // ~22 m north: gated out
    own.update(frame, t);
    whole.update(frame, t);
    const Pose2 a = own.estimate(), b = whole.estimate();
    ASSERT_EQ(a.x_m, b.x_m) << "t = " << t;
    ASSERT_EQ(a.y_m, b.y_m) << "t = " << t;
    ASSERT_EQ(a.yaw_rad, b.yaw_rad) << "t = " << t;
    ASSERT_EQ(own.covariance(), whole.covariance()) << "t = " << t;
    ASSERT_EQ(own.gyroBias_radps(), whole.gyroBias_radps());
    ASSERT_EQ(own.odometryScale(), whole.odometryScale());
    ASSERT_EQ(own.gyroScale(), whole.gyroScale());
  }
  EXPECT_GT(own.counters().gps_updates, 250);
  EXPECT_GT(own.counters().gps_rejected, 10);
  EXPECT_GT(own.counters().compass_updates, 550);
  EXPECT_EQ(own.counters().gps_rejected, whole.counters().gps_rejected);
  EXPECT_LT((own.estimate().position() - platform.state().X_WB.position()).norm(), 1.0);  // and it tracks
}

TEST(GpsInsEkf, ConsistentAndFarBetterThanDeadReckoningOnA300sFigureEight) {
  const sensors::RobotDescription robot = sensors::loadRobot(kSrc + "/experiments/robots/ibis.yaml");
  constexpr int kRuns = 8;  // Monte Carlo: independent sensor noise per seed
  double nees_sum = 0.0;
  for (int seed = 1; seed <= kRuns; ++seed) {
    const RunResult r = figureEight(300.0, static_cast<std::uint64_t>(seed));
    std::cout << "[ekf seed " << seed << "] rmse=" << r.ekf_rmse_m << " m max=" << r.ekf_max_m
              << " m | dead reckoning rmse=" << r.dr_rmse_m << " m | NEES_xy mean=" << r.mean_nees
              << " <chi2_99: " << 100.0 * r.frac_nees_below_99 << " % | NEES_yaw mean=" << r.mean_yaw_nees
              << " | bias=" << rad2deg(r.bias_est_radps) << " deg/s odo scale=" << r.scale_est
              << " gyro scale=" << r.gyro_scale_est << " final yaw err=" << rad2deg(r.final_yaw_err_rad)
              << " deg\n";
    nees_sum += r.mean_nees;

    // Every sensor was used at its own rate: 300 s x 5 Hz GPS, 10 Hz compass, 50 Hz odometry.
    EXPECT_EQ(r.counters.gps_updates, 1501);
    EXPECT_EQ(r.counters.compass_updates, 3001);
    EXPECT_EQ(r.counters.predictions, 15000);
    // Per sample, 99 % of the NEES should lie below chi2(2, 0.99); allow 90 % (time-correlated).
    EXPECT_GE(r.frac_nees_below_99, 0.90) << seed;
    // Accuracy: a raw fix is 0.3 * sqrt(2) = 0.42 m RMS; fused with odometry, far better. Dead
    // reckoning (gyro bias 0.05 deg/s, 1 % scale) drifts by metres over 300 s.
    EXPECT_LT(r.ekf_rmse_m, 0.15) << seed;
    EXPECT_LT(r.ekf_rmse_m, r.dr_rmse_m / 5.0) << seed;
    EXPECT_GT(r.dr_rmse_m, 1.0) << seed;  // the comparison means something
    // Calibration states against the robot file: gyro bias 0.05 deg/s; encoders over-read by
    // 1 %, so true travel = encoder / 1.01 = encoder * (1 - 0.0099); the gyro has no scale error.
    EXPECT_NEAR(r.bias_est_radps, robot.sensors.imu.gyro_bias_radps, deg2rad(0.01)) << seed;
    EXPECT_NEAR(r.scale_est, 1.0 / (1.0 + robot.platform.encoder_scale_error) - 1.0, 0.002) << seed;
    EXPECT_NEAR(r.gyro_scale_est, 0.0, 0.005) << seed;
    EXPECT_LT(std::abs(r.final_yaw_err_rad), deg2rad(1.0)) << seed;
  }
  // Ensemble consistency: the time-averaged NEES of one run has mean 2 and a variance <= 4 (that
  // of a single chi2(2) sample), so the sum over M independent runs lies within the two-sided
  // 95 % interval of chi2(2M) (conservatively).
  const double mean = nees_sum / kRuns;
  std::cout << "[ekf] ensemble mean NEES_xy=" << mean << " (M=" << kRuns << ", 95 % interval ["
            << chi2Quantile(2.0 * kRuns, -1.95996) / kRuns << ", " << chi2Quantile(2.0 * kRuns, 1.95996) / kRuns
            << "])\n";
  EXPECT_GT(mean, chi2Quantile(2.0 * kRuns, -1.95996) / kRuns);
  EXPECT_LT(mean, chi2Quantile(2.0 * kRuns, 1.95996) / kRuns);
}

// Fed only at the 10 Hz control rate (the gyro rate held over 0.1 s, 4 of 5 odometry samples
// skipped): still every fix and compass sample used, and still far better than a raw fix.
TEST(GpsInsEkf, WorksWhenFedAtTheControlRateOnly) {
  const RunResult r = figureEight(300.0, 11, 10);
  std::cout << "[ekf 10 Hz feed] rmse=" << r.ekf_rmse_m << " m, NEES_xy mean=" << r.mean_nees << "\n";
  EXPECT_EQ(r.counters.gps_updates, 1501);
  EXPECT_EQ(r.counters.compass_updates, 3001);
  EXPECT_EQ(r.counters.predictions, 3000);
  EXPECT_LT(r.ekf_rmse_m, 0.2);
  EXPECT_NEAR(r.bias_est_radps, deg2rad(0.05), deg2rad(0.02));
}

// A noise-free GPS and compass on a robot standing still at yaw 90 deg: the filter, started 1 m
// off, converges on the body origin; without the lever arm it converges on the antenna instead,
// 0.30 m behind the body origin (antenna x = -0.30 in B, i.e. 0.30 m south at yaw 90 deg).
Pose2 settleStanding(bool use_lever_arm) {
  sensors::RobotDescription robot = sensors::loadRobot(kSrc + "/experiments/robots/ibis.yaml");
  robot.sensors.gps.noise_std_m = 0.0;
  robot.sensors.gps.noise_vertical_std_m = 0.0;
  robot.sensors.compass.noise_std_rad = 0.0;
  const world::World w = emptyWorld();
  const Pose2 X{5.0, 3.0, deg2rad(90.0)};
  robot::SkidSteerPlatform platform(robot.platform, X);
  sensors::SensorSuite suite(robot.sensors, w, Rng(3));
  SensorFrame frame = suite.makeFrame();
  LocalisationParams p;
  p.use_lever_arm = use_lever_arm;
  p.initial_position_std_m = 2.0;
  p.initial_yaw_std_rad = deg2rad(10.0);
  GpsInsLocaliser loc(p, robot.sensors, w.origin, Pose2{6.0, 3.5, deg2rad(95.0)});
  for (int k = 0; k <= 2000; ++k) {
    const double t = k * 0.01;
    if (k > 0) platform.step({0.0, 0.0}, 0.01);
    suite.sample(platform.state(), t, frame);
    loc.update(frame, t);
  }
  return loc.estimate();
}

TEST(GpsInsEkf, ModelsTheAntennaLeverArm) {
  const Pose2 with = settleStanding(true);
  EXPECT_NEAR(with.x_m, 5.0, 0.02);
  EXPECT_NEAR(with.y_m, 3.0, 0.02);
  EXPECT_NEAR(with.yaw_rad, deg2rad(90.0), deg2rad(0.5));
  const Pose2 without = settleStanding(false);
  EXPECT_NEAR(without.x_m, 5.0, 0.02);
  EXPECT_NEAR(without.y_m, 2.7, 0.02);
}

// One GPS fix on a vague prior: the posterior variance is about the measurement variance, so it
// shows which sigma the filter used (prior 100^2, R = s^2: posterior = 1/(1/100^2 + 1/s^2) ~ s^2).
double posteriorVarianceAfterOneFix(const LocalisationParams& p, const SensorSuiteSpec& spec) {
  const GeodeticOrigin origin;
  LocalisationParams q = p;
  q.initial_position_std_m = 100.0;
  q.use_lever_arm = false;
  GpsInsLocaliser loc(q, spec, origin, Pose2{});
  SensorFrame f;
  f.gps.fresh = true;
  f.gps.t_s = 0.0;
  f.gps.fix_quality = 1;
  sensors::enuToGeodetic(origin, Vec3(4.0, -2.0, 0.0), f.gps.latitude_deg, f.gps.longitude_deg, f.gps.altitude_m);
  loc.update(f, 0.0);
  EXPECT_NEAR(loc.estimate().x_m, 4.0, 0.01);
  EXPECT_NEAR(loc.estimate().y_m, -2.0, 0.01);
  EXPECT_EQ(loc.counters().gps_updates, 1);
  return loc.covariance()(0, 0);
}

TEST(GpsInsEkf, GpsSigmaDefaultsToTheRobotFile) {
  SensorSuiteSpec spec;
  spec.gps.noise_std_m = 0.7;
  EXPECT_NEAR(posteriorVarianceAfterOneFix(LocalisationParams{}, spec), 0.49, 0.49 * 1e-3);
  LocalisationParams p;
  p.gps_sigma_m = 2.0;
  EXPECT_NEAR(posteriorVarianceAfterOneFix(p, spec), 4.0, 4.0 * 2e-3);
}

// NaN guard: an encoder pose that is not finite (what an absurd input makes of the simulation)
// would turn the whole state into NaN and reach the wheel commands; the run stops instead.
TEST(GpsInsEkf, ANonFiniteStateStopsTheRun) {
  GpsInsLocaliser loc(LocalisationParams{}, SensorSuiteSpec{}, GeodeticOrigin{}, Pose2{});
  SensorFrame f;
  f.odometry.fresh = true;
  f.odometry.t_s = 0.02;
  f.odometry.X_OB = Pose2{0.01, 0.0, 0.0};
  loc.update(f, 0.02);
  f.odometry.t_s = 0.04;
  f.odometry.X_OB = Pose2{std::nan(""), 0.0, 0.0};
  try {
    loc.update(f, 0.04);
    FAIL() << "no error for a NaN state";
  } catch (const RunError& e) {
    EXPECT_NE(std::string(e.what()).find("localisation: the GPS/INS estimate became non-finite at t = 0.04 s"),
              std::string::npos)
        << e.what();
  }
}

TEST(GpsInsEkf, IgnoresInvalidAndStaleReadingsAndGatesOutliers) {
  const GeodeticOrigin origin;
  LocalisationParams p;
  p.gps_gate_chi2 = 13.8;  // 99.9 % for 2 dof
  GpsInsLocaliser loc(p, SensorSuiteSpec{}, origin, Pose2{});
  SensorFrame f;
  f.gps.fresh = true;
  f.gps.t_s = 0.0;
  f.gps.fix_quality = 0;  // invalid: not used
  sensors::enuToGeodetic(origin, Vec3(50.0, 0.0, 0.0), f.gps.latitude_deg, f.gps.longitude_deg, f.gps.altitude_m);
  loc.update(f, 0.0);
  EXPECT_EQ(loc.counters().gps_invalid, 1);
  EXPECT_EQ(loc.estimate().x_m, 0.0);
  f.gps.t_s = 0.2;
  f.gps.fix_quality = 1;  // valid but 50 m away with sigma ~0.3 m: gated out
  loc.update(f, 0.2);
  EXPECT_EQ(loc.counters().gps_rejected, 1);
  EXPECT_EQ(loc.estimate().x_m, 0.0);
  f.gps.fresh = false;  // the same reading held in the next frame: used once
  loc.update(f, 0.21);
  EXPECT_EQ(loc.counters().gps_rejected, 1);
  EXPECT_EQ(loc.counters().gps_updates, 0);
  // A newer sample the caller's frame no longer flags as fresh (the caller skipped the frame in
  // which it arrived) is still new information: used.
  f.gps.t_s = 0.4;
  sensors::enuToGeodetic(origin, Vec3(0.1, 0.0, 0.0), f.gps.latitude_deg, f.gps.longitude_deg, f.gps.altitude_m);
  loc.update(f, 0.5);
  EXPECT_EQ(loc.counters().gps_updates, 1);
  EXPECT_GT(loc.estimate().x_m, 0.0);
}

TEST(GpsInsEkf, OnePredictionMatchesTheModelWorkedByHand) {
  // One odometry step of d = 0.05 m with the gyro integrating theta over tau = 0.02 s: the state
  // moves along the chord at the mid heading and P = F P0 F' + Q, with F and Q written out here
  // from the model documented in gps_ins_ekf.h (no GPS or compass: a prediction only).
  LocalisationParams p;
  SensorSuiteSpec spec;
  spec.imu.gyro_noise_std_radps = 0.002;  // the filter takes the robot file's gyro noise
  spec.imu.rate_hz = 100.0;
  const Pose2 X0{2.0, -1.0, 0.4};
  GpsInsLocaliser loc(p, spec, GeodeticOrigin{}, X0);
  SensorFrame f;
  f.odometry.t_s = 0.0;
  f.imu.t_s = 0.0;
  f.imu.gyro_z_radps = 0.3;
  loc.update(f, 0.0);
  const double d = 0.05, tau = 0.02, w = 0.3;
  f.imu.t_s = 0.01;
  loc.update(f, 0.01);
  f.imu.t_s = 0.02;
  f.odometry.t_s = 0.02;
  f.odometry.X_OB = {d, 0.0, 0.0};
  loc.update(f, 0.02);
  ASSERT_EQ(loc.counters().predictions, 1);

  const double theta = w * tau, mid = X0.yaw_rad + 0.5 * theta, c = std::cos(mid), s = std::sin(mid);
  EXPECT_NEAR(loc.estimate().x_m, X0.x_m + d * c, 1e-12);
  EXPECT_NEAR(loc.estimate().y_m, X0.y_m + d * s, 1e-12);
  EXPECT_NEAR(loc.estimate().yaw_rad, X0.yaw_rad + theta, 1e-12);
  Eigen::Matrix<double, 6, 6> P0 = Eigen::Matrix<double, 6, 6>::Zero(), F = Eigen::Matrix<double, 6, 6>::Identity();
  P0.diagonal() << std::pow(p.initial_position_std_m, 2), std::pow(p.initial_position_std_m, 2),
      std::pow(p.initial_yaw_std_rad, 2), std::pow(p.initial_gyro_bias_std_radps, 2),
      std::pow(p.initial_odometry_scale_std, 2), std::pow(p.initial_gyro_scale_std, 2);
  // d/d[yaw, bias, odometry scale, gyro scale] of x, y (through mid and d) and yaw.
  F(0, 2) = -d * s, F(1, 2) = d * c;
  F(0, 3) = 0.5 * d * s * tau, F(1, 3) = -0.5 * d * c * tau, F(2, 3) = -tau;
  F(0, 4) = d * c, F(1, 4) = d * s;
  F(0, 5) = -0.5 * d * s * theta, F(1, 5) = 0.5 * d * c * theta, F(2, 5) = theta;
  Eigen::Matrix<double, 6, 6> Q = Eigen::Matrix<double, 6, 6>::Zero();
  const double va = std::pow(p.odometry_along_std_m_per_sqrt_m, 2) * d, vc = std::pow(p.odometry_cross_std_m_per_sqrt_m, 2) * d;
  Q(0, 0) = c * c * va + s * s * vc + 1e-12;
  Q(1, 1) = s * s * va + c * c * vc + 1e-12;
  Q(0, 1) = Q(1, 0) = c * s * (va - vc);
  Q(2, 2) = 0.002 * 0.002 / 100.0 * tau + std::pow(p.yaw_process_std_rad_per_sqrt_rad, 2) * theta + 1e-12;
  const Eigen::Matrix<double, 6, 6> P = F * P0 * F.transpose() + Q;
  const Eigen::Matrix3d got = loc.covariance();
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(got(i, j), P(i, j), 1e-12 * P.diagonal().maxCoeff()) << i << "," << j;
  EXPECT_GT(got(2, 2), P0(2, 2));  // the heading uncertainty grew
}

TEST(GpsInsEkf, IdealModeReturnsGroundTruth) {
  LocalisationParams p;
  p.mode = LocalisationMode::Ideal;
  GpsInsLocaliser loc(p, SensorSuiteSpec{}, GeodeticOrigin{}, Pose2{});
  robot::PlatformState truth;
  truth.X_WB = {3.0, 4.0, 0.5};
  truth.v_mps = 1.25;
  loc.updateIdeal(truth);
  EXPECT_EQ(loc.estimate().x_m, 3.0);
  EXPECT_EQ(loc.estimate().y_m, 4.0);
  EXPECT_EQ(loc.estimate().yaw_rad, 0.5);
  EXPECT_EQ(loc.speed_mps(), 1.25);
  EXPECT_TRUE(loc.covariance().isZero());
}

TEST(Wgs84, EnuToGgaToEnuRoundTripWithinMillimetres) {
  const GeodeticOrigin origin;  // Warsaw
  for (const Vec3& p : {Vec3(0, 0, 0), Vec3(10, 20, 0.5), Vec3(-350, 120, 1.1), Vec3(2000, -1500, 3.0)}) {
    double lat = 0, lon = 0, h = 0;
    sensors::enuToGeodetic(origin, p, lat, lon, h);
    const Vec3 q = sensors::geodeticToEnu(origin, lat, lon, h);
    EXPECT_LT((q - p).norm(), 1e-3) << p.transpose();
  }
  // 1 m north is 1/111.25 km of latitude at 52 deg (meridian arc ~111.25 km per degree there).
  double lat = 0, lon = 0, h = 0;
  sensors::enuToGeodetic(origin, Vec3(0, 1000, 0), lat, lon, h);
  EXPECT_NEAR((lat - origin.latitude_deg) * 111.25e3, 1000.0, 1.0);
}

TEST(LocalisationParams, ParsesEveryKeyAndRejectsUnknownOnes) {
  const io::Node n = io::Node::loadString(
      "mode: ideal\ngps_sigma_m: 0.5\ncompass_sigma_deg: 2\ngyro_noise_std_degps: 0.2\n"
      "odometry_along_std_m_per_sqrt_m: 0.03\ngps_gate_chi2: 13.8\nuse_lever_arm: false\ninitial_yaw_std_deg: 5\n"
      "integrity: {fix_timeout_s: 2.5, jump_threshold_m: 8, resume_semiautonomy_on_recovery: true}\n",
      "loc.yaml");
  const LocalisationParams p = parseLocalisationParams(n);
  EXPECT_EQ(p.mode, LocalisationMode::Ideal);
  EXPECT_DOUBLE_EQ(*p.gps_sigma_m, 0.5);
  EXPECT_DOUBLE_EQ(*p.compass_sigma_deg, 2.0);
  EXPECT_DOUBLE_EQ(*p.gyro_noise_std_degps, 0.2);
  EXPECT_DOUBLE_EQ(p.odometry_along_std_m_per_sqrt_m, 0.03);
  EXPECT_DOUBLE_EQ(p.gps_gate_chi2, 13.8);
  EXPECT_FALSE(p.use_lever_arm);
  EXPECT_NEAR(p.initial_yaw_std_rad, deg2rad(5.0), 1e-12);
  EXPECT_DOUBLE_EQ(p.integrity.fix_timeout_s, 2.5);
  EXPECT_DOUBLE_EQ(p.integrity.jump_threshold_m, 8.0);
  EXPECT_DOUBLE_EQ(p.integrity.goal_jump_threshold_m, 10.0);
  EXPECT_TRUE(p.integrity.resume_semiautonomy_on_recovery);

  const LocalisationParams d = parseLocalisationParams(io::Node::loadString("{}", "d.yaml"));
  EXPECT_EQ(d.mode, LocalisationMode::Ekf);
  EXPECT_FALSE(d.gps_sigma_m.has_value());
  EXPECT_FALSE(d.integrity.resume_semiautonomy_on_recovery);

  auto expectError = [](const std::string& text, const std::string& fragment) {
    try {
      (void)parseLocalisationParams(io::Node::loadString(text, "bad.yaml"));
      ADD_FAILURE() << "no error for " << text;
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
  };
  expectError("mode: ekf\ngps_sigma: 1\n", "bad.yaml:2");
  expectError("mode: kalman\n", "mode");
  expectError("gps_sigma_m: -1\n", "gps_sigma_m");
  expectError("integrity: {jump_m: 3}\n", "jump_m");
  expectError("integrity: {fix_timeout_s: 0}\n", "fix_timeout_s");
}

}  // namespace
}  // namespace ibis::localisation
