#include "ibis/experiment/drive.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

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
};

struct RangeStats {
  long samples{0}, echoes{0};
  Stat range;
};

}  // namespace

DriveSummary runDrive(const world::World& world, const sensors::RobotDescription& robot,
                      const CommandFunction& command, double duration_s, double dt_s, std::uint64_t seed) {
  const Rng run_rng = Rng(seed).child("run/0");
  sim::Simulation sim(world, robot, world.start, run_rng);
  const SensorSuiteSpec& spec = robot.sensors;

  long scan_samples = 0;
  Stat scan_valid_fraction, scan_min_range;
  std::vector<RangeStats> rf(spec.rangefinders.size());
  std::vector<long> radar_samples(spec.radars.size()), radar_presence(spec.radars.size());
  std::vector<long> bumper_samples(spec.bumpers.size()), bumper_contacts(spec.bumpers.size());
  long gps_samples = 0;
  Stat gps_error;
  long compass_samples = 0;
  Stat compass_error;
  long incl_samples = 0;
  Stat incl_abs;
  long imu_samples = 0;
  Stat gyro_error;
  long odo_samples = 0;

  double distance_m = 0.0;
  double min_clearance = std::numeric_limits<double>::infinity();
  auto accumulate = [&](const SensorFrame& f, const robot::PlatformState& truth) {
    if (f.scan.fresh) {
      ++scan_samples;
      int valid = 0;
      double mn = spec.scanner.range_max_m;
      for (std::size_t i = 0; i < f.scan.range_m.size(); ++i) {
        if (f.scan.valid[i]) {
          ++valid;
          mn = std::min(mn, f.scan.range_m[i]);
        }
      }
      scan_valid_fraction.add(static_cast<double>(valid) / std::max<std::size_t>(1, f.scan.range_m.size()));
      scan_min_range.add(mn);
    }
    for (std::size_t k = 0; k < rf.size(); ++k) {
      const RangeReading& r = f.ranges[k];
      if (!r.fresh) continue;
      ++rf[k].samples;
      if (r.echo) {
        ++rf[k].echoes;
        rf[k].range.add(r.range_m);
      }
    }
    for (std::size_t k = 0; k < radar_samples.size(); ++k) {
      if (!f.radars[k].fresh) continue;
      ++radar_samples[k];
      radar_presence[k] += f.radars[k].presence ? 1 : 0;
    }
    for (std::size_t k = 0; k < bumper_samples.size(); ++k) {
      if (!f.bumpers[k].fresh) continue;
      ++bumper_samples[k];
      bumper_contacts[k] += f.bumpers[k].contact ? 1 : 0;
    }
    if (f.gps.fresh) {
      ++gps_samples;
      const Vec3 enu = sensors::geodeticToEnu(world.origin, f.gps.latitude_deg, f.gps.longitude_deg, f.gps.altitude_m);
      const Vec2 antenna_W = truth.X_WB.transformPoint(Vec2(spec.gps.antenna.x_m, spec.gps.antenna.y_m));
      gps_error.add((enu.head<2>() - antenna_W).norm());
    }
    if (f.compass.fresh) {
      ++compass_samples;
      compass_error.add(rad2deg(wrapAngle(f.compass.yaw_rad - truth.X_WB.yaw_rad)));
    }
    if (f.inclinometer.fresh) {
      ++incl_samples;
      incl_abs.add(rad2deg(std::hypot(f.inclinometer.roll_rad, f.inclinometer.pitch_rad)));
    }
    if (f.imu.fresh) {
      ++imu_samples;
      gyro_error.add(rad2deg(f.imu.gyro_z_radps - truth.omega_radps));
    }
    if (f.odometry.fresh) ++odo_samples;
  };

  accumulate(sim.sensors(), sim.truth());
  min_clearance = std::min(min_clearance, sim.clearance_m());
  const long steps = std::lround(duration_s / dt_s);
  for (long k = 0; k < steps; ++k) {
    const Pose2 before = sim.truth().X_WB;
    sim.step(command(sim.time_s()), dt_s);
    distance_m += std::hypot(sim.truth().X_WB.x_m - before.x_m, sim.truth().X_WB.y_m - before.y_m);
    accumulate(sim.sensors(), sim.truth());
    min_clearance = std::min(min_clearance, sim.clearance_m());
  }

  DriveSummary out;
  out.world_name = world.name;
  out.duration_s = sim.time_s();
  out.distance_m = distance_m;
  out.final_pose = sim.truth().X_WB;
  out.collisions = sim.collisions();
  out.min_clearance_m = min_clearance;

  out.sensors.push_back({spec.scanner.name, "scanner", spec.scanner.rate_hz, scan_samples,
                         {{"valid_beam_fraction", scan_valid_fraction.mean()},
                          {"min_range_m", scan_min_range.n ? scan_min_range.min : 0.0},
                          {"mean_min_range_m", scan_min_range.mean()}}});
  for (std::size_t k = 0; k < rf.size(); ++k) {
    const RangeStats& s = rf[k];
    out.sensors.push_back({spec.rangefinders[k].name, "rangefinder", spec.rangefinders[k].rate_hz, s.samples,
                           {{"echo_fraction", s.samples ? static_cast<double>(s.echoes) / s.samples : 0.0},
                            {"min_m", s.range.n ? s.range.min : 0.0},
                            {"mean_m", s.range.mean()},
                            {"max_m", s.range.n ? s.range.max : 0.0}}});
  }
  for (std::size_t k = 0; k < radar_samples.size(); ++k) {
    out.sensors.push_back(
        {spec.radars[k].name, "radar", spec.radars[k].rate_hz, radar_samples[k],
         {{"presence_fraction", radar_samples[k] ? static_cast<double>(radar_presence[k]) / radar_samples[k] : 0.0}}});
  }
  for (std::size_t k = 0; k < bumper_samples.size(); ++k) {
    out.sensors.push_back({spec.bumpers[k].name, "bumper", 0.0, bumper_samples[k],
                           {{"contact_samples", static_cast<double>(bumper_contacts[k])}}});
  }
  out.sensors.push_back({spec.gps.name, "gps", spec.gps.rate_hz, gps_samples,
                         {{"horizontal_error_rms_m", gps_error.rms()}, {"horizontal_error_max_m", gps_error.n ? gps_error.max : 0.0}}});
  out.sensors.push_back({spec.compass.name, "compass", spec.compass.rate_hz, compass_samples,
                         {{"error_rms_deg", compass_error.rms()}}});
  out.sensors.push_back({spec.inclinometer.name, "inclinometer", spec.inclinometer.rate_hz, incl_samples,
                         {{"tilt_mean_deg", incl_abs.mean()}}});
  out.sensors.push_back({spec.imu.name, "imu", spec.imu.rate_hz, imu_samples,
                         {{"gyro_error_mean_degps", gyro_error.mean()}, {"gyro_error_rms_degps", gyro_error.rms()}}});
  const Pose2& odo = sim.sensors().odometry.X_OB;
  const Pose2 odo_W = world.start * odo;  // O is the start pose
  out.sensors.push_back({spec.odometry.name, "odometry", spec.odometry.rate_hz, odo_samples,
                         {{"final_position_error_m", std::hypot(odo_W.x_m - out.final_pose.x_m, odo_W.y_m - out.final_pose.y_m)},
                          {"final_heading_error_deg", rad2deg(wrapAngle(odo_W.yaw_rad - out.final_pose.yaw_rad))}}});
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
