#pragma once
/// Scores the controller's failure detection against the injected faults (ground truth), per run.
/// Fed once per control step with the flags the controller used (ControllerOutput::health or
/// IbisController::health()); the truth comes from the fault schedule itself.
///
/// Only the environment sensors are monitored (scanner, rangefinders: docs/study.md#48-failure-detection). Each fault
/// is classified up front:
///  - detectable: comm_error (a scanner comm_error only when it covers at least the sentinel
///    fraction of the beams), off / intermittent dropouts / slow gaps longer than the silence limit;
///  - undetectable by design: the type-2 faults (stuck, noise, bias, scale, max_range_glitch,
///    spurious), delayed, slow with gaps below the silence limit, a scanner comm_error on fewer beams;
///  - too short: a detectable type whose silence (or whole duration) is below the limit;
///  - unmonitored: faults on radars, bumpers, GPS, compass, IMU (not the detector's job).
/// A detectable fault is detected at the first step in [onset_s, end_s + silence limit] at which its
/// sensor is flagged (latency = that step - onset_s), else missed. A false alarm is a sensor's flag
/// rising while no fault of any type is in force on that sensor.
#include <limits>
#include <string>
#include <vector>

#include "ibis/core/sensor_specs.h"
#include "ibis/faults/fault_spec.h"

namespace ibis::faults {

/// The detector settings that decide detectability (copy them from control::DetectionParams).
struct DetectorThresholds {
  double silence_timeout_periods{5.0};
  double silence_margin_s{0.02};
  double scanner_sentinel_fraction{0.5};
};

enum class Detectability { Detectable, UndetectableByDesign, TooShort, Unmonitored };
[[nodiscard]] const char* toString(Detectability d);

[[nodiscard]] Detectability detectability(const FaultSpec& f, const SensorSuiteSpec& sensors,
                                          const DetectorThresholds& thresholds);

struct FaultScore {
  std::size_t fault{0};
  std::string sensor;
  FaultType type{FaultType::CommError};
  Detectability detectability{Detectability::Detectable};
  bool injected{false};      ///< its onset came within the run
  bool flagged{false};       ///< its sensor was flagged within its window (whatever its class)
  double flagged_at_s{-1.0};
  double latency_s{std::numeric_limits<double>::quiet_NaN()};  ///< flagged_at_s - onset_s
};

struct FalseAlarm {
  std::string sensor;
  double t_s{0.0};
};

/// Per run. Counts cover injected faults only.
struct DetectionScore {
  std::vector<FaultScore> faults;      ///< one per scheduled fault
  int faults_injected{0};
  int detectable{0};
  int detected{0};                     ///< detectable and flagged in time
  int missed{0};                       ///< detectable, never flagged in time
  int undetectable_by_design{0};
  int undetectable_flagged{0};         ///< not detectable (by design / too short) but flagged anyway
  int too_short{0};
  int unmonitored{0};
  int false_alarms{0};
  std::vector<FalseAlarm> false_alarm_events;
  std::vector<double> latencies_s;     ///< of the detected faults, schedule order
  double latency_mean_s{std::numeric_limits<double>::quiet_NaN()};
  double latency_max_s{std::numeric_limits<double>::quiet_NaN()};
};

class DetectionScorer {
 public:
  DetectionScorer(std::vector<FaultSpec> faults, const SensorSuiteSpec& sensors, const DetectorThresholds& thresholds);

  /// One control step: the flags in force at t_s (rangefinder_flagged in robot-file order; shorter
  /// vectors read as "not flagged"). Does not allocate except to record a false alarm.
  void step(double t_s, bool scanner_flagged, const std::vector<bool>& rangefinder_flagged);
  [[nodiscard]] DetectionScore finish() const;

 private:
  /// Monitored sensor slot: 0 = scanner, 1 + k = rangefinder k; -1 = not monitored.
  [[nodiscard]] int slotOf(const FaultSpec& f) const;

  std::vector<FaultSpec> faults_;
  std::vector<int> slot_;
  std::vector<double> window_end_s_;
  std::vector<double> slot_timeout_s_;
  std::vector<std::string> slot_name_;
  std::vector<bool> prev_flag_;
  DetectionScore score_;
  bool any_step_{false};
  double last_t_s_{0.0};
};

}  // namespace ibis::faults
