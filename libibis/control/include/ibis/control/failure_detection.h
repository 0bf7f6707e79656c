#pragma once
/// Failure detection of the environment sensors (docs/study.md#48-failure-detection), from the delivered readings and
/// the robot's build only (no ground truth, no knowledge of injected faults):
///  (a) type 1: a reading equal to the interface's sentinel (0.01 m) marks the sensor failed; the
///      scanner when at least scanner_sentinel_fraction of its beams read it (fewer sentinel beams
///      are only dropped, as in (c));
///  (b) silence: no new sample for longer than silence_timeout_periods sensor periods plus
///      silence_margin_s marks it failed. The check is armed by the sensor's first sample (a sensor
///      still initialising is not silent), or after startup_timeout_s when that is > 0;
///  (c) type 2: returns outside the envelope the build allows are dropped per sample and do not by
///      themselves flag the sensor: below max(range_min, the range at which the beam leaves the
///      body box), above range_max, or not finite. Optionally latch_after_out_of_envelope
///      consecutive out-of-envelope samples (scanner: samples with at least the sentinel fraction
///      of beams out) flag it too.
/// Detected failures latch; with recovery_valid_samples > 0 a failure clears after that many
/// consecutive valid samples (0: never, as in the study).
/// A new sample is recognised by `fresh` or by a changed `t_s`, so a detector stepped slower than
/// the sensors still sees the latest sample. update() does not allocate after construction.
#include <cmath>
#include <cstdint>
#include <vector>

#include "ibis/control/controller.h"
#include "ibis/control/params.h"
#include "ibis/core/readings.h"
#include "ibis/core/sensor_specs.h"

namespace ibis::control {

enum class FailureCause { None, Sentinel, Silence, OutOfEnvelope };
[[nodiscard]] const char* toString(FailureCause c);

class FailureDetector {
 public:
  FailureDetector(const DetectionParams& params, const SensorSuiteSpec& robot_build);

  /// Reads one delivered frame at control time t_s; returns the latched health flags.
  const SensorHealth& update(const SensorFrame& delivered, double t_s);
  /// Back to the initial state (nothing failed, nothing seen).
  void reset();

  [[nodiscard]] const SensorHealth& health() const { return health_; }
  /// The delivered frame of the last update with the dropped samples removed: a dropped scanner
  /// beam reads range_max with valid = 0; a dropped rangefinder reading has echo = false and
  /// range_max and is also flagged in rangefinderExcluded() (the sub-behaviours must skip it:
  /// "no echo" alone would read as a hole).
  [[nodiscard]] const SensorFrame& filtered() const { return filtered_; }
  /// Per rangefinder: failed (latched) or its current sample dropped. Sub-behaviour 4 skips these.
  [[nodiscard]] const std::vector<bool>& rangefinderExcluded() const { return excluded_; }
  /// Scanner beams dropped from the current sample (sentinel or out of envelope).
  [[nodiscard]] int droppedBeams() const { return dropped_beams_; }
  [[nodiscard]] bool rangefinderDropped(int k) const { return rf_[static_cast<std::size_t>(k)].dropped; }

  [[nodiscard]] FailureCause scannerCause() const { return scan_.cause; }
  [[nodiscard]] FailureCause rangefinderCause(int k) const { return rf_[static_cast<std::size_t>(k)].cause; }
  /// Control time at which the current failure was detected (-1: not failed).
  [[nodiscard]] double scannerFailedAt() const { return scan_.failed_at_s; }
  [[nodiscard]] double rangefinderFailedAt(int k) const { return rf_[static_cast<std::size_t>(k)].failed_at_s; }
  /// Shortest physically possible return: max(range_min, where the ray leaves the body box).
  [[nodiscard]] double scannerEnvelopeMin(int beam) const { return beam_min_m_[static_cast<std::size_t>(beam)]; }
  [[nodiscard]] double rangefinderEnvelopeMin(int k) const { return rf_[static_cast<std::size_t>(k)].envelope_min_m; }
  /// Silence limit of a sensor: silence_timeout_periods / rate + silence_margin_s.
  [[nodiscard]] double scannerSilenceTimeout() const { return scan_.timeout_s; }
  [[nodiscard]] double rangefinderSilenceTimeout(int k) const { return rf_[static_cast<std::size_t>(k)].timeout_s; }

 private:
  struct Channel {
    bool failed{false};
    FailureCause cause{FailureCause::None};
    double failed_at_s{-1.0};
    bool seen{false};            ///< a sample has arrived
    double last_sample_t_s{0.0}; ///< time of the newest sample
    double last_stamp_t_s{-1.0}; ///< its t_s as delivered (to recognise the next one)
    int valid_run{0};            ///< consecutive valid samples (recovery)
    int oob_run{0};              ///< consecutive out-of-envelope samples
    bool dropped{false};         ///< current sample dropped
    double timeout_s{0.0};
    double envelope_min_m{0.0};
    double range_min_m{0.0}, range_max_m{0.0};
  };
  /// True when the reading carries a sample not seen before; records its time.
  bool newSample(Channel& c, bool fresh, double stamp_t_s, double t_s) const;
  void fail(Channel& c, FailureCause cause, double t_s) const;
  /// Counts a valid (vs invalid) sample for recovery and the out-of-envelope latch.
  void sampleVerdict(Channel& c, bool valid, bool out_of_envelope, double t_s) const;
  void checkSilence(Channel& c, double t_s) const;
  [[nodiscard]] bool isSentinel(double r) const { return std::fabs(r - p_.sentinel_m) <= p_.sentinel_tolerance_m; }

  DetectionParams p_;
  SensorSuiteSpec build_;
  SensorHealth health_;
  SensorFrame filtered_;
  std::vector<bool> excluded_;
  std::vector<double> beam_min_m_;
  std::vector<std::uint8_t> beam_dropped_;
  int dropped_beams_{0};
  Channel scan_;
  std::vector<Channel> rf_;
  bool started_{false};
  double start_t_s_{0.0};
};

/// Range along a ray from `origin_B` in unit direction `dir_B` at which it leaves the body box
/// x in [-L/2, L/2], y in [-W/2, W/2], z in [0, H]; 0 when the origin lies outside the box.
[[nodiscard]] double bodyExitRange(const BodySpec& body, const Vec3& origin_B, const Vec3& dir_B);

}  // namespace ibis::control
