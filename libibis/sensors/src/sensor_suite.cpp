#include "ibis/sensors/sensor_suite.h"

#include <mrpt/math/TPoint3D.h>
#include <mrpt/math/TPose3D.h>
#include <mrpt/poses/CPose3D.h>
#include <mrpt/topography/conversions.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "ibis/core/error.h"

namespace ibis::sensors {
namespace {

namespace topo = mrpt::topography;

topo::TGeodeticCoords toMrpt(const GeodeticOrigin& o) {
  return topo::TGeodeticCoords(o.latitude_deg, o.longitude_deg, o.height_m);
}

// The ENU frame of the origin expressed in ECEF (ellipsoid-normal "up", the exact inverse of
// geodeticToENU_WGS84; ENUToGeocentric is not, see docs/library-notes.md#geodetic).
mrpt::poses::CPose3D enuFrameOf(const GeodeticOrigin& origin) {
  mrpt::math::TPose3D frame;
  topo::ENU_axes_from_WGS84(toMrpt(origin), frame);
  return mrpt::poses::CPose3D(frame);
}

void enuToGeodeticWith(const mrpt::poses::CPose3D& enu_frame, const Vec3& p_enu_m, double& latitude_deg,
                       double& longitude_deg, double& height_m) {
  const mrpt::math::TPoint3D ecef = enu_frame.composePoint(mrpt::math::TPoint3D(p_enu_m.x(), p_enu_m.y(), p_enu_m.z()));
  topo::TGeodeticCoords g;
  topo::geocentricToGeodetic(ecef, g, topo::TEllipsoid::Ellipsoid_WGS84());
  latitude_deg = g.lat.getDecimalValue();
  longitude_deg = g.lon.getDecimalValue();
  height_m = g.height;
}

// Sampling clock of one sensor: due at k/rate, k = 0, 1, ...; a product, so no summing drift.
// When the caller steps slower than the rate the sensor samples once per call and skips the rest.
class Schedule {
 public:
  explicit Schedule(double rate_hz) : period_s_(1.0 / rate_hz) { IBIS_CHECK(rate_hz > 0.0, "rate must be > 0"); }
  bool due(double t_s) {
    constexpr double kTol = 1e-9;
    if (t_s < static_cast<double>(k_) * period_s_ - kTol) return false;
    const auto k_now = static_cast<long long>(std::floor((t_s + kTol) / period_s_));
    k_ = std::max(k_ + 1, k_now + 1);
    return true;
  }

 private:
  double period_s_;
  long long k_{0};
};

constexpr double kNever = std::numeric_limits<double>::infinity();

/// A due sample of a sensor whose values nobody reads any more (skipValuesFrom).
template <class R>
void stampOnly(R& r, double t_s) {
  r.t_s = t_s;
  r.fresh = true;
}

// A body-fixed ray: origin and unit direction in B.
struct BodyRay {
  Vec3 origin_B;
  Vec3 dir_B;
};

// Body-frame direction of the sensor's x axis after a yaw of psi about the sensor's own z: the fan
// of a tilted 2D scanner lies in the sensor's tilted plane.
Vec3 fanDirection(const Eigen::Matrix3d& R_BS, double psi_rad) {
  return R_BS * Vec3(std::cos(psi_rad), std::sin(psi_rad), 0.0);
}

}  // namespace

struct SensorSuite::Impl {
  Impl(const SensorSuiteSpec& spec, const world::World& w, const Rng& run_rng)
      : world(w),
        grid(world::makeObstacleGrid(w)),
        caster(grid),
        contacts(grid),
        enu_frame(enuFrameOf(w.origin)),
        scan_clock(spec.scanner.rate_hz),
        gps_clock(spec.gps.rate_hz),
        compass_clock(spec.compass.rate_hz),
        incl_clock(spec.inclinometer.rate_hz),
        imu_clock(spec.imu.rate_hz),
        odo_clock(spec.odometry.rate_hz),
        scan_rng(run_rng.child("sensor/" + spec.scanner.name)),
        gps_rng(run_rng.child("sensor/" + spec.gps.name)),
        compass_rng(run_rng.child("sensor/" + spec.compass.name)),
        incl_rng(run_rng.child("sensor/" + spec.inclinometer.name)),
        imu_rng(run_rng.child("sensor/" + spec.imu.name)) {
    IBIS_CHECK(spec.scanner.beams >= 2, "scanner needs >= 2 beams");
    range_skip_from_s.assign(spec.rangefinders.size(), kNever);
    radar_skip_from_s.assign(spec.radars.size(), kNever);
    bumper_skip_from_s.assign(spec.bumpers.size(), kNever);
    const Eigen::Matrix3d R_scan = spec.scanner.mount.rotation();
    scan_origin_B = spec.scanner.mount.position();
    scan_dir_B.reserve(spec.scanner.beams);
    for (int i = 0; i < spec.scanner.beams; ++i) scan_dir_B.push_back(fanDirection(R_scan, spec.scanner.beamAngle(i)));
    scan_fan = world::RayFan::make(scan_dir_B);  // nullopt (a mount that turns the fan over): ray by ray

    for (const auto& rf : spec.rangefinders) {
      range_rays.push_back({rf.mount.position(), fanDirection(rf.mount.rotation(), 0.0)});
      range_clocks.emplace_back(rf.rate_hz);
      range_rngs.push_back(run_rng.child("sensor/" + rf.name));
    }
    // Radar fan: the axis, then every 2 deg outwards, plus the cone edges, from right to left
    // (presence is "any ray", so the order is free; a RayFan wants its bearings in turning order).
    constexpr double kRadarStepRad = deg2rad(2.0);
    for (const auto& rd : spec.radars) {
      const Eigen::Matrix3d R = rd.mount.rotation();
      const double half = rd.cone_half_angle_rad;
      std::vector<double> psi{-half, 0.0, half};
      for (int k = 1; k * kRadarStepRad < half - 1e-9; ++k) {
        psi.push_back(k * kRadarStepRad);
        psi.push_back(-k * kRadarStepRad);
      }
      std::sort(psi.begin(), psi.end());
      std::vector<Vec3> dirs;
      for (const double a : psi) dirs.push_back(fanDirection(R, a));
      radar_fans.push_back(world::RayFan::make(dirs));
      radar_dirs_B.push_back(std::move(dirs));
      radar_origin_B.push_back(rd.mount.position());
      radar_clocks.emplace_back(rd.rate_hz);
    }
    for (const auto& b : spec.bumpers) {
      // The strip: depth_m inside the face plus depth_m beyond it, across the full width and height.
      const double face_x = (b.front ? 0.5 : -0.5) * spec.body.length_m;
      bumper_guards.emplace_back(Footprint{2.0 * b.depth_m, spec.body.width_m, spec.body.height_m, face_x});
    }
  }

  void run(const SensorSuiteSpec& spec, const robot::PlatformState& truth, double t_s, SensorFrame& f, bool force);
  /// Hits of the rays o_B + t d_B at pose X_WB (c, s: cos/sin of its yaw), through the fan when there is one.
  void castRays(const Pose2& X_WB, double c, double s, const Vec3& o_B, const std::vector<Vec3>& dirs_B,
                const std::optional<world::RayFan>& fan, double max_range_m);
  void sampleScanner(const ScannerSpec& sc, const Pose2& X, double c, double s, double t_s, ScanReading& r);
  void sampleRadar(std::size_t k, const RadarSpec& rd, const Pose2& X, double c, double s, double t_s,
                   RadarReading& r);
  void sampleRangefinder(std::size_t k, const RangefinderSpec& rf, const Pose2& X, double c, double s, double t_s,
                         RangeReading& r);
  void sampleBumpers(const Pose2& X, double t_s, SensorFrame& f, bool force);
  void sampleLocalisation(const SensorSuiteSpec& spec, const robot::PlatformState& truth, double t_s,
                          SensorFrame& f, bool force);

  // Ray from a body-fixed origin/direction for the planar pose (c, s = cos/sin of the body yaw).
  [[nodiscard]] Ray3 worldRay(const Pose2& X_WB, double c, double s, const Vec3& o_B, const Vec3& d_B) const {
    Ray3 r;
    r.origin_W = Vec3(X_WB.x_m + c * o_B.x() - s * o_B.y(), X_WB.y_m + s * o_B.x() + c * o_B.y(),
                      world.ground_z_m + o_B.z());
    r.dir_W = Vec3(c * d_B.x() - s * d_B.y(), s * d_B.x() + c * d_B.y(), d_B.z());
    return r;
  }

  const world::World& world;
  std::shared_ptr<const world::ObstacleGrid> grid;  // one grid for the rays and the bumpers
  world::RayCaster caster;
  world::ContactChecker contacts;
  mrpt::poses::CPose3D enu_frame;  // cached: computed once per world origin

  Vec3 scan_origin_B;
  std::vector<Vec3> scan_dir_B;
  std::optional<world::RayFan> scan_fan;
  std::vector<BodyRay> range_rays;
  std::vector<Vec3> radar_origin_B;
  std::vector<std::vector<Vec3>> radar_dirs_B;
  std::vector<std::optional<world::RayFan>> radar_fans;
  std::vector<Ray3> rays;           // castRays' buffers
  std::vector<world::RayHit> hits;
  std::vector<world::ContactGuard> bumper_guards;  // the strips, each with its cheap no-contact proof

  // skipValuesFrom: from these times on a due sample is only stamped (+inf: never).
  double scan_skip_from_s{kNever};
  std::vector<double> range_skip_from_s, radar_skip_from_s, bumper_skip_from_s;

  Schedule scan_clock, gps_clock, compass_clock, incl_clock, imu_clock, odo_clock;
  std::vector<Schedule> range_clocks, radar_clocks;

  Rng scan_rng, gps_rng, compass_rng, incl_rng, imu_rng;
  std::vector<Rng> range_rngs;
};

SensorSuite::SensorSuite(const SensorSuiteSpec& spec, const world::World& world, const Rng& run_rng)
    : spec_(spec), impl_(std::make_unique<Impl>(spec, world, run_rng)) {}

SensorSuite::~SensorSuite() = default;

const std::shared_ptr<const world::ObstacleGrid>& SensorSuite::obstacleGrid() const { return impl_->grid; }

SensorFrame SensorSuite::makeFrame() const {
  SensorFrame f;
  f.scan.range_m.assign(spec_.scanner.beams, spec_.scanner.range_max_m);
  f.scan.valid.assign(spec_.scanner.beams, 0);
  f.ranges.resize(spec_.rangefinders.size());
  f.radars.resize(spec_.radars.size());
  f.bumpers.resize(spec_.bumpers.size());
  return f;
}

namespace {

void sizeFrame(const SensorSuiteSpec& spec, SensorFrame& f) {
  const auto beams = static_cast<std::size_t>(spec.scanner.beams);
  if (f.scan.range_m.size() != beams) f.scan.range_m.assign(beams, spec.scanner.range_max_m);
  if (f.scan.valid.size() != beams) f.scan.valid.assign(beams, 0);
  if (f.ranges.size() != spec.rangefinders.size()) f.ranges.resize(spec.rangefinders.size());
  if (f.radars.size() != spec.radars.size()) f.radars.resize(spec.radars.size());
  if (f.bumpers.size() != spec.bumpers.size()) f.bumpers.resize(spec.bumpers.size());
}

void clearFresh(SensorFrame& f) {
  f.scan.fresh = false;
  for (auto& r : f.ranges) r.fresh = false;
  for (auto& r : f.radars) r.fresh = false;
  for (auto& r : f.bumpers) r.fresh = false;
  f.gps.fresh = f.compass.fresh = f.inclinometer.fresh = f.imu.fresh = f.odometry.fresh = false;
}

// Gaussian noise, without touching the stream when the spec says "noise free".
double noise(Rng& rng, double stddev) { return stddev > 0.0 ? rng.gaussian(0.0, stddev) : 0.0; }

}  // namespace

void SensorSuite::Impl::castRays(const Pose2& X_WB, double c, double s, const Vec3& o_B, const std::vector<Vec3>& dirs_B,
                                 const std::optional<world::RayFan>& fan, double max_range_m) {
  rays.resize(dirs_B.size());
  for (std::size_t i = 0; i < dirs_B.size(); ++i) rays[i] = worldRay(X_WB, c, s, o_B, dirs_B[i]);
  if (fan) {
    caster.castFan(*fan, X_WB.yaw_rad, rays, max_range_m, hits);
    return;
  }
  hits.resize(rays.size());
  for (std::size_t i = 0; i < rays.size(); ++i) hits[i] = caster.cast(rays[i], max_range_m);
}

void SensorSuite::Impl::sampleScanner(const ScannerSpec& sc, const Pose2& X, double c, double s, double t_s,
                                      ScanReading& r) {
  castRays(X, c, s, scan_origin_B, scan_dir_B, scan_fan, sc.range_max_m);
  for (int i = 0; i < sc.beams; ++i) {  // noise in beam order: the stream's draws do not depend on the caster
    const world::RayHit& hit = hits[i];
    if (hit.hit()) {
      r.range_m[i] = std::clamp(hit.range_m + noise(scan_rng, sc.noise_std_m), sc.range_min_m, sc.range_max_m);
      r.valid[i] = 1;
    } else {
      r.range_m[i] = sc.range_max_m;
      r.valid[i] = 0;
    }
  }
  r.t_s = t_s;
  r.fresh = true;
}

void SensorSuite::Impl::sampleRangefinder(std::size_t k, const RangefinderSpec& rf, const Pose2& X, double c,
                                          double s, double t_s, RangeReading& r) {
  const BodyRay& br = range_rays[k];
  const world::RayHit hit = caster.cast(worldRay(X, c, s, br.origin_B, br.dir_B), rf.range_max_m);
  r.echo = hit.hit() && hit.range_m >= rf.range_min_m && hit.range_m <= rf.range_max_m;
  r.range_m = r.echo ? std::clamp(hit.range_m + noise(range_rngs[k], rf.noise_std_m), rf.range_min_m, rf.range_max_m)
                     : rf.range_max_m;
  r.t_s = t_s;
  r.fresh = true;
}

void SensorSuite::Impl::sampleRadar(std::size_t k, const RadarSpec& rd, const Pose2& X, double c, double s,
                                    double t_s, RadarReading& r) {
  castRays(X, c, s, radar_origin_B[k], radar_dirs_B[k], radar_fans[k], rd.range_max_m);
  bool presence = false;
  for (const world::RayHit& hit : hits) {
    // Only standing objects reflect: the ground (and the inside of a pit) does not count.
    const bool object = hit.kind == world::HitKind::Box || hit.kind == world::HitKind::Cylinder;
    presence = presence || (object && hit.range_m >= rd.range_min_m && hit.range_m <= rd.range_max_m);
  }
  r.presence = presence;
  r.t_s = t_s;
  r.fresh = true;
}

void SensorSuite::Impl::sampleBumpers(const Pose2& X, double t_s, SensorFrame& f, bool force) {
  for (std::size_t k = 0; k < bumper_guards.size(); ++k) {  // bumpers are switches: read on every call
    if (!force && t_s >= bumper_skip_from_s[k]) {
      stampOnly(f.bumpers[k], t_s);
      continue;
    }
    bool contact = false;
    world::ContactGuard& strip = bumper_guards[k];
    if (strip.inContact(contacts, X)) {
      // A pit under the strip is not something a bumper can feel.
      for (const world::Contact& ct : contacts.contacts(X, strip.footprint())) contact = contact || ct.kind != 3;
    }
    f.bumpers[k].contact = contact;
    f.bumpers[k].t_s = t_s;
    f.bumpers[k].fresh = true;
  }
}

// All sampling lives here; `force` bypasses (and leaves alone) the schedules (sampleAll).
void SensorSuite::Impl::run(const SensorSuiteSpec& spec, const robot::PlatformState& truth, double t_s,
                            SensorFrame& f, bool force) {
  sizeFrame(spec, f);
  clearFresh(f);
  f.t_s = t_s;
  const Pose2& X = truth.X_WB;
  const double c = std::cos(X.yaw_rad), s = std::sin(X.yaw_rad);
  // The clocks tick whether or not the values are computed, so the schedules stay the same.
  auto skip = [&](double from_s) { return !force && t_s >= from_s; };
  if (force || scan_clock.due(t_s)) {
    if (skip(scan_skip_from_s)) stampOnly(f.scan, t_s);
    else sampleScanner(spec.scanner, X, c, s, t_s, f.scan);
  }
  for (std::size_t k = 0; k < spec.rangefinders.size(); ++k)
    if (force || range_clocks[k].due(t_s)) {
      if (skip(range_skip_from_s[k])) stampOnly(f.ranges[k], t_s);
      else sampleRangefinder(k, spec.rangefinders[k], X, c, s, t_s, f.ranges[k]);
    }
  for (std::size_t k = 0; k < spec.radars.size(); ++k)
    if (force || radar_clocks[k].due(t_s)) {
      if (skip(radar_skip_from_s[k])) stampOnly(f.radars[k], t_s);
      else sampleRadar(k, spec.radars[k], X, c, s, t_s, f.radars[k]);
    }
  sampleBumpers(X, t_s, f, force);
  sampleLocalisation(spec, truth, t_s, f, force);
}

void SensorSuite::Impl::sampleLocalisation(const SensorSuiteSpec& spec, const robot::PlatformState& truth,
                                           double t_s, SensorFrame& f, bool force) {
  Impl& im = *this;
  const Pose2& X = truth.X_WB;
  auto due = [&](Schedule& clk) { return force || clk.due(t_s); };
  if (due(im.gps_clock)) {
    const GpsSpec& g = spec.gps;
    const Vec2 p = X.transformPoint(Vec2(g.antenna.x_m, g.antenna.y_m));
    // ENU relative to the geodetic origin, which sits on the ground at x = y = 0.
    const Vec3 enu(p.x() + noise(im.gps_rng, g.noise_std_m), p.y() + noise(im.gps_rng, g.noise_std_m),
                   g.antenna.z_m + noise(im.gps_rng, g.noise_vertical_std_m));
    GpsReading& r = f.gps;
    enuToGeodeticWith(im.enu_frame, enu, r.latitude_deg, r.longitude_deg, r.altitude_m);
    r.fix_quality = 1;
    r.satellites = g.satellites;
    r.hdop = g.hdop;
    r.t_s = t_s;
    r.fresh = true;
  }

  if (due(im.compass_clock)) {
    f.compass.yaw_rad = wrapAngle(X.yaw_rad + noise(im.compass_rng, spec.compass.noise_std_rad));
    f.compass.t_s = t_s;
    f.compass.fresh = true;
  }

  if (due(im.incl_clock)) {
    // Flat world: the body is level, the inclinometers read their noise.
    f.inclinometer.roll_rad = noise(im.incl_rng, spec.inclinometer.noise_std_rad);
    f.inclinometer.pitch_rad = noise(im.incl_rng, spec.inclinometer.noise_std_rad);
    f.inclinometer.t_s = t_s;
    f.inclinometer.fresh = true;
  }

  if (due(im.imu_clock)) {
    const ImuSpec& u = spec.imu;
    f.imu.gyro_z_radps = truth.omega_radps + u.gyro_bias_radps + noise(im.imu_rng, u.gyro_noise_std_radps);
    f.imu.accel_x_mps2 = truth.accel_x_mps2 + noise(im.imu_rng, u.accel_noise_std_mps2);
    f.imu.accel_y_mps2 = truth.v_mps * truth.omega_radps + noise(im.imu_rng, u.accel_noise_std_mps2);  // centripetal
    f.imu.t_s = t_s;
    f.imu.fresh = true;
  }

  if (due(im.odo_clock)) {
    OdometryReading& r = f.odometry;
    r.X_OB = truth.X_OB_encoders;
    r.v_mps = truth.encoder_v_mps;
    r.omega_radps = truth.encoder_omega_radps;
    r.left_wheel_mps = truth.encoder_left_mps;
    r.right_wheel_mps = truth.encoder_right_mps;
    r.t_s = t_s;
    r.fresh = true;
  }
}

void SensorSuite::sample(const robot::PlatformState& truth, double t_s, SensorFrame& frame) {
  impl_->run(spec_, truth, t_s, frame, false);
}

void SensorSuite::sampleAll(const robot::PlatformState& truth, double t_s, SensorFrame& frame) {
  impl_->run(spec_, truth, t_s, frame, true);
}

void SensorSuite::skipValuesFrom(SensorId sensor, double t_s) {
  Impl& im = *impl_;
  const auto k = static_cast<std::size_t>(sensor.index);
  auto set = [&](std::vector<double>& from, const char* kind) {
    IBIS_CHECK(sensor.index >= 0 && k < from.size(), std::string("skipValuesFrom: no ") + kind + " " +
                                                         std::to_string(sensor.index) + " in the suite");
    from[k] = t_s;
  };
  switch (sensor.kind) {
    case SensorKind::Scanner: im.scan_skip_from_s = t_s; break;
    case SensorKind::Rangefinder: set(im.range_skip_from_s, "rangefinder"); break;
    case SensorKind::Radar: set(im.radar_skip_from_s, "radar"); break;
    case SensorKind::Bumper: set(im.bumper_skip_from_s, "bumper"); break;
    default:
      IBIS_CHECK(false, std::string("skipValuesFrom: not for the ") + toString(sensor.kind) +
                            " (only scanner, rangefinders, radars and bumpers)");
  }
}

void enuToGeodetic(const GeodeticOrigin& origin, const Vec3& p_enu_m, double& latitude_deg,
                   double& longitude_deg, double& height_m) {
  enuToGeodeticWith(enuFrameOf(origin), p_enu_m, latitude_deg, longitude_deg, height_m);
}

Vec3 geodeticToEnu(const GeodeticOrigin& origin, double latitude_deg, double longitude_deg, double height_m) {
  // One fix is converted by the filter and again by the integrity monitor (and MRPT's conversion
  // works in long double): remember the last call. A pure function, so the memo changes no bit.
  struct Call {
    GeodeticOrigin origin;
    double lat, lon, h;
    Vec3 enu;
    bool valid{false};
  };
  thread_local Call last;
  auto same = [](double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; };  // bits: -0 is not +0
  if (last.valid && same(last.lat, latitude_deg) && same(last.lon, longitude_deg) && same(last.h, height_m) &&
      same(last.origin.latitude_deg, origin.latitude_deg) && same(last.origin.longitude_deg, origin.longitude_deg) &&
      same(last.origin.height_m, origin.height_m))
    return last.enu;
  mrpt::math::TPoint3D enu;
  topo::geodeticToENU_WGS84(topo::TGeodeticCoords(latitude_deg, longitude_deg, height_m), enu, toMrpt(origin));
  last = Call{origin, latitude_deg, longitude_deg, height_m, Vec3(enu.x, enu.y, enu.z), true};
  return last.enu;
}

}  // namespace ibis::sensors
