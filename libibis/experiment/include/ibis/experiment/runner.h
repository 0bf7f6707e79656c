#pragma once
/// The closed loop of one run: simulator -> sensors -> IBIS navigator (an MRPT CWaypointsNavigator
/// driving the simulator through a CRobot2NavInterface) -> wheel commands -> simulator, at a fixed
/// step, with the controller and every sensor at their own rates, until the goal is reached
/// (e <= 0.5 m) or Tmax. Scored with the study's indices (metrics::computeIndices).
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "ibis/experiment/experiment_spec.h"
#include "ibis/experiment/observers.h"
#include "ibis/faults/detection_scoring.h"
#include "ibis/metrics/indices.h"

namespace ibis::experiment {

struct RunOutputs {
  std::string dir;          ///< where summary.json, timeseries.csv, provenance.json go; empty = no files
  std::string rawlog_file;  ///< MRPT rawlog (observations only); empty = none
  std::string navlog_file;  ///< MRPT navlog (CLogFileRecord per control step); empty = none
  std::string command_line; ///< recorded in provenance.json
  TimeseriesColumns timeseries{TimeseriesColumns::full};  ///< timeseries.csv in `dir` (none: not written)
};

struct RunResult {
  std::string name;
  std::string controller{"ibis"};  ///< ibis, path_tracker(<planner>), mrpt_reactive
  bool plan_found{true};           ///< path_tracker: a path was planned
  double plan_length_m{std::numeric_limits<double>::quiet_NaN()};
  std::uint64_t seed{0};
  metrics::QualityIndices indices;
  int collisions{0};
  double min_clearance_m{0.0};
  double duration_s{0.0};          ///< simulated time at the end of the run
  double final_goal_distance_m{0.0};
  std::map<std::string, double> behaviour_time_s;  ///< time spent in each composite behaviour
  std::map<std::string, double> mode_time_s;       ///< time spent in each mode
  int behaviour_switches{0};
  int handovers{0};                ///< switches from semiautonomy to teleoperation
  bool emergency_stop{false};
  /// Time of the latched emergency stop at which the simulation stopped (NaN: ran to the end).
  double stopped_at_s{std::numeric_limits<double>::quiet_NaN()};
  bool aborted{false};
  long control_steps{0};
  faults::DetectionScore detection;  ///< failure detection against the injected faults
  double loc_rmse_m{0.0};            ///< localisation error of the estimate against ground truth
  double loc_max_error_m{0.0};
  double handover_t_s{0.0};          ///< first handover to teleoperation (NaN: none)
  double handover_latency_s{0.0};    ///< handover time minus the first GPS fault onset (NaN: n/a)
  std::string handover_reason;
  double teleop_distance_m{0.0};     ///< ground-truth distance driven under teleoperation
  double teleop_time_s{0.0};
  /// RunChecks (summary.json keys only when the experiment has `checks:`).
  bool checks{false};
  std::string end;  ///< how the run ended: goal_reached, time_up, stopped_at_rest, fell, out_of_bounds, stuck
  bool fell{false};
  bool out_of_bounds{false};
  bool stuck{false};
};

/// Runs one run of `spec`. Deterministic: the same (spec, run) gives the same bytes in every file.
[[nodiscard]] RunResult runOne(const ExperimentSpec& spec, const RunSpec& run, const RunOutputs& outputs);

/// summary.json content for a result (stable key order; infinite values as null).
[[nodiscard]] std::string summaryJson(const RunResult& result);

/// The console table: one row per run with the six indices and the safety figures, and when the
/// experiment has a reference, a row with the reference values and the relative differences.
[[nodiscard]] std::string formatResultsTable(const ExperimentSpec& spec, const std::vector<RunResult>& results);

}  // namespace ibis::experiment
