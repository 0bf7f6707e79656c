#pragma once
/// Which rawlog observations feed which sensor of the robot file. A label map file:
///
///   # binds the sensors of a robot file to the observations of a rawlog
///   robot: ../robots/pioneer.yaml            # optional: lets `ibis validate` check the names
///   bindings:
///     scanner: {label: LASER_SCAN}           # by sensorLabel (class: the kind's default)
///     odometry: {class: CActionRobotMovement2D}   # by class alone: every observation of it
///     FC: {label: SONARS, sensor_id: 3}      # CObservationRange measurement with sensorID 3
///     ground_truth: {class: CObservationRobotPose}  # scoring only (reserved name)
///
/// Each binding gives a label and/or a class (one of those of the sensor's kind, below); a
/// sensor bound by class alone takes every observation of that class (many datasets leave the
/// labels empty). `sensor_id` picks a CObservationRange measurement (by sensorID) or a
/// CObservationRawDAQ digital input (DIN index); without it the first one is used. Sensors not
/// listed are not bound. Without a label map, every sensor is bound by ibis's own labels (what
/// `ibis run --rawlog` writes).
///   kind          classes
///   scanner       CObservation2DRangeScan
///   rangefinder   CObservationRange
///   radar, bumper CObservationRawDAQ
///   gps           CObservationGPS (its GGA message)
///   compass, inclinometer, imu   CObservationIMU (IMU_YAW; IMU_ROLL/PITCH; IMU_WZ, IMU_X/Y_ACC)
///   odometry      CObservationOdometry, CActionRobotMovement2D (sensory-frame logs)
///   ground_truth  CObservationRobotPose
#include <optional>
#include <string>
#include <vector>

#include "ibis/core/error.h"
#include "ibis/core/sensor_registry.h"
#include "ibis/core/sensor_specs.h"

namespace ibis::replay {

/// The binding name of the recorded ground truth.
inline constexpr const char* kGroundTruth = "ground_truth";

struct Binding {
  std::string sensor;            ///< robot sensor name, or kGroundTruth
  SensorId id;                   ///< meaningless for the ground truth
  bool ground_truth{false};
  std::string label;             ///< empty: any label
  std::string class_name;        ///< MRPT class name
  std::optional<int> channel;    ///< sensor_id: measurement sensorID / DIN index
  Where where;
};

struct LabelMap {
  std::string source;            ///< file, or "ibis labels" for the default
  std::vector<Binding> bindings;
};

/// The classes a kind accepts (first: the default).
[[nodiscard]] const std::vector<std::string>& classesOf(SensorKind kind);

/// Every sensor of the robot by its ibis label (what RawlogWriter writes).
[[nodiscard]] LabelMap defaultLabelMap(const SensorSuiteSpec& sensors);
/// Loads and validates a label map against the robot's sensors: ConfigError "file:line:
/// bindings.NAME: ..." for unknown sensors (the known ones listed), classes that do not fit the
/// kind, neither label nor class, bad sensor_id, unknown keys.
[[nodiscard]] LabelMap loadLabelMap(const std::string& path, const SensorSuiteSpec& sensors);
/// Only the structure (for `ibis validate` of a map that names no robot).
[[nodiscard]] std::size_t checkLabelMapSyntax(const std::string& path);

}  // namespace ibis::replay
