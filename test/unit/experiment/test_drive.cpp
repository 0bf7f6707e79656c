// runDrive with the scripted teleoperation drive of scripts/run.sh (experiments/paper/teleop_drive.csv
// through maps/paper.yaml): no collision, distance as the commands imply, sensor statistics as the
// robot file specifies, deterministic per seed.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "ibis/teleop/teleop_script.h"
#include "ibis/experiment/drive.h"
#include "ibis/sensors/robot_file.h"
#include "ibis/world/world.h"

namespace {

using namespace ibis;

const std::string kSrc = IBIS_SOURCE_DIR;
const std::string kTeleop = kSrc + "/experiments/paper/teleop_drive.csv";
constexpr double kDt = 0.01;

struct Drive {
  world::World world = world::loadWorld(kSrc + "/maps/paper.yaml");
  sensors::RobotDescription robot = sensors::loadRobot(kSrc + "/experiments/robots/ibis.yaml");
  teleop::TeleopScript script = teleop::TeleopScript::loadFile(kTeleop);
  double duration_s = script.lastTime_s() + 1.0;  // as `ibis drive` does by default

  [[nodiscard]] experiment::DriveSummary run(std::uint64_t seed) const {
    return experiment::runDrive(
        world, robot,
        [this](double t) {
          const WheelSpeeds u = script.commandAt(t);
          return WheelSpeeds{u.left_mps, u.right_mps};
        },
        duration_s, kDt, seed);
  }
};

const Drive& drive() {
  static const Drive d;
  return d;
}
const experiment::DriveSummary& seed1() {
  static const experiment::DriveSummary s = drive().run(1);
  return s;
}

const experiment::SensorSummary* find(const experiment::DriveSummary& s, const std::string& name) {
  for (const auto& x : s.sensors)
    if (x.name == name) return &x;
  ADD_FAILURE() << "no sensor " << name << " in the summary";
  return nullptr;
}

double stat(const experiment::SensorSummary& s, const std::string& key) {
  for (const auto& kv : s.stats)
    if (kv.first == key) return kv.second;
  ADD_FAILURE() << s.name << " has no statistic " << key;
  return std::nan("");
}

// Rows of the CSV, read here without TeleopScript.
struct Row {
  double t_s, left_mps, right_mps;
};
std::vector<Row> readCsv(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "t_s,left_mps,right_mps");
  std::vector<Row> rows;
  while (std::getline(in, line)) {
    Row r{};
    EXPECT_EQ(std::sscanf(line.c_str(), "%lf,%lf,%lf", &r.t_s, &r.left_mps, &r.right_mps), 3) << line;
    rows.push_back(r);
  }
  return rows;
}

TEST(TeleopDrive, ScriptIsAWellFormedOperatorFile) {
  const std::vector<Row> rows = readCsv(kTeleop);
  ASSERT_GE(rows.size(), 10u);
  EXPECT_EQ(drive().script.size(), rows.size());
  EXPECT_EQ(rows.front().t_s, 0.0);
  for (std::size_t i = 1; i < rows.size(); ++i) EXPECT_GT(rows[i].t_s, rows[i - 1].t_s) << "row " << i + 2;
  // Ends with a stop; 30-45 s of driving.
  EXPECT_EQ(rows.back().left_mps, 0.0);
  EXPECT_EQ(rows.back().right_mps, 0.0);
  EXPECT_GE(rows.back().t_s, 30.0);
  EXPECT_LE(rows.back().t_s, 45.0);
}

TEST(TeleopDrive, WeavesThroughThePaperWorldWithoutContact) {
  const experiment::DriveSummary& s = seed1();
  EXPECT_EQ(s.world_name, "paper");
  EXPECT_EQ(s.collisions, 0);
  EXPECT_GE(s.min_clearance_m, 0.3);
  // Ends near the goal (25.5, 0), at rest after the final stop command.
  EXPECT_LT(std::hypot(s.final_pose.x_m - 25.5, s.final_pose.y_m - 0.0), 0.5);
  EXPECT_NEAR(s.duration_s, drive().duration_s, 1e-6);
}

TEST(TeleopDrive, DistanceMatchesTheIntegratedCommands) {
  // Hand integration of the piecewise-constant commands: forward speed (u_L + u_R)/2 held from each
  // row to the next (the last to the end of the drive). The platform's lag and acceleration limit
  // only delay the speed changes, so the driven path is shorter by well under 2 %.
  const std::vector<Row> rows = readCsv(kTeleop);
  const double T = drive().duration_s;
  double expected_m = 0.0;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const double t_end = i + 1 < rows.size() ? rows[i + 1].t_s : T;
    expected_m += 0.5 * std::abs(rows[i].left_mps + rows[i].right_mps) * (t_end - rows[i].t_s);
  }
  ASSERT_GT(expected_m, 25.0);
  EXPECT_NEAR(seed1().distance_m, expected_m, 0.02 * expected_m);
  EXPECT_LE(seed1().distance_m, expected_m);  // the lag never adds distance on a forward-only script
}

TEST(TeleopDrive, GpsErrorMatchesTheSpecNoise) {
  const experiment::SensorSummary* gps = find(seed1(), drive().robot.sensors.gps.name);
  ASSERT_NE(gps, nullptr);
  // Independent N(0, sigma^2) per horizontal axis: the horizontal error has RMS sigma*sqrt(2).
  // With ~170 fixes the RMS estimate has a relative spread of ~4 %: allow 15 %.
  const double sigma = drive().robot.sensors.gps.noise_std_m;  // 0.3 m
  const double expected = sigma * std::sqrt(2.0);
  EXPECT_NEAR(stat(*gps, "horizontal_error_rms_m"), expected, 0.15 * expected);
}

TEST(TeleopDrive, EverySensorSamplesDurationTimesRatePlusOne) {
  const experiment::DriveSummary& s = seed1();
  const SensorSuiteSpec& spec = drive().robot.sensors;
  const double T = s.duration_s;
  auto expected = [T](double rate_hz) { return static_cast<long>(std::floor(T * rate_hz + 1e-6)) + 1; };
  auto check = [&](const std::string& name, double rate_hz) {
    const experiment::SensorSummary* x = find(s, name);
    if (x) {
      EXPECT_EQ(x->samples, expected(rate_hz)) << name << " at " << rate_hz << " Hz over " << T << " s";
    }
  };
  check(spec.scanner.name, spec.scanner.rate_hz);
  for (const auto& r : spec.rangefinders) check(r.name, r.rate_hz);
  for (const auto& r : spec.radars) check(r.name, r.rate_hz);
  check(spec.gps.name, spec.gps.rate_hz);
  check(spec.compass.name, spec.compass.rate_hz);
  check(spec.inclinometer.name, spec.inclinometer.rate_hz);
  check(spec.imu.name, spec.imu.rate_hz);
  check(spec.odometry.name, spec.odometry.rate_hz);
  // Bumpers are read every step: T / dt + 1.
  for (const auto& b : spec.bumpers) {
    const experiment::SensorSummary* x = find(s, b.name);
    if (x) {
      EXPECT_EQ(x->samples, std::lround(T / kDt) + 1) << b.name;
    }
  }
  // Scanner, rangefinders, radars, bumpers, then GPS, compass, inclinometer, IMU, odometry.
  EXPECT_EQ(s.sensors.size(), 1 + spec.rangefinders.size() + spec.radars.size() + spec.bumpers.size() + 5);
}

TEST(TeleopDrive, SameSeedSameSummaryOtherSeedDiffers) {
  const std::string a = experiment::formatDriveSummary(seed1());
  const std::string again = experiment::formatDriveSummary(drive().run(1));
  const experiment::DriveSummary s2 = drive().run(2);
  const std::string other = experiment::formatDriveSummary(s2);
  EXPECT_EQ(a, again);
  EXPECT_NE(a, other);
  // The seed changes the sensor noise, not the (noise-free) ground-truth drive.
  EXPECT_DOUBLE_EQ(s2.distance_m, seed1().distance_m);
  EXPECT_EQ(s2.collisions, 0);
}

}  // namespace
