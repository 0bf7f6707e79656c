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
/// The robot as a robot file (docs: each key's doc line as a comment). The sensor lists are
/// written one sensor a line.
[[nodiscard]] std::string toYaml(const RobotDescription& d, bool docs = true);
/// The reference of every key of a robot file (docs/parameters.md).
[[nodiscard]] std::string robotMarkdown();
/// The IBIS robot: experiments/robots/ibis.yaml, built into the library (`ibis defaults robot`).
[[nodiscard]] RobotDescription defaultRobot();

}  // namespace ibis::sensors
