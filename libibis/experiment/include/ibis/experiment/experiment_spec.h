#pragma once
/// An experiment file (experiments/**/*.yaml): a world, a robot, the controller parameters, the
/// scenario (start, goal, Tmax), the loop timing, the operator, and one or more runs (seeds).
///
///   name: sim1
///   world: ../../maps/paper.yaml          # paths are relative to this file
///   robot: ../robots/ibis.yaml
///   controller: ../controllers/ibis_default.yaml   # a file, or an inline map of parameters
///   start: {x_m: 0, y_m: 0, yaw_deg: 0}    # optional: default from the world
///   goal: {x_m: 25.5, y_m: 0}              # optional: default from the world
///   t_max_s: 100                           # the study's Tmax
///   dt_s: 0.01                             # simulation step (physics; sensors and controller run at their own rates)
///   faults: [{sensor: FR, type: comm_error, onset_s: 1.0}]   # optional, for every run (ibis/faults/fault_spec.h)
///   localisation: {mode: ekf}             # ekf (default: GPS/INS EKF) | ideal (ground truth), see localisation/gps_ins_ekf.h
///   indices: {source: estimate}           # estimate (default) | truth: the signals of the six indices (IndexSource)
///   baseline: {type: path_tracker, planner: optimum}   # optional: drive a baseline instead of IBIS
///   operator: {start_mode: semiautonomy, model: script, teleop_file: drive.csv, abort_t_s: 60}   # all optional
///   reference: {source: "Table 1", E_m2s: 8533, S_mps: 0.284, s_m: 28.2, T_s: 38.8, vmax_mps: 1.34, vmean_mps: 0.726}
///   checks: {fall_fraction: 0.25, bounds: true, stuck_time_s: 30, stuck_progress_m: 0.25}   # optional (RunChecks)
///   runs: [{name: sim1, seed: 1, reference: {...}}]    # a run may carry its own reference
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "ibis/control/params.h"
#include "ibis/faults/fault_spec.h"
#include "ibis/io/yaml.h"
#include "ibis/localisation/gps_ins_ekf.h"
#include "ibis/teleop/operator_model.h"
#include "ibis/sensors/robot_file.h"
#include "ibis/world/world.h"

namespace ibis::experiment {

/// Index values a run is compared against (e.g. the study's Table 1).
struct ReferenceIndices {
  std::string source;
  /// `fitted: true`: the controller's gains were calibrated to this reference, so the run's
  /// difference to it measures the fit, not a prediction (the console table says so).
  bool fitted{false};
  std::map<std::string, double> values;  ///< keys as in summary.json: E_m2s, S_mps, s_m, T_s, vmax_mps, vmean_mps
};

struct RunSpec {
  std::string name;
  std::uint64_t seed{1};
  std::optional<ReferenceIndices> reference;  ///< run-level, else the experiment's
  std::vector<faults::FaultSpec> faults;      ///< the experiment's faults followed by the run's own
};

/// The operator: who drives in teleoperation (after a GPS handover, or from the start), and
/// whether they abort the run at a scripted time.
struct OperatorSpec {
  std::string start_mode{"semiautonomy"};  ///< semiautonomy | teleoperation
  teleop::OperatorModelSpec model;   ///< stop (default) | script (teleop_file) | drive_on
  std::optional<double> abort_t_s;         ///< the operator aborts the run at this time
};

/// Which controller drives the robot: the IBIS algorithm (default) or a baseline.
struct BaselineSpec {
  std::string type{"ibis"};        ///< ibis | path_tracker | mrpt_reactive
  std::string planner{"optimum"};  ///< path_tracker: optimum (exact shortest path) | rrtstar | informed_rrtstar | prmstar | bitstar
  double margin_m{0.1};            ///< path_tracker: clearance margin on top of the footprint's half-diagonal
  double plan_time_s{0.5};         ///< path_tracker with an OMPL planner: time budget
  std::uint64_t plan_iterations{0};  ///< ... or an iteration budget (reproducible); 0 = use the time
  std::string mrpt_config_file;    ///< mrpt_reactive: the .ini (default experiments/baselines/reactive2d-ibis.ini)
  double mrpt_yaw_rate_max_degps{60.0};
  [[nodiscard]] std::string label() const {
    return type == "path_tracker" ? "path_tracker(" + planner + ")" : type;
  }
};

/// Which signals the study's indices are computed from. The study speaks of the robot's distance
/// to the goal and its speed; ibis offers both readings of that:
///  - estimate: what the robot knows (the localiser's pose and speed), as its controller sees them;
///  - truth: the simulated robot's real distance and speed (ground truth).
/// The run ends at the goal by the same signal (the controller always stops by its own estimate).
enum class IndexSource { Estimate, Truth };
[[nodiscard]] const char* toString(IndexSource s);

/// Run-ending physics checks (`checks:`). Without the key none is made (the shipped experiments
/// predate them and keep their results and summary.json bytes); with it, every field has the
/// default below and summary.json gains the keys end, fell, out_of_bounds and stuck.
///  - fall: the share of the footprint over holes reaches fall_fraction (0 < f <= 1): the robot
///    tips into the pit; the run ends, not reached.
///  - bounds: a footprint corner leaves the world's bounds: the run ends as a failure.
///  - stuck: the ground-truth distance to the goal has not improved by stuck_progress_m on its best
///    for stuck_time_s (0 = never): the run ends as "stuck" instead of idling to Tmax.
struct RunChecks {
  bool enabled{false};
  double fall_fraction{0.25};
  bool bounds{true};
  double stuck_time_s{30.0};
  double stuck_progress_m{0.25};
};

struct ExperimentSpec {
  std::string name;
  std::string source_file;
  std::string world_file, robot_file, controller_file;
  world::World world;
  sensors::RobotDescription robot;
  control::ControllerParams controller;
  Pose2 start;
  Vec2 goal_m{0.0, 0.0};
  double t_max_s{100.0};
  double dt_s{0.01};
  /// Start of the vmax window (the study's t0). Unset: the earliest fault onset of the run, 0 without one.
  std::optional<double> failure_t_s;
  std::vector<faults::FaultSpec> faults;  ///< `faults:` of the experiment (every run gets them)
  OperatorSpec op;
  localisation::LocalisationParams localisation;
  IndexSource index_source{IndexSource::Estimate};  ///< `indices: {source: estimate | truth}`
  BaselineSpec baseline;
  std::optional<ReferenceIndices> reference;
  RunChecks checks;
  std::vector<RunSpec> runs;
};

/// Parses a `checks:` map (RunChecks; enabled = true).
[[nodiscard]] RunChecks parseRunChecks(const io::Node& node);

/// Limits of an experiment beyond the per-key ranges (README "Robustness").
struct ExperimentLimits {
  /// t_max_s / dt_s: 1e7 steps is 28 h of simulated time at 10 ms, a few GB of nothing useful beyond.
  static constexpr double kMaxSteps = 1.0e7;
};

/// Loads and validates an experiment file and everything it names (world, robot, controller,
/// teleop script). ConfigError with file:line: key on any problem, including the cross-field checks:
/// every fault starts before t_max_s; the goal lies farther than the goal tolerance from the start;
/// the robot's footprint (platform length x width at the start pose) is clear of every obstacle and
/// inside the world bounds; t_max_s / dt_s is at most ExperimentLimits::kMaxSteps; dt_s is no
/// longer than the control period and every sensor period; names are usable as folder names.
[[nodiscard]] ExperimentSpec loadExperiment(const std::string& path);

/// Why the robot cannot start at start in `world` (its footprint overlaps an obstacle, named, or
/// leaves the bounds), or "" when it can. loadExperiment uses it; sweeps can check each world with it.
[[nodiscard]] std::string startFootprintProblem(const world::World& world, const sensors::RobotDescription& robot,
                                                const Pose2& start);

}  // namespace ibis::experiment
