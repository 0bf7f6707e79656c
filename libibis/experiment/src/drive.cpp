#include "ibis/experiment/drive.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

#include "ibis/core/sensor_registry.h"
#include "ibis/sim/simulation.h"

namespace ibis::experiment {
namespace {

/// Running min / mean / max.
struct Stat {
  long n{0};
  double sum{0.0}, sum_sq{0.0};
  double min{std::numeric_limits<double>::infinity()};
  double max{-std::numeric_limits<double>::infinity()};
  void add(double v) {
    ++n;
    sum += v;
    sum_sq += v * v;
    min = std::min(min, v);
    max = std::max(max, v);
  }
  [[nodiscard]] double mean() const { return n ? sum / n : 0.0; }
  [[nodiscard]] double rms() const { return n ? std::sqrt(sum_sq / n) : 0.0; }
  [[nodiscard]] double minOr0() const { return n ? min : 0.0; }
  [[nodiscard]] double maxOr0() const { return n ? max : 0.0; }
};

/// What one sensor saw during the drive: its fresh samples, a count of events (echoes, presence,
/// contacts) and up to two running statistics, whose meaning depends on the sensor's kind.
struct Collector {
  long samples{0}, events{0};
  Stat a, b;
};

double fraction(long part, long whole) { return whole ? static_cast<double>(part) / whole : 0.0; }

/// Adds this frame's fresh sample of sensor `s` to `c`.
void observe(const SensorInfo& s, const SensorFrame& f, const robot::PlatformState& truth, const world::World& world,
             const SensorSuiteSpec& spec, Collector& c) {
  const auto k = static_cast<std::size_t>(s.id.index);
  switch (s.id.kind) {
    case SensorKind::Scanner: {
      if (!f.scan.fresh) return;
      int valid = 0;
      double mn = spec.scanner.range_max_m;
      for (std::size_t i = 0; i < f.scan.range_m.size(); ++i)
        if (f.scan.valid[i]) ++valid, mn = std::min(mn, f.scan.range_m[i]);
      c.a.add(static_cast<double>(valid) / std::max<std::size_t>(1, f.scan.range_m.size()));
      c.b.add(mn);
      break;
    }
    case SensorKind::Rangefinder:
      if (!f.ranges[k].fresh) return;
      if (f.ranges[k].echo) ++c.events, c.a.add(f.ranges[k].range_m);
      break;
    case SensorKind::Radar:
      if (!f.radars[k].fresh) return;
      c.events += f.radars[k].presence ? 1 : 0;
      break;
    case SensorKind::Bumper:
      if (!f.bumpers[k].fresh) return;
      c.events += f.bumpers[k].contact ? 1 : 0;
      break;
    case SensorKind::Gps: {
      if (!f.gps.fresh) return;
      const Vec3 enu = sensors::geodeticToEnu(world.origin, f.gps.latitude_deg, f.gps.longitude_deg, f.gps.altitude_m);
      c.a.add((enu.head<2>() - truth.X_WB.transformPoint(Vec2(spec.gps.antenna.x_m, spec.gps.antenna.y_m))).norm());
      break;
    }
    case SensorKind::Compass:
      if (!f.compass.fresh) return;
      c.a.add(rad2deg(wrapAngle(f.compass.yaw_rad - truth.X_WB.yaw_rad)));
      break;
    case SensorKind::Inclinometer:
      if (!f.inclinometer.fresh) return;
      c.a.add(rad2deg(std::hypot(f.inclinometer.roll_rad, f.inclinometer.pitch_rad)));
      break;
    case SensorKind::Imu:
      if (!f.imu.fresh) return;
      c.a.add(rad2deg(f.imu.gyro_z_radps - truth.omega_radps));
      break;
    case SensorKind::Odometry:
      if (!f.odometry.fresh) return;
      break;
  }
  ++c.samples;
}

/// The kind-specific statistics of a collector, in a fixed order.
std::vector<std::pair<std::string, double>> statistics(SensorKind kind, const Collector& c, const Pose2& odometry_W,
                                                       const Pose2& final_pose) {
  switch (kind) {
    case SensorKind::Scanner:
      return {{"valid_beam_fraction", c.a.mean()}, {"min_range_m", c.b.minOr0()}, {"mean_min_range_m", c.b.mean()}};
    case SensorKind::Rangefinder:
      return {{"echo_fraction", fraction(c.events, c.samples)},
              {"min_m", c.a.minOr0()},
              {"mean_m", c.a.mean()},
              {"max_m", c.a.maxOr0()}};
    case SensorKind::Radar: return {{"presence_fraction", fraction(c.events, c.samples)}};
    case SensorKind::Bumper: return {{"contact_samples", static_cast<double>(c.events)}};
    case SensorKind::Gps: return {{"horizontal_error_rms_m", c.a.rms()}, {"horizontal_error_max_m", c.a.maxOr0()}};
    case SensorKind::Compass: return {{"error_rms_deg", c.a.rms()}};
    case SensorKind::Inclinometer: return {{"tilt_mean_deg", c.a.mean()}};
    case SensorKind::Imu: return {{"gyro_error_mean_degps", c.a.mean()}, {"gyro_error_rms_degps", c.a.rms()}};
    case SensorKind::Odometry:
      return {{"final_position_error_m", std::hypot(odometry_W.x_m - final_pose.x_m, odometry_W.y_m - final_pose.y_m)},
              {"final_heading_error_deg", rad2deg(wrapAngle(odometry_W.yaw_rad - final_pose.yaw_rad))}};
  }
  return {};
}

}  // namespace

DriveSummary runDrive(const world::World& world, const sensors::RobotDescription& robot,
                      const CommandFunction& command, double duration_s, double dt_s, std::uint64_t seed) {
  const Rng run_rng = episodeRng(world.name, seed);  // the same streams as a closed-loop run
  sim::Simulation sim(world, robot, world.start, run_rng);
  const SensorSuiteSpec& spec = robot.sensors;
  const SensorRegistry registry(spec);
  std::vector<Collector> seen(registry.all().size());
  auto accumulate = [&] {
    for (std::size_t i = 0; i < seen.size(); ++i)
      observe(registry.all()[i], sim.sensors(), sim.truth(), world, spec, seen[i]);
  };

  double distance_m = 0.0;
  double min_clearance = sim.clearance_m();
  accumulate();
  const long steps = std::lround(duration_s / dt_s);
  for (long k = 0; k < steps; ++k) {
    const Pose2 before = sim.truth().X_WB;
    sim.step(command(sim.time_s()), dt_s);
    distance_m += std::hypot(sim.truth().X_WB.x_m - before.x_m, sim.truth().X_WB.y_m - before.y_m);
    accumulate();
    min_clearance = std::min(min_clearance, sim.clearance_m());
  }

  DriveSummary out;
  out.world_name = world.name;
  out.duration_s = sim.time_s();
  out.distance_m = distance_m;
  out.final_pose = sim.truth().X_WB;
  out.collisions = sim.collisions();
  out.min_clearance_m = min_clearance;
  const Pose2 odometry_W = world.start * sim.sensors().odometry.X_OB;  // O is the start pose
  for (std::size_t i = 0; i < seen.size(); ++i) {
    const SensorInfo& s = registry.all()[i];
    out.sensors.push_back({s.name, toString(s.id.kind), s.rate_hz, seen[i].samples,
                           statistics(s.id.kind, seen[i], odometry_W, out.final_pose)});
  }
  return out;
}

std::string formatDriveSummary(const DriveSummary& s) {
  std::ostringstream os;
  os << std::fixed << std::setprecision(3);
  os << "drive through world '" << s.world_name << "': " << s.duration_s << " s, " << s.distance_m
     << " m driven, final pose (" << s.final_pose.x_m << ", " << s.final_pose.y_m << ", "
     << rad2deg(s.final_pose.yaw_rad) << " deg), collisions " << s.collisions << ", min clearance "
     << s.min_clearance_m << " m\n\n";
  os << std::left << std::setw(16) << "sensor" << std::setw(13) << "kind" << std::right << std::setw(8) << "rate_hz"
     << std::setw(9) << "samples" << "  statistics\n";
  os << std::string(100, '-') << "\n";
  for (const SensorSummary& x : s.sensors) {
    os << std::left << std::setw(16) << x.name << std::setw(13) << x.kind << std::right << std::setw(8)
       << std::setprecision(1) << x.rate_hz << std::setw(9) << x.samples << "  " << std::setprecision(3);
    for (std::size_t i = 0; i < x.stats.size(); ++i) os << (i ? ", " : "") << x.stats[i].first << "=" << x.stats[i].second;
    os << "\n";
  }
  return os.str();
}

}  // namespace ibis::experiment
