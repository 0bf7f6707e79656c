// Robot file: the default IBIS file loads with its documented values; every kind of bad input is a
// ConfigError that names file:line: key.path.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "ibis/io/yaml.h"
#include "ibis/sensors/robot_file.h"

using namespace ibis;
using namespace ibis::sensors;

namespace {

const std::string kSrc = IBIS_SOURCE_DIR;

constexpr double kDeg = kPi / 180.0;

// Expects loadRobot(file) to throw a ConfigError whose message starts with "file:line: key:" and
// contains `what`.
void expectBad(const std::string& fixture, int line, const std::string& key, const std::string& what) {
  const std::string path = kSrc + "/test/data/robots/" + fixture;
  try {
    (void)loadRobot(path);
    FAIL() << fixture << ": no error";
  } catch (const ConfigError& e) {
    const std::string msg = e.what();
    const std::string prefix = path + ":" + std::to_string(line) + ": " + key + ": ";
    EXPECT_EQ(msg.rfind(prefix, 0), 0u) << "got: " << msg << "\nwant prefix: " << prefix;
    EXPECT_NE(msg.find(what), std::string::npos) << "got: " << msg;
    EXPECT_EQ(e.where().line, line);
    EXPECT_EQ(e.where().key_path, key);
  }
}

// A small valid robot file, edited by the inline tests below.
const std::string kBase = R"(name: t
platform: {mass_kg: 295, length_m: 1.3, width_m: 0.85, height_m: 0.95, track_m: 0.70, wheel_speed_max_mps: 2.78, wheel_accel_max_mps2: 1.5, wheel_lag_tau_s: 0.15, slip_track_factor: 1.4, encoder_scale_error: 0.01}
sensors:
  scanner: {name: scanner, mount: {x_m: 0.55, y_m: 0, z_m: 0.70, pitch_deg: 4}, beams: 101, fov_deg: 100, range_min_m: 0.05, range_max_m: 80, noise_std_m: 0.01, rate_hz: 20}
  rangefinders:
    - {name: FL, mount: {x_m: 0.62, y_m: 0.30, z_m: 0.50, yaw_deg: 25, pitch_deg: 8}, range_min_m: 0.5, range_max_m: 10, noise_std_m: 0.01, rate_hz: 20}
  radars:
    - {name: radar_front, mount: {x_m: 0.60, y_m: 0.0, z_m: 0.40}, cone_half_angle_deg: 15, range_min_m: 2, range_max_m: 15, rate_hz: 10}
  bumpers:
    - {name: bumper_front, side: front, depth_m: 0.05}
  gps: {rate_hz: 5, noise_std_m: 0.3, noise_vertical_std_m: 0.6, antenna: {x_m: -0.30, y_m: 0.0, z_m: 1.10}, satellites: 9, hdop: 0.9}
  compass: {rate_hz: 10, noise_std_deg: 1.0}
  inclinometer: {rate_hz: 10, noise_std_deg: 0.2}
  imu: {rate_hz: 100, gyro_noise_std_degps: 0.1, gyro_bias_degps: 0.05, accel_noise_std_mps2: 0.05}
  odometry: {rate_hz: 50}
)";

std::string edit(const std::string& old_s, const std::string& new_s) {
  std::string t = kBase;
  const auto pos = t.find(old_s);
  EXPECT_NE(pos, std::string::npos) << old_s;
  EXPECT_EQ(t.find(old_s, pos + 1), std::string::npos) << "ambiguous edit: " << old_s;
  return t.replace(pos, old_s.size(), new_s);
}

// Parses `text`; expects a ConfigError at `line` for `key` mentioning `what`.
void expectBadText(const std::string& text, int line, const std::string& key, const std::string& what) {
  try {
    (void)parseRobot(io::Node::loadString(text, "mem.yaml"));
    FAIL() << "no error for " << key;
  } catch (const ConfigError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.rfind("mem.yaml:" + std::to_string(line) + ": " + key + ": ", 0), 0u) << msg;
    EXPECT_NE(msg.find(what), std::string::npos) << msg;
  }
}

}  // namespace

TEST(RobotFile, DefaultIbisFileLoadsWithDocumentedValues) {
  const RobotDescription d = loadRobot(kSrc + "/experiments/robots/ibis.yaml");
  EXPECT_EQ(d.name, "ibis");
  EXPECT_EQ(d.platform.mass_kg, 295.0);
  EXPECT_EQ(d.platform.body.length_m, 1.3);
  EXPECT_EQ(d.platform.body.width_m, 0.85);
  EXPECT_EQ(d.platform.body.height_m, 0.95);
  EXPECT_EQ(d.platform.body.track_m, 0.70);
  EXPECT_EQ(d.platform.wheel_speed_max_mps, 2.78);
  EXPECT_EQ(d.platform.wheel_accel_max_mps2, 1.5);
  EXPECT_EQ(d.platform.wheel_lag_tau_s, 0.15);
  EXPECT_EQ(d.platform.slip_track_factor, 1.4);
  EXPECT_EQ(d.platform.encoder_scale_error, 0.01);

  const SensorSuiteSpec& s = d.sensors;
  EXPECT_EQ(s.body.length_m, 1.3);
  EXPECT_EQ(s.body.width_m, 0.85);
  EXPECT_EQ(s.body.height_m, 0.95);
  EXPECT_EQ(s.scanner.name, "scanner");
  EXPECT_EQ(s.scanner.beams, 101);
  EXPECT_NEAR(s.scanner.fov_rad, 100 * kDeg, 1e-15);
  EXPECT_NEAR(s.scanner.mount.pitch_rad, 4 * kDeg, 1e-15);
  EXPECT_EQ(s.scanner.mount.x_m, 0.55);
  EXPECT_EQ(s.scanner.mount.z_m, 0.70);
  EXPECT_EQ(s.scanner.range_max_m, 80.0);
  EXPECT_EQ(s.scanner.rate_hz, 20.0);
  // 1 deg beam spacing: beam 0 at -50 deg, beam 50 at 0, beam 100 at +50.
  EXPECT_NEAR(s.scanner.beamAngle(0), -50 * kDeg, 1e-15);
  EXPECT_NEAR(s.scanner.beamAngle(50), 0.0, 1e-15);
  EXPECT_NEAR(s.scanner.beamAngle(100), 50 * kDeg, 1e-15);

  ASSERT_EQ(s.rangefinders.size(), 7u);
  const char* names[] = {"FL", "FC", "FR", "FU", "SL", "SR", "B"};
  for (int i = 0; i < 7; ++i) {
    EXPECT_EQ(s.rangefinders[i].name, names[i]);
    EXPECT_EQ(s.rangefinders[i].range_min_m, 0.5);
    EXPECT_EQ(s.rangefinders[i].range_max_m, 10.0);
  }
  EXPECT_NEAR(s.rangefinders[0].mount.yaw_rad, 25 * kDeg, 1e-15);
  EXPECT_NEAR(s.rangefinders[2].mount.yaw_rad, -25 * kDeg, 1e-15);
  EXPECT_NEAR(s.rangefinders[1].mount.pitch_rad, 6 * kDeg, 1e-15);
  EXPECT_NEAR(s.rangefinders[3].mount.pitch_rad, -20 * kDeg, 1e-15);  // FU looks up
  EXPECT_NEAR(s.rangefinders[6].mount.yaw_rad, kPi, 1e-15);           // B looks back
  // The down-tilted front units meet flat ground within the documented 3-6 m.
  for (int i : {0, 1, 2}) {
    const double d_g = s.rangefinders[i].mount.z_m / std::sin(s.rangefinders[i].mount.pitch_rad);
    EXPECT_GT(d_g, 3.0);
    EXPECT_LT(d_g, 6.0);
  }

  ASSERT_EQ(s.radars.size(), 3u);
  EXPECT_EQ(s.radars[0].name, "radar_front");
  EXPECT_NEAR(s.radars[0].cone_half_angle_rad, 15 * kDeg, 1e-15);
  EXPECT_EQ(s.radars[0].range_min_m, 2.0);
  EXPECT_EQ(s.radars[0].range_max_m, 15.0);
  EXPECT_NEAR(s.radars[1].mount.yaw_rad, 45 * kDeg, 1e-15);

  ASSERT_EQ(s.bumpers.size(), 2u);
  EXPECT_TRUE(s.bumpers[0].front);
  EXPECT_FALSE(s.bumpers[1].front);
  EXPECT_EQ(s.bumpers[1].depth_m, 0.05);

  EXPECT_EQ(s.gps.name, "gps");
  EXPECT_EQ(s.gps.rate_hz, 5.0);
  EXPECT_EQ(s.gps.noise_std_m, 0.3);
  EXPECT_EQ(s.gps.noise_vertical_std_m, 0.6);
  EXPECT_EQ(s.gps.antenna.z_m, 1.10);
  EXPECT_EQ(s.gps.satellites, 9);
  EXPECT_EQ(s.gps.hdop, 0.9);
  EXPECT_NEAR(s.compass.noise_std_rad, 1.0 * kDeg, 1e-15);
  EXPECT_EQ(s.compass.rate_hz, 10.0);
  EXPECT_NEAR(s.inclinometer.noise_std_rad, 0.2 * kDeg, 1e-15);
  EXPECT_EQ(s.imu.rate_hz, 100.0);
  EXPECT_NEAR(s.imu.gyro_noise_std_radps, 0.1 * kDeg, 1e-15);
  EXPECT_NEAR(s.imu.gyro_bias_radps, 0.05 * kDeg, 1e-15);
  EXPECT_EQ(s.imu.accel_noise_std_mps2, 0.05);
  EXPECT_EQ(s.odometry.rate_hz, 50.0);
}

TEST(RobotFile, BadFixturesNameFileLineAndKey) {
  expectBad("bad_unknown_key.yaml", 8, "sensors.rangefinders[1].colour_deg", "unknown key");
  expectBad("bad_duplicate_name.yaml", 8, "sensors.rangefinders[1].name", "duplicate sensor name 'FL'");
  expectBad("bad_negative_range.yaml", 7, "sensors.rangefinders[0].range_min_m", "must be in [0, 1000], got -");
  expectBad("bad_rate_zero.yaml", 14, "sensors.compass.rate_hz", "must be in (0, 1000], got 0");
  expectBad("bad_range_order.yaml", 10, "sensors.radars[0].range_min_m", "must be < range_max_m");
  expectBad("bad_pitch.yaml", 8, "sensors.rangefinders[1].mount.pitch_deg", "must be in (-90, 90)");
  expectBad("bad_string_number.yaml", 3, "platform.track_m", "expected a number, got 'wide'");
}

TEST(RobotFile, InlineValidation) {
  // The base itself is valid.
  EXPECT_NO_THROW((void)parseRobot(io::Node::loadString(kBase, "mem.yaml")));
  expectBadText(edit("beams: 101", "beams: 1"), 4, "sensors.scanner.beams", "must be in [2");
  expectBadText(edit("fov_deg: 100", "fov_deg: 0"), 4, "sensors.scanner.fov_deg", "(0, 360]");
  expectBadText(edit("fov_deg: 100", "fov_deg: 400"), 4, "sensors.scanner.fov_deg", "(0, 360]");
  expectBadText(edit("slip_track_factor: 1.4", "slip_track_factor: 0.9"), 2, "platform.slip_track_factor",
                "must be in [1, 10]");
  expectBadText(edit("wheel_lag_tau_s: 0.15", "wheel_lag_tau_s: -0.1"), 2, "platform.wheel_lag_tau_s", "[0, 60]");
  expectBadText(edit("length_m: 1.3", "length_m: 0"), 2, "platform.length_m", "must be in (0, 20], got 0");
  expectBadText(edit("track_m: 0.70", "track_m: 0.90"), 2, "platform.track_m", "must be <= width_m");
  // Mount envelope: body half-length 0.65 + 0.5 m margin.
  expectBadText(edit("{x_m: 0.62, y_m: 0.30", "{x_m: 1.20, y_m: 0.30"), 6, "sensors.rangefinders[0].mount.x_m",
                "[-1.15, 1.15]");
  expectBadText(edit("z_m: 1.10", "z_m: 1.50"), 11, "sensors.gps.antenna.z_m", "[0, 1.45]");
  expectBadText(edit("rate_hz: 50", "rate_hz: 2000"), 15, "sensors.odometry.rate_hz", "must be in (0, 1000], got 2000");
  expectBadText(edit("side: front", "side: top"), 10, "sensors.bumpers[0].side", "front, rear");
  expectBadText(edit("{name: radar_front", "{name: FL"), 8, "sensors.radars[0].name", "duplicate sensor name");
  expectBadText(edit("{name: bumper_front", "{name: scanner"), 10, "sensors.bumpers[0].name",
                "duplicate sensor name");
  expectBadText(edit("cone_half_angle_deg: 15", "cone_half_angle_deg: 90"), 8, "sensors.radars[0].cone_half_angle_deg",
                "(0, 90)");
  expectBadText(edit("noise_std_deg: 1.0", "noise_std_deg: -1"), 12, "sensors.compass.noise_std_deg", "[0, 180]");
  expectBadText(edit("satellites: 9", "satellites: 2"), 11, "sensors.gps.satellites", "[4, 64]");
  // Required keys and sections.
  expectBadText(edit(", hdop: 0.9", ""), 11, "sensors.gps.hdop", "required key is missing");
  expectBadText(edit("  odometry: {rate_hz: 50}\n", ""), 4, "sensors.odometry", "required key is missing");
  expectBadText(edit("rangefinders:\n    - {name: FL, mount: {x_m: 0.62, y_m: 0.30, z_m: 0.50, yaw_deg: 25, "
                     "pitch_deg: 8}, range_min_m: 0.5, range_max_m: 10, noise_std_m: 0.01, rate_hz: 20}",
                     "rangefinders: []"),
                5, "sensors.rangefinders", "at least one rangefinder");
  expectBadText(edit("name: t\n", "name: t\ncolor: red\n"), 2, "color", "unknown key");
}

TEST(RobotFile, MissingFileIsAConfigError) {
  EXPECT_THROW((void)loadRobot(kSrc + "/test/data/robots/does_not_exist.yaml"), ConfigError);
}
