#pragma once
/// The observers a run is measured and recorded by (closed_loop.h). Each owns one concern and
/// writes its share of the RunResult when the run ends:
///   IndexObserver         the study's six indices (what the robot knows: the estimate) and the
///                         minimum clearance (ground truth)
///   ModeObserver          time per behaviour and mode, switches, handovers, e-stop, abort
///   DetectionObserver     failure detection scored against the fault schedule
///   LocalisationObserver  localisation error, handover time and latency, teleoperated distance
///   TimeseriesObserver    timeseries.csv, one row per control step
///   RawlogObserver        an MRPT rawlog of every simulation step's delivered frame
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "ibis/experiment/closed_loop.h"
#include "ibis/faults/detection_scoring.h"
#include "ibis/io/files.h"
#include "ibis/localisation/localisation_metrics.h"
#include "ibis/metrics/indices.h"
#include "ibis/world/contact.h"

namespace ibis::interop {
class RawlogWriter;
}

namespace ibis::experiment {

class IndexObserver final : public LoopObserver {
 public:
  /// failure_t_s: start of the vmax window; t_max_s: the study's Tmax; truth: the indices from
  /// ground truth (distance, speed) instead of the localiser's estimate (IndexSource).
  /// body: the footprint whose clearance is tracked (min_clearance_m).
  IndexObserver(double dt_s, double failure_t_s, double goal_tolerance_m, double t_max_s, const Footprint& body,
                bool truth = false);
  void onAdvance(const LoopView& view) override;
  void onEnd(const LoopView& view, const LoopEndInfo& end, RunResult& result) override;

 private:
  metrics::IndexAccumulator acc_;
  bool truth_;
  double last_goal_distance_m_{0.0};
  double min_clearance_m_;
  world::ClearanceBound clearance_bound_;  ///< skips the poses that cannot lower min_clearance_m_
};

class ModeObserver final : public LoopObserver {
 public:
  void onControl(const LoopView& view, const control::ControllerOutput& out, double t_s, double period_s) override;
  void onEnd(const LoopView& view, const LoopEndInfo& end, RunResult& result) override;

 private:
  std::map<std::string, double> behaviour_time_s_, mode_time_s_;
  control::Mode prev_mode_{control::Mode::Semiautonomy};
  control::Behaviour prev_behaviour_{control::Behaviour::GoToGoalAvoid};
  int switches_{0}, handovers_{0};
  bool emergency_stop_{false}, aborted_{false};
};

class DetectionObserver final : public LoopObserver {
 public:
  DetectionObserver(const std::vector<faults::FaultSpec>& faults, const SensorSuiteSpec& sensors,
                    const faults::DetectorThresholds& thresholds);
  void onControl(const LoopView& view, const control::ControllerOutput& out, double t_s, double period_s) override;
  void onEnd(const LoopView& view, const LoopEndInfo& end, RunResult& result) override;

 private:
  faults::DetectionScorer scorer_;
  std::vector<bool> flags_;  ///< detected rangefinder flags, kept across steps (no allocation per step)
};

class LocalisationObserver final : public LoopObserver {
 public:
  /// first_gps_fault_s: onset of the earliest GPS fault (inf: none), for the handover latency.
  explicit LocalisationObserver(double first_gps_fault_s) : first_gps_fault_s_(first_gps_fault_s) {}
  void onControl(const LoopView& view, const control::ControllerOutput& out, double t_s, double period_s) override;
  void onEnd(const LoopView& view, const LoopEndInfo& end, RunResult& result) override;

 private:
  localisation::LocalisationMetrics metrics_;
  double first_gps_fault_s_;
};

/// The 11 scanner beams of the study's Fig. 4f: L-50, L-40, ..., L+50, as (column label, beam index).
[[nodiscard]] std::vector<std::pair<std::string, int>> figureBeams(const ScannerSpec& scanner);

/// Which columns timeseries.csv holds (docs/outputs.md): `full` every column; `control` the
/// controller's view without the per-sensor ranges and the per-sub-behaviour wheel speeds (about a
/// third of the size); `none` no file.
enum class TimeseriesColumns { none, control, full };
[[nodiscard]] TimeseriesColumns timeseriesColumnsFromString(const std::string& name);  // throws std::invalid_argument
[[nodiscard]] const char* toString(TimeseriesColumns c);

class TimeseriesObserver final : public LoopObserver {
 public:
  /// Writes `path` (atomically: it appears complete when the run ends, or not at all).
  TimeseriesObserver(const std::string& path, const SensorSuiteSpec& sensors,
                     TimeseriesColumns columns = TimeseriesColumns::full);
  void onControl(const LoopView& view, const control::ControllerOutput& out, double t_s, double period_s) override;
  void onEnd(const LoopView& view, const LoopEndInfo& end, RunResult& result) override;

 private:
  io::AtomicFile file_;
  std::vector<std::pair<std::string, int>> beams_;
  bool full_{true};
};

class RawlogObserver final : public LoopObserver {
 public:
  RawlogObserver(const std::string& path, const std::string& comment, const SensorSuiteSpec& sensors);
  ~RawlogObserver() override;
  void onSample(const LoopView& view, double t_s) override;
  void onEnd(const LoopView& view, const LoopEndInfo& end, RunResult& result) override;

 private:
  std::unique_ptr<interop::RawlogWriter> writer_;
  const SensorSuiteSpec& sensors_;
};

}  // namespace ibis::experiment
