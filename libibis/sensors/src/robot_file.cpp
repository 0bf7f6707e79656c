#include "ibis/sensors/robot_file.h"
#include "ibis/core/format.h"

#include <cmath>
#include <map>
#include <sstream>
#include <tuple>

#include "ibis/io/yaml.h"

namespace ibis::sensors {
namespace {

using io::Node;
constexpr double kInf = Node::kInf;
constexpr double kMaxRateHz = 1000.0;
constexpr double kEnvelopeMarginM = 0.5;

// Required number in the open interval (lo, hi) (the Node helpers are closed intervals).
double requireOpen(const Node& n, const std::string& key, double lo, double hi) {
  const Node c = n.at(key);
  const double v = c.asDouble();
  if (!(v > lo && v < hi)) c.fail("must be in (" + format::general(lo) + ", " + format::general(hi) + "), got " + format::general(v));
  return v;
}

double requirePositive(const Node& n, const std::string& key, double hi = kInf) {
  const Node c = n.at(key);
  const double v = c.asDouble();
  if (!(v > 0.0)) c.fail("must be > 0, got " + format::general(v));
  if (v > hi) c.fail("must be <= " + format::general(hi) + ", got " + format::general(v));
  return v;
}

double requireRate(const Node& n) { return requirePositive(n, "rate_hz", kMaxRateHz); }

double requireNoise(const Node& n, const std::string& key) { return n.requireDouble(key, 0.0); }

double requireDeg(const Node& n, const std::string& key, double lo_deg, double hi_deg) {
  return deg2rad(n.requireDouble(key, lo_deg, hi_deg));
}

std::string requireName(const Node& n) {
  const Node c = n.at("name");
  const std::string s = c.asString();
  if (s.empty()) c.fail("must not be empty");
  for (char ch : s)
    if (ch == ' ' || ch == '\t' || ch == '/') c.fail("must not contain spaces or '/', got '" + s + "'");
  return s;
}

// Sensor names are unique across the whole suite (they name the random streams and the logs).
class NameRegistry {
 public:
  void add(const Node& owner, const std::string& name) {
    const auto it = seen_.find(name);
    const Node where = owner.has("name") ? owner.at("name") : owner;
    if (it != seen_.end())
      where.fail("duplicate sensor name '" + name + "' (first used at " + it->second + ")");
    seen_.emplace(name, where.where().str());
  }

 private:
  std::map<std::string, std::string> seen_;
};

MountPose parseMount(const Node& m, const BodySpec& body) {
  m.allowKeys({"x_m", "y_m", "z_m", "yaw_deg", "pitch_deg", "roll_deg"});
  MountPose p;
  const double hx = 0.5 * body.length_m + kEnvelopeMarginM;
  const double hy = 0.5 * body.width_m + kEnvelopeMarginM;
  p.x_m = m.requireDouble("x_m", -hx, hx);
  p.y_m = m.requireDouble("y_m", -hy, hy);
  p.z_m = m.requireDouble("z_m", 0.0, body.height_m + kEnvelopeMarginM);
  p.yaw_rad = m.getAngleDeg("yaw_deg", 0.0, -360.0, 360.0);
  if (m.has("pitch_deg")) p.pitch_rad = deg2rad(requireOpen(m, "pitch_deg", -90.0, 90.0));
  p.roll_rad = m.getAngleDeg("roll_deg", 0.0, -180.0, 180.0);
  return p;
}

// range_min_m >= 0 and < range_max_m; returns {min, max}.
std::pair<double, double> parseRanges(const Node& n, double max_hi_m) {
  const double hi = requirePositive(n, "range_max_m", max_hi_m);
  const double lo = n.requireDouble("range_min_m", 0.0);
  if (!(lo < hi)) n.at("range_min_m").fail("must be < range_max_m (" + format::general(hi) + "), got " + format::general(lo));
  return {lo, hi};
}

robot::PlatformParams parsePlatform(const Node& n) {
  n.allowKeys({"mass_kg", "length_m", "width_m", "height_m", "track_m", "wheel_speed_max_mps",
               "wheel_accel_max_mps2", "wheel_lag_tau_s", "slip_track_factor", "encoder_scale_error"});
  robot::PlatformParams p;
  p.mass_kg = requirePositive(n, "mass_kg");
  p.body.length_m = requirePositive(n, "length_m", 20.0);
  p.body.width_m = requirePositive(n, "width_m", 20.0);
  p.body.height_m = requirePositive(n, "height_m", 20.0);
  p.body.track_m = requirePositive(n, "track_m");
  if (p.body.track_m > p.body.width_m)
    n.at("track_m").fail("must be <= width_m (" + format::general(p.body.width_m) + "), got " +
                         format::general(p.body.track_m));
  p.wheel_speed_max_mps = requirePositive(n, "wheel_speed_max_mps", 50.0);
  p.wheel_accel_max_mps2 = requirePositive(n, "wheel_accel_max_mps2");
  p.wheel_lag_tau_s = n.requireDouble("wheel_lag_tau_s", 0.0, 60.0);
  p.slip_track_factor = n.requireDouble("slip_track_factor", 1.0, 10.0);
  p.encoder_scale_error = requireOpen(n, "encoder_scale_error", -0.5, 0.5);
  return p;
}

ScannerSpec parseScanner(const Node& n, const BodySpec& body) {
  n.allowKeys({"name", "mount", "beams", "fov_deg", "range_min_m", "range_max_m", "noise_std_m", "rate_hz"});
  ScannerSpec s;
  s.name = requireName(n);
  s.mount = parseMount(n.at("mount"), body);
  (void)n.at("beams");
  s.beams = static_cast<int>(n.getInt("beams", 0, 2, 100000));
  const Node fov = n.at("fov_deg");
  const double fov_deg = fov.asDouble();
  if (!(fov_deg > 0.0 && fov_deg <= 360.0)) fov.fail("must be in (0, 360], got " + format::general(fov_deg));
  s.fov_rad = deg2rad(fov_deg);
  std::tie(s.range_min_m, s.range_max_m) = parseRanges(n, 10000.0);
  s.noise_std_m = requireNoise(n, "noise_std_m");
  s.rate_hz = requireRate(n);
  return s;
}

RangefinderSpec parseRangefinder(const Node& n, const BodySpec& body) {
  n.allowKeys({"name", "mount", "range_min_m", "range_max_m", "noise_std_m", "rate_hz"});
  RangefinderSpec s;
  s.name = requireName(n);
  s.mount = parseMount(n.at("mount"), body);
  std::tie(s.range_min_m, s.range_max_m) = parseRanges(n, 1000.0);
  s.noise_std_m = requireNoise(n, "noise_std_m");
  s.rate_hz = requireRate(n);
  return s;
}

RadarSpec parseRadar(const Node& n, const BodySpec& body) {
  n.allowKeys({"name", "mount", "cone_half_angle_deg", "range_min_m", "range_max_m", "rate_hz"});
  RadarSpec s;
  s.name = requireName(n);
  s.mount = parseMount(n.at("mount"), body);
  s.cone_half_angle_rad = deg2rad(requireOpen(n, "cone_half_angle_deg", 0.0, 90.0));
  std::tie(s.range_min_m, s.range_max_m) = parseRanges(n, 1000.0);
  s.rate_hz = requireRate(n);
  return s;
}

BumperSpec parseBumper(const Node& n, const BodySpec& body) {
  n.allowKeys({"name", "side", "depth_m"});
  BumperSpec s;
  s.name = requireName(n);
  (void)n.at("side");
  s.front = n.getChoice("side", "front", {"front", "rear"}) == "front";
  s.depth_m = requirePositive(n, "depth_m", 0.5 * body.length_m);
  return s;
}

GpsSpec parseGps(const Node& n, const BodySpec& body) {
  n.allowKeys({"name", "rate_hz", "noise_std_m", "noise_vertical_std_m", "antenna", "satellites", "hdop"});
  GpsSpec s;
  if (n.has("name")) s.name = requireName(n);
  s.rate_hz = requireRate(n);
  s.noise_std_m = requireNoise(n, "noise_std_m");
  s.noise_vertical_std_m = requireNoise(n, "noise_vertical_std_m");
  s.antenna = parseMount(n.at("antenna"), body);
  (void)n.at("satellites");
  s.satellites = static_cast<int>(n.getInt("satellites", 0, 4, 64));  // a 3D fix needs >= 4
  s.hdop = requirePositive(n, "hdop", 100.0);
  return s;
}

}  // namespace

RobotDescription parseRobot(const Node& root) {
  root.allowKeys({"name", "platform", "sensors"});
  RobotDescription d;
  d.source_file = root.file();
  d.name = requireName(root);
  d.platform = parsePlatform(root.at("platform"));
  const BodySpec& body = d.platform.body;

  const Node s = root.at("sensors");
  s.allowKeys({"scanner", "rangefinders", "radars", "bumpers", "gps", "compass", "inclinometer", "imu", "odometry"});
  SensorSuiteSpec& spec = d.sensors;
  spec.body = body;  // the sensors' (and the controller's) view of the one body description
  NameRegistry names;

  const Node scanner = s.at("scanner");
  spec.scanner = parseScanner(scanner, body);
  names.add(scanner, spec.scanner.name);

  const Node rfs = s.at("rangefinders");
  rfs.expectSequence();
  if (rfs.size() == 0) rfs.fail("at least one rangefinder is required");
  for (std::size_t i = 0; i < rfs.size(); ++i) {
    spec.rangefinders.push_back(parseRangefinder(rfs[i], body));
    names.add(rfs[i], spec.rangefinders.back().name);
  }

  const Node radars = s.at("radars");
  radars.expectSequence();
  for (std::size_t i = 0; i < radars.size(); ++i) {
    spec.radars.push_back(parseRadar(radars[i], body));
    names.add(radars[i], spec.radars.back().name);
  }

  const Node bumpers = s.at("bumpers");
  bumpers.expectSequence();
  for (std::size_t i = 0; i < bumpers.size(); ++i) {
    spec.bumpers.push_back(parseBumper(bumpers[i], body));
    names.add(bumpers[i], spec.bumpers.back().name);
  }

  const Node gps = s.at("gps");
  spec.gps = parseGps(gps, body);
  names.add(gps, spec.gps.name);

  const Node compass = s.at("compass");
  compass.allowKeys({"name", "rate_hz", "noise_std_deg"});
  if (compass.has("name")) spec.compass.name = requireName(compass);
  spec.compass.rate_hz = requireRate(compass);
  spec.compass.noise_std_rad = requireDeg(compass, "noise_std_deg", 0.0, 180.0);
  names.add(compass, spec.compass.name);

  const Node incl = s.at("inclinometer");
  incl.allowKeys({"name", "rate_hz", "noise_std_deg"});
  if (incl.has("name")) spec.inclinometer.name = requireName(incl);
  spec.inclinometer.rate_hz = requireRate(incl);
  spec.inclinometer.noise_std_rad = requireDeg(incl, "noise_std_deg", 0.0, 90.0);
  names.add(incl, spec.inclinometer.name);

  const Node imu = s.at("imu");
  imu.allowKeys({"name", "rate_hz", "gyro_noise_std_degps", "gyro_bias_degps", "accel_noise_std_mps2"});
  if (imu.has("name")) spec.imu.name = requireName(imu);
  spec.imu.rate_hz = requireRate(imu);
  spec.imu.gyro_noise_std_radps = requireDeg(imu, "gyro_noise_std_degps", 0.0, 1000.0);
  spec.imu.gyro_bias_radps = requireDeg(imu, "gyro_bias_degps", -1000.0, 1000.0);
  spec.imu.accel_noise_std_mps2 = requireNoise(imu, "accel_noise_std_mps2");
  names.add(imu, spec.imu.name);

  const Node odo = s.at("odometry");
  odo.allowKeys({"name", "rate_hz"});
  if (odo.has("name")) spec.odometry.name = requireName(odo);
  spec.odometry.rate_hz = requireRate(odo);
  names.add(odo, spec.odometry.name);

  return d;
}

RobotDescription loadRobot(const std::string& path) {
  RobotDescription d = parseRobot(Node::loadFile(path));
  d.source_file = path;
  return d;
}

}  // namespace ibis::sensors
