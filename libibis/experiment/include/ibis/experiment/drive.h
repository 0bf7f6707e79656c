#pragma once
/// A scripted drive: the platform follows a wheel-command function of time through a world for a
/// fixed duration while every sensor runs; the result is a per-sensor summary (what each sensor
/// saw, how often, how far from the truth). This is `ibis drive`, the sanity check of the
/// simulator core before any controller is involved.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "ibis/robot/platform.h"
#include "ibis/sensors/robot_file.h"
#include "ibis/world/world.h"

namespace ibis::experiment {

struct SensorSummary {
  std::string name;
  std::string kind;    ///< scanner, rangefinder, radar, bumper, gps, compass, inclinometer, imu, odometry
  double rate_hz{0.0};
  long samples{0};
  /// Kind-specific statistics, in a fixed order, e.g. {"echo_fraction", 0.93}.
  std::vector<std::pair<std::string, double>> stats;
};

struct DriveSummary {
  std::string world_name;
  double duration_s{0.0};
  double distance_m{0.0};  ///< ground-truth path length
  Pose2 final_pose;
  int collisions{0};
  double min_clearance_m{0.0};
  std::vector<SensorSummary> sensors;
};

using CommandFunction = std::function<WheelSpeeds(double t_s)>;

[[nodiscard]] DriveSummary runDrive(const world::World& world, const sensors::RobotDescription& robot,
                                    const CommandFunction& command, double duration_s, double dt_s,
                                    std::uint64_t seed);

/// The summary as an aligned text table.
[[nodiscard]] std::string formatDriveSummary(const DriveSummary& summary);

}  // namespace ibis::experiment
