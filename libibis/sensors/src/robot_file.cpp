#include "ibis/sensors/robot_file.h"

#include <cmath>
#include <map>

#include "ibis/core/format.h"
#include "ibis/io/field_table.h"
#include "ibis/io/yaml.h"

namespace ibis::sensors {
namespace {

using io::Node;
using io::Range;
constexpr double kMaxRateHz = 1000.0;
constexpr double kEnvelopeMarginM = 0.5;
constexpr double kMaxBodyM = 20.0;
const Range kRate = Range::above(0, kMaxRateHz);
const Range kNoise = Range::closed(0, 10);  // metres; a 10 m noise is already no sensor

// --- one table per part of the robot file
const io::FieldTable<MountPose>& mountTable() {
  using M = MountPose;
  const double reach = 0.5 * kMaxBodyM + kEnvelopeMarginM;  // the body-relative check follows
  static const io::FieldTable<M> t({
      io::real<M>(IBIS_FIELD(M, x_m), "m", Range::closed(-reach, reach), "forward of the body origin (within the body box + 0.5 m)").req(),
      io::real<M>(IBIS_FIELD(M, y_m), "m", Range::closed(-reach, reach), "left of the body origin (within the body box + 0.5 m)").req(),
      io::real<M>(IBIS_FIELD(M, z_m), "m", Range::closed(0, kMaxBodyM + kEnvelopeMarginM), "above the ground (up to the body height + 0.5 m)").req(),
      io::angle<M>("yaw_deg", IBIS_MEMBER(M, yaw_rad), Range::closed(-360, 360), "heading of the sensor's x axis, positive left"),
      io::angle<M>("pitch_deg", IBIS_MEMBER(M, pitch_rad), Range::open(-90, 90), "tilt, positive DOWN"),
      io::angle<M>("roll_deg", IBIS_MEMBER(M, roll_rad), Range::closed(-180, 180), "roll about the sensor's x axis (ZYX order)"),
  });
  return t;
}

const io::FieldTable<robot::PlatformParams>& platformTable() {
  using P = robot::PlatformParams;
  const Range body = Range::above(0, kMaxBodyM);
  static const io::FieldTable<P> t({
      io::real<P>(IBIS_FIELD(P, mass_kg), "kg", Range::above(0, 100000), "mass of the robot").req(),
      io::real<P>("length_m", IBIS_MEMBER(P, body.length_m), "m", body, "body length (the footprint)").req(),
      io::real<P>("width_m", IBIS_MEMBER(P, body.width_m), "m", body, "body width").req(),
      io::real<P>("height_m", IBIS_MEMBER(P, body.height_m), "m", body, "body height").req(),
      io::real<P>("track_m", IBIS_MEMBER(P, body.track_m), "m", body, "distance of the left and right wheel centres (<= width_m)").req(),
      io::real<P>(IBIS_FIELD(P, wheel_speed_max_mps), "m/s", Range::above(0, 50), "top wheel surface speed").req(),
      io::real<P>(IBIS_FIELD(P, wheel_accel_max_mps2), "m/s^2", Range::above(0, 100), "wheel acceleration limit").req(),
      io::real<P>(IBIS_FIELD(P, wheel_lag_tau_s), "s", Range::closed(0, 60), "first-order wheel-speed lag (0: instantaneous)").req(),
      io::real<P>(IBIS_FIELD(P, slip_track_factor), "", Range::closed(1, 10), "effective / geometric track: skid-steer slip").req(),
      io::real<P>(IBIS_FIELD(P, encoder_scale_error), "", Range::open(-0.5, 0.5), "encoders over-read wheel travel by this fraction").req(),
  });
  return t;
}

template <class T>
io::Field<T> nameRow(bool required) {
  io::Field<T> f = io::text<T>(IBIS_FIELD(T, name), "unique sensor name (no spaces or '/'; names the random stream and the logs)");
  f.required = required;
  return f;
}

/// The rows of a ranging sensor: name, mount, `extra`, then the range limits (up to max_m).
template <class S>
std::vector<io::Field<S>> rangingRows(double max_m, std::vector<io::Field<S>> extra) {
  std::vector<io::Field<S>> r{nameRow<S>(true), io::nested<S>(IBIS_NESTED(S, mount, mountTable()), "mount pose on the body").req()};
  for (auto& e : extra) r.push_back(std::move(e));
  r.push_back(io::real<S>(IBIS_FIELD(S, range_min_m), "m", Range::closed(0, max_m), "shortest range (< range_max_m)").req());
  r.push_back(io::real<S>(IBIS_FIELD(S, range_max_m), "m", Range::above(0, max_m), "longest range").req());
  return r;
}

const io::FieldTable<RangefinderSpec>& rangefinderTable() {
  using S = RangefinderSpec;
  static const io::FieldTable<S> t([] {
    auto r = rangingRows<S>(1000, {});
    r.push_back(io::real<S>(IBIS_FIELD(S, noise_std_m), "m", kNoise, "range noise, standard deviation").req());
    r.push_back(io::real<S>(IBIS_FIELD(S, rate_hz), "Hz", kRate, "readings per second").req());
    return r;
  }());
  return t;
}

const io::FieldTable<RadarSpec>& radarTable() {
  using S = RadarSpec;
  static const io::FieldTable<S> t([] {
    auto r = rangingRows<S>(1000, {io::angle<S>("cone_half_angle_deg", IBIS_MEMBER(S, cone_half_angle_rad), Range::open(0, 90),
                                                "half angle of the detection cone").req()});
    r.push_back(io::real<S>(IBIS_FIELD(S, rate_hz), "Hz", kRate, "readings per second").req());
    return r;
  }());
  return t;
}

const io::FieldTable<ScannerSpec>& scannerTable() {
  using S = ScannerSpec;
  static const io::FieldTable<S> t([] {
    auto r = rangingRows<S>(10000, {io::integer<S>(IBIS_FIELD(S, beams), "", Range::closed(2, 100000), "number of beams over the field of view").req(),
                                    io::angle<S>("fov_deg", IBIS_MEMBER(S, fov_rad), Range::above(0, 360), "field of view").req()});
    r.push_back(io::real<S>(IBIS_FIELD(S, noise_std_m), "m", kNoise, "range noise, standard deviation").req());
    r.push_back(io::real<S>(IBIS_FIELD(S, rate_hz), "Hz", kRate, "scans per second").req());
    return r;
  }());
  return t;
}

const io::FieldTable<BumperSpec>& bumperTable();
void parseSide(const Node& n, BumperSpec& s) { s.front = io::detail::readText(*bumperTable().find("side"), n) == "front"; }
void emitSide(YAML::Emitter& e, const BumperSpec& s, bool) { e << (s.front ? "front" : "rear"); }

const io::FieldTable<BumperSpec>& bumperTable() {
  using S = BumperSpec;
  static const io::FieldTable<S> t({
      nameRow<S>(true),
      io::custom<S>("side", parseSide, emitSide, nullptr, "", "the face the strip covers", {"front", "rear"}).req(),
      io::real<S>(IBIS_FIELD(S, depth_m), "m", Range::above(0, 0.5 * kMaxBodyM), "depth of the strip (<= half the body length)").req(),
  });
  return t;
}

const io::FieldTable<GpsSpec>& gpsTable() {
  using S = GpsSpec;
  static const io::FieldTable<S> t({
      nameRow<S>(false),
      io::real<S>(IBIS_FIELD(S, rate_hz), "Hz", kRate, "fixes per second").req(),
      io::real<S>(IBIS_FIELD(S, noise_std_m), "m", Range::closed(0, 100), "horizontal noise per axis, standard deviation").req(),
      io::real<S>(IBIS_FIELD(S, noise_vertical_std_m), "m", Range::closed(0, 100), "vertical noise, standard deviation").req(),
      io::nested<S>(IBIS_NESTED(S, antenna, mountTable()), "antenna position (the lever arm)").req(),
      io::integer<S>(IBIS_FIELD(S, satellites), "", Range::closed(4, 64), "satellites in view (a 3D fix needs >= 4)").req(),
      io::real<S>(IBIS_FIELD(S, hdop), "", Range::above(0, 100), "horizontal dilution of precision").req(),
  });
  return t;
}

const io::FieldTable<CompassSpec>& compassTable() {
  using S = CompassSpec;
  static const io::FieldTable<S> t({
      nameRow<S>(false),
      io::real<S>(IBIS_FIELD(S, rate_hz), "Hz", kRate, "readings per second").req(),
      io::angle<S>("noise_std_deg", IBIS_MEMBER(S, noise_std_rad), Range::closed(0, 180), "heading noise, standard deviation").req(),
  });
  return t;
}

const io::FieldTable<InclinometerSpec>& inclinometerTable() {
  using S = InclinometerSpec;
  static const io::FieldTable<S> t({
      nameRow<S>(false),
      io::real<S>(IBIS_FIELD(S, rate_hz), "Hz", kRate, "readings per second").req(),
      io::angle<S>("noise_std_deg", IBIS_MEMBER(S, noise_std_rad), Range::closed(0, 90), "pitch/roll noise, standard deviation").req(),
  });
  return t;
}

const io::FieldTable<ImuSpec>& imuTable() {
  using S = ImuSpec;
  static const io::FieldTable<S> t({
      nameRow<S>(false),
      io::real<S>(IBIS_FIELD(S, rate_hz), "Hz", kRate, "samples per second").req(),
      io::angle<S>("gyro_noise_std_degps", IBIS_MEMBER(S, gyro_noise_std_radps), Range::closed(0, 1000), "gyro noise, standard deviation", "deg/s").req(),
      io::angle<S>("gyro_bias_degps", IBIS_MEMBER(S, gyro_bias_radps), Range::closed(-1000, 1000), "gyro bias", "deg/s").req(),
      io::real<S>(IBIS_FIELD(S, accel_noise_std_mps2), "m/s^2", Range::closed(0, 100), "accelerometer noise, standard deviation").req(),
  });
  return t;
}

const io::FieldTable<OdometrySpec>& odometryTable() {
  using S = OdometrySpec;
  static const io::FieldTable<S> t({nameRow<S>(false), io::real<S>(IBIS_FIELD(S, rate_hz), "Hz", kRate, "samples per second").req()});
  return t;
}

/// A list of sensors of one kind, each read and written by `table`.
template <class S>
void readList(const Node& n, std::vector<S>& out, const io::FieldTable<S>& table) {
  n.expectSequence();
  out.clear();
  for (std::size_t i = 0; i < n.size(); ++i) table.read(n[i], out.emplace_back());
}
template <class S>
void writeList(YAML::Emitter& e, const std::vector<S>& v, const io::FieldTable<S>& table) {
  e << YAML::BeginSeq;
  for (const S& s : v) {
    e << YAML::Flow;
    table.write(e, s, false);
  }
  e << YAML::EndSeq;
}

const io::FieldTable<RobotDescription>& robotTable() {
  using R = RobotDescription;
  static const io::FieldTable<R> t({
      io::text<R>(IBIS_FIELD(R, name), "name of the robot").req(),
      io::nested<R>(IBIS_NESTED(R, platform, platformTable()), "the skid-steer platform (see platform)").req(),
      io::section<R>("sensors", "the sensor suite").req(),
      io::nested<R>(IBIS_NESTED(R, sensors.scanner, scannerTable()), "the 2D laser scanner").req(),
      io::custom<R>("sensors.rangefinders", [](const Node& n, R& r) { readList(n, r.sensors.rangefinders, rangefinderTable()); },
                    [](YAML::Emitter& e, const R& r, bool) { writeList(e, r.sensors.rangefinders, rangefinderTable()); },
                    nullptr, "", "the laser rangefinders (at least one)").req().asBlock(),
      io::custom<R>("sensors.radars", [](const Node& n, R& r) { readList(n, r.sensors.radars, radarTable()); },
                    [](YAML::Emitter& e, const R& r, bool) { writeList(e, r.sensors.radars, radarTable()); }, nullptr, "",
                    "the radar presence sensors").req().asBlock(),
      io::custom<R>("sensors.bumpers", [](const Node& n, R& r) { readList(n, r.sensors.bumpers, bumperTable()); },
                    [](YAML::Emitter& e, const R& r, bool) { writeList(e, r.sensors.bumpers, bumperTable()); }, nullptr, "",
                    "the tactile bumpers").req().asBlock(),
      io::nested<R>(IBIS_NESTED(R, sensors.gps, gpsTable()), "the GPS receiver").req(),
      io::nested<R>(IBIS_NESTED(R, sensors.compass, compassTable()), "the compass").req(),
      io::nested<R>(IBIS_NESTED(R, sensors.inclinometer, inclinometerTable()), "the inclinometer").req(),
      io::nested<R>(IBIS_NESTED(R, sensors.imu, imuTable()), "the inertial measurement unit").req(),
      io::nested<R>(IBIS_NESTED(R, sensors.odometry, odometryTable()), "the wheel odometry").req(),
  });
  return t;
}

// --- what one row cannot say: limits relative to the body, range order, unique names
void checkName(const Node& owner) {
  if (!owner.has("name")) return;
  const Node c = owner.at("name");
  const std::string s = c.asString();
  if (s.empty()) c.fail("must not be empty");
  for (char ch : s)
    if (ch == ' ' || ch == '\t' || ch == '/') c.fail("must not contain spaces or '/', got '" + s + "'");
}

void checkMount(const Node& m, const MountPose& p, const BodySpec& body) {
  const double hx = 0.5 * body.length_m + kEnvelopeMarginM, hy = 0.5 * body.width_m + kEnvelopeMarginM;
  const auto within = [&](const char* key, double v, double lo, double hi) {
    if (!(v >= lo && v <= hi))
      m.at(key).fail("must be in [" + format::general(lo) + ", " + format::general(hi) + "], got " + format::general(v));
  };
  within("x_m", p.x_m, -hx, hx);
  within("y_m", p.y_m, -hy, hy);
  within("z_m", p.z_m, 0.0, body.height_m + kEnvelopeMarginM);
}

void checkRanges(const Node& n, double lo, double hi) {
  if (!(lo < hi)) n.at("range_min_m").fail("must be < range_max_m (" + format::general(hi) + "), got " + format::general(lo));
}

// Sensor names are unique across the whole suite (they name the random streams and the logs).
class NameRegistry {
 public:
  void add(const Node& owner, const std::string& name) {
    checkName(owner);
    const auto it = seen_.find(name);
    const Node where = owner.has("name") ? owner.at("name") : owner;
    if (it != seen_.end()) where.fail("duplicate sensor name '" + name + "' (first used at " + it->second + ")");
    seen_.emplace(name, where.where().str());
  }

 private:
  std::map<std::string, std::string> seen_;
};

void checkRobot(const Node& root, const RobotDescription& d) {
  checkName(root);
  const BodySpec& body = d.platform.body;
  const Node pl = root.at("platform");
  if (body.track_m > body.width_m)
    pl.at("track_m").fail("must be <= width_m (" + format::general(body.width_m) + "), got " + format::general(body.track_m));
  const Node s = root.at("sensors");
  const SensorSuiteSpec& spec = d.sensors;
  NameRegistry names;
  const Node sc = s.at("scanner");
  checkMount(sc.at("mount"), spec.scanner.mount, body);
  checkRanges(sc, spec.scanner.range_min_m, spec.scanner.range_max_m);
  names.add(sc, spec.scanner.name);
  const Node rfs = s.at("rangefinders");
  if (rfs.size() == 0) rfs.fail("at least one rangefinder is required");
  for (std::size_t i = 0; i < rfs.size(); ++i) {
    checkMount(rfs[i].at("mount"), spec.rangefinders[i].mount, body);
    checkRanges(rfs[i], spec.rangefinders[i].range_min_m, spec.rangefinders[i].range_max_m);
    names.add(rfs[i], spec.rangefinders[i].name);
  }
  const Node radars = s.at("radars");
  for (std::size_t i = 0; i < radars.size(); ++i) {
    checkMount(radars[i].at("mount"), spec.radars[i].mount, body);
    checkRanges(radars[i], spec.radars[i].range_min_m, spec.radars[i].range_max_m);
    names.add(radars[i], spec.radars[i].name);
  }
  const Node bumpers = s.at("bumpers");
  for (std::size_t i = 0; i < bumpers.size(); ++i) {
    if (spec.bumpers[i].depth_m > 0.5 * body.length_m)
      bumpers[i].at("depth_m").fail("must be <= " + format::general(0.5 * body.length_m) + " (half the body length), got " +
                                    format::general(spec.bumpers[i].depth_m));
    names.add(bumpers[i], spec.bumpers[i].name);
  }
  checkMount(s.at("gps").at("antenna"), spec.gps.antenna, body);
  names.add(s.at("gps"), spec.gps.name);
  names.add(s.at("compass"), spec.compass.name);
  names.add(s.at("inclinometer"), spec.inclinometer.name);
  names.add(s.at("imu"), spec.imu.name);
  names.add(s.at("odometry"), spec.odometry.name);
}

}  // namespace

RobotDescription parseRobot(const Node& root) {
  RobotDescription d;
  d.source_file = root.file();
  robotTable().read(root, d);
  d.sensors.body = d.platform.body;  // the sensors' (and the controller's) view of the one body description
  checkRobot(root, d);
  return d;
}

RobotDescription loadRobot(const std::string& path) {
  RobotDescription d = parseRobot(Node::loadFile(path));
  d.source_file = path;
  return d;
}

std::string toYaml(const RobotDescription& d, bool docs) {
  const std::vector<std::string> header = {
      "Robot file: platform and sensor suite (docs/parameters.md lists every key with its unit and range).",
      "Frames: body B has x forward, y left, z up, origin on the ground under the body centre."};
  return robotTable().toYaml(d, docs ? header : std::vector<std::string>{}, docs);
}

std::string robotMarkdown() {
  std::string md;
  const auto part = [&md](const std::string& title, const std::string& table) { md += "### " + title + "\n\n" + table + "\n"; };
  const RobotDescription robot;  // a named default: GCC warns on the temporary's strings
  part("Robot file (top level)", robotTable().markdown(robot));
  part("`platform`", platformTable().markdown(robot::PlatformParams{}));
  part("`mount` (every sensor's `mount`, the GPS `antenna`)", mountTable().markdown(MountPose{}));
  part("`sensors.scanner`", scannerTable().markdown(ScannerSpec{}));
  part("`sensors.rangefinders[]`", rangefinderTable().markdown(RangefinderSpec{}));
  part("`sensors.radars[]`", radarTable().markdown(RadarSpec{}));
  part("`sensors.bumpers[]`", bumperTable().markdown(BumperSpec{}));
  part("`sensors.gps`", gpsTable().markdown(GpsSpec{}));
  part("`sensors.compass`", compassTable().markdown(CompassSpec{}));
  part("`sensors.inclinometer`", inclinometerTable().markdown(InclinometerSpec{}));
  part("`sensors.imu`", imuTable().markdown(ImuSpec{}));
  part("`sensors.odometry`", odometryTable().markdown(OdometrySpec{}));
  return md;
}

}  // namespace ibis::sensors
