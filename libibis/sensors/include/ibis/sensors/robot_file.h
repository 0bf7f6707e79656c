#pragma once
/// The robot file (experiments/robots/*.yaml): platform parameters and the sensor suite.
#include <string>

#include "ibis/core/sensor_specs.h"
#include "ibis/robot/platform.h"

namespace ibis::io {
class Node;
}

namespace ibis::sensors {

struct RobotDescription {
  std::string name{"ibis"};
  std::string source_file;
  robot::PlatformParams platform;
  SensorSuiteSpec sensors;
};

/// Loads and validates a robot file; ConfigError on any bad key or value (sensors out of their
/// physical ranges, duplicate sensor names, mounts outside the body envelope, ...).
[[nodiscard]] RobotDescription loadRobot(const std::string& path);
[[nodiscard]] RobotDescription parseRobot(const io::Node& root);

}  // namespace ibis::sensors
