#pragma once
/// Streaming writer of observations-only rawlogs (MRPT "format #2": a gz-compressed sequence of
/// serialized CObservation objects, led by a CObservationComment). Readable with
/// mrpt::obs::CRawlog::loadFromRawLogFile or the streaming getActionObservationPairOrObservation.
#include <cstddef>
#include <memory>
#include <string>

#include "ibis/core/geometry.h"
#include "ibis/core/readings.h"
#include "ibis/core/sensor_specs.h"
#include "ibis/interop/observations.h"

namespace ibis::interop {

/// Label of the step record writeFrame() appends to every frame: a CObservationRawDAQ whose
/// CNTRIN_double holds [step time t_s, the frame's clock, the sample time of each observation of
/// the frame in order] and whose AIN_double holds, in the same order, the double-precision values
/// the stock classes store rounded (scan ranges, rangefinder ranges, odometry x, y, yaw). Other
/// MRPT programs ignore it; `ibis replay` reads it to reproduce the run exactly.
inline constexpr const char* kStepRecordLabel = "ibis_step";

class RawlogWriter {
 public:
  /// Writes to a temporary name beside `path` (io::AtomicPath) and the comment. io::OutputError when
  /// it cannot; a failed write is an OutputError too.
  RawlogWriter(const std::string& path, const std::string& comment);
  ~RawlogWriter();
  RawlogWriter(const RawlogWriter&) = delete;
  RawlogWriter& operator=(const RawlogWriter&) = delete;

  void write(const ObservationPtr& obs);
  /// Writes the readings of `frame` that are fresh (scan, one CObservationRange for the fresh
  /// rangefinders (sensorID = index in spec.rangefinders), radars, bumpers, GPS, compass, inclinometer, IMU, odometry) and the
  /// ground-truth pose (label "GT_POSE") at t_s, then the step record (kStepRecordLabel).
  void writeFrame(const SensorFrame& frame, const SensorSuiteSpec& spec, const Pose2& X_WB_truth, double t_s);
  /// Observations written so far (the leading comment not counted).
  [[nodiscard]] std::size_t count() const { return count_; }
  /// Flushes and closes the file, checks that it is complete and renames it to `path`
  /// (io::OutputError when it cannot). The destructor does the same when no exception is in flight
  /// (and only prints a failure), and drops the partial file when one is.
  void close();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::size_t count_{0};
};

}  // namespace ibis::interop
