#pragma once
/// A rawlog read into the robot's sensor readings: the observations bound by a label map
/// (label_map.h) become SensorFrame updates, grouped into steps (one frame each). Steps:
///  - a log written by `ibis run --rawlog` carries one `ibis_step` record per simulation step
///    (RawlogWriter): the steps are the loop's steps, with its exact times and full-precision
///    values, so a replay reproduces the closed loop;
///  - any other log: consecutive observations whose time stamps agree within 1 us form a step.
/// Times are relative to the log's first time stamp. Odometry from a sensory-frame log's
/// CActionRobotMovement2D is the running sum of its pose increments. Classes the robot does not
/// use are skipped and counted; observations of a used class that no binding takes are counted
/// by class and label (what a label map could bind).
#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "ibis/core/geometry.h"
#include "ibis/core/readings.h"
#include "ibis/core/sensor_specs.h"
#include "ibis/interop/rawlog_writer.h"
#include "ibis/replay/label_map.h"
#include "ibis/replay/rawlog_reader.h"

namespace ibis::replay {

/// The label of the exact step record RawlogWriter appends to each frame.
using interop::kStepRecordLabel;

using Reading = std::variant<ScanReading, RangeReading, RadarReading, BumperReading, GpsReading, CompassReading,
                             InclinometerReading, ImuReading, OdometryReading>;

struct Update {
  SensorId id;
  Reading reading;  ///< t_s set, fresh = true
};

struct LogStep {
  double t_s{0.0};        ///< step time (ibis logs: the loop's k * dt)
  double frame_t_s{0.0};  ///< the frame's clock (ibis logs: the simulator's; else t_s)
  std::vector<Update> updates;
  std::optional<Pose2> truth;  ///< recorded ground truth (scoring only)
  std::size_t entry{0};        ///< rawlog entry of the step's first observation
};

struct RecordedLog {
  std::string path;
  std::string label_source;
  std::vector<LogStep> steps;
  std::size_t entries{0};
  std::string format;            ///< "observations", "sensory frames" or "mixed"
  bool exact{false};             ///< ibis step records: exact times and values
  double t0_unix_s{0.0};         ///< first time stamp
  double duration_s{0.0};        ///< last minus first time stamp
  bool synthetic_time{false};    ///< the log has no time stamps: 0.1 s per entry assumed
  std::vector<long> matched;     ///< per sensor, SensorRegistry::all() order
  long truth_matched{0};
  double scan_coverage{0.0};     ///< mean fraction of the model's beams covered by the recorded scans
  int scan_beams_recorded{0};    ///< beams of the (last) recorded scan
  std::map<std::string, long> skipped;    ///< class -> entries/observations not used by the robot
  std::map<std::string, long> unmatched;  ///< "class 'label'" -> observations no binding took
  std::map<std::string, long> found;      ///< "class 'label'" -> every observation in the log
  ReadEnd end{ReadEnd::Complete};
  std::string end_message;
  std::optional<GpsReading> first_fix;    ///< first valid GGA (the geodetic origin of a foreign log)
};

/// Reads the whole log. The reader's early end is recorded (end, end_message), not thrown,
/// except when nothing at all could be read (failUnreadable: exit 2).
[[nodiscard]] RecordedLog readRecordedLog(const std::string& path, const SensorSuiteSpec& sensors,
                                          const LabelMap& labels);

/// Observations matched for one sensor.
[[nodiscard]] long matchedCount(const RecordedLog& log, const SensorSuiteSpec& sensors, SensorId id);

/// Writes `update` into `frame` (the sensor's reading, fresh).
void applyUpdate(const Update& update, SensorFrame& frame);

}  // namespace ibis::replay
