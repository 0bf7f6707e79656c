#pragma once
/// Open-loop replay of a recorded log through the IBIS controller: the recorded frames (after
/// the optional fault schedule: faults::FaultInjector between the recorded and the delivered
/// frame) feed the localiser and the controller exactly as the closed loop's simulator does
/// (experiment/closed_loop.h); the commands are computed, recorded and not applied. Observers
/// (experiment/observers.h: time series, modes, detection scoring, localisation metrics) see the
/// replay through experiment::LoopView.
///   pose    the GPS/INS EKF on the recorded GPS/IMU/odometry when the log has GPS or an IMU,
///           odometry alone otherwise (a recorded ground truth only scores); a GPS-only log runs
///           the localisation and the GPS integrity monitor without the controller.
///   timing  control steps at the controller's rate from the log's start (an experiment's:
///           every control_every physics steps); a control step sees every frame up to its time.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "ibis/control/controller.h"
#include "ibis/experiment/experiment_spec.h"
#include "ibis/experiment/runner.h"
#include "ibis/replay/recorded_log.h"

namespace ibis::replay {

struct ReplaySetup {
  experiment::ExperimentSpec spec;  ///< robot, controller, localisation, operator; start, goal, dt when from_experiment
  bool from_experiment{false};      ///< spec is an experiment file: its dt and control grid are the log's
  std::optional<Vec2> goal;         ///< --goal, or the experiment's (else the last logged pose)
  std::string goal_source;
  std::vector<faults::FaultSpec> injected;  ///< --faults (times from the log's start)
  std::vector<faults::FaultSpec> recorded;  ///< an experiment's faults: in the recording already (scored only)
  std::uint64_t seed{1};
};

/// One control step's command.
struct CommandSample {
  double t_s{0.0};
  WheelSpeeds command;
  control::Behaviour behaviour{control::Behaviour::GoToGoalAvoid};
  control::Mode mode{control::Mode::Semiautonomy};
};

struct ReplayPass {
  experiment::RunResult result;  ///< what the observers wrote (modes, detection, localisation)
  std::vector<CommandSample> commands;
  std::string pose_source;       ///< "gps_ins_ekf", "odometry", "none"
  bool controller{true};         ///< false: GPS-only log
  Vec2 goal{0.0, 0.0};
  std::string goal_source;
  double goal_reached_s{-1.0};
  std::string fault_ledger_csv;
};

struct Divergence {
  double rms_mps{0.0}, max_mps{0.0};
  std::optional<double> first_s;       ///< first step where a wheel command differs by > threshold
  double behaviour_mismatch_fraction{0.0};
};
inline constexpr double kDivergenceThreshold_mps = 0.05;

/// The controller file given to a replay (or the defaults), the robot, and no world.
[[nodiscard]] ReplaySetup setupFromFiles(const std::string& robot_file, const std::string& controller_file);
/// An experiment's robot, controller, start, goal, dt, localisation and operator.
[[nodiscard]] ReplaySetup setupFromExperiment(const std::string& experiment_file);
/// Reads a `faults:` file (the experiment vocabulary) against the robot; a fault on a sensor the
/// log does not carry is a ConfigError at the fault's line.
[[nodiscard]] std::vector<faults::FaultSpec> loadFaultFile(const std::string& path, const SensorSuiteSpec& sensors,
                                                           const RecordedLog& log);

/// One pass over the log; with_faults: inject setup.injected. timeseries_path: "" for none.
[[nodiscard]] ReplayPass runReplay(const RecordedLog& log, const ReplaySetup& setup, bool with_faults,
                                   const std::string& timeseries_path = "");
/// Wheel-command divergence of `faulted` from `nominal`, step by step.
[[nodiscard]] Divergence divergence(const std::vector<CommandSample>& nominal, const std::vector<CommandSample>& faulted);

/// Environmental sensors logged at less than half the robot file's rate (the failure detection
/// judges silence by that rate): one message each.
[[nodiscard]] std::vector<std::string> rateWarnings(const RecordedLog& log, const SensorSuiteSpec& sensors);

/// summary.json of a replay (nominal pass; the faulted pass and its divergence when given).
[[nodiscard]] std::string replaySummaryJson(const RecordedLog& log, const ReplaySetup& setup, const ReplayPass& nominal,
                                            const ReplayPass* faulted, const Divergence* div);

}  // namespace ibis::replay
