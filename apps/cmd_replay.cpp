// ibis replay LOG.rawlog --robot R.yaml [--controller C.yaml] [--labels MAP.yaml] [--goal X,Y | --experiment EXP.yaml]
//             [--faults F.yaml] [--seed N] [--out DIR] [--allow-truncated]
#include <filesystem>
#include <iostream>

#include "commands.h"
#include "ibis/io/files.h"
#include "ibis/replay/replay.h"

namespace ibis::apps {
namespace {

struct ReplayArgs {
  std::string log, robot, controller, labels, experiment, faults, out;
  std::vector<double> goal;
  std::optional<std::uint64_t> seed;
  bool allow_truncated{false};
};

/// Exit 2 when no observation of the log feeds any sensor: what the log has, to bind by a label map.
void requireSomeMatch(const replay::RecordedLog& log, const std::string& robot) {
  long matched = log.truth_matched;
  for (long m : log.matched) matched += m;
  if (matched > 0) return;
  std::string found;
  for (const auto& [what, n] : log.found) found += "\n  " + what + ": " + std::to_string(n);
  throw ConfigError(Where{log.path, 0, ""}, "no observation matches a sensor of " + robot + " (labels: " +
                                                log.label_source + "); the log has (class 'label': count):" +
                                                (found.empty() ? std::string(" nothing") : found) +
                                                "\nbind them with --labels MAP.yaml (see README, Rawlog replay)");
}

int runReplayCommand(const ReplayArgs& a) {
  replay::ReplaySetup setup = a.experiment.empty() ? replay::setupFromFiles(a.robot, a.controller)
                                                   : replay::setupFromExperiment(a.experiment);
  if (!a.experiment.empty() && !a.robot.empty()) setup.spec.robot = sensors::loadRobot(a.robot);
  if (!a.experiment.empty() && !a.controller.empty()) setup.spec.controller = control::loadControllerParams(a.controller);
  if (a.goal.size() == 2) {
    setup.goal = Vec2(a.goal[0], a.goal[1]);
    setup.goal_source = "--goal";
  }
  if (a.seed) setup.seed = *a.seed;
  const SensorSuiteSpec& sensors = setup.spec.robot.sensors;
  const replay::LabelMap labels =
      a.labels.empty() ? replay::defaultLabelMap(sensors) : replay::loadLabelMap(a.labels, sensors);
  const replay::RecordedLog log = replay::readRecordedLog(a.log, sensors, labels);
  requireSomeMatch(log, a.robot.empty() ? a.experiment : a.robot);
  if (!a.faults.empty()) setup.injected = replay::loadFaultFile(a.faults, sensors, log);
  for (const std::string& w : replay::rateWarnings(log, sensors)) std::cerr << "warning: " << w << "\n";

  const std::string out = a.out.empty() ? "runs/replay_" + std::filesystem::path(a.log).stem().string() : a.out;
  io::createDirectories(out);
  const bool faulted = !setup.injected.empty();
  const replay::ReplayPass nominal = replay::runReplay(log, setup, false, faulted ? "" : out + "/timeseries.csv");
  std::optional<replay::ReplayPass> with_faults;
  std::optional<replay::Divergence> div;
  if (faulted) {
    with_faults = replay::runReplay(log, setup, true, out + "/timeseries.csv");
    div = replay::divergence(nominal.commands, with_faults->commands);
    io::writeFileAtomically(out + "/fault_ledger.csv", with_faults->fault_ledger_csv);
  }
  io::writeFileAtomically(out + "/summary.json", replay::replaySummaryJson(log, setup, nominal, with_faults ? &*with_faults : nullptr,
                                                                          div ? &*div : nullptr) + "\n");
  std::cout << "replayed " << a.log << " (" << log.entries << " entries, " << log.format << ", " << log.duration_s
            << " s of log) through " << (nominal.controller ? "the IBIS controller" : "the GPS integrity monitor")
            << ": " << nominal.commands.size() << " control steps, pose from " << nominal.pose_source << ", goal ("
            << nominal.goal.x() << ", " << nominal.goal.y() << ") = " << nominal.goal_source << "\n";
  if (div)
    std::cout << "faulted replay: divergence rms " << div->rms_mps << " m/s, max " << div->max_mps
              << " m/s, first at " << (div->first_s ? std::to_string(*div->first_s) + " s" : std::string("never"))
              << ", behaviour mismatch " << div->behaviour_mismatch_fraction << "\n";
  std::cout << "results in " << out << "/ (summary.json, timeseries.csv" << (faulted ? ", fault_ledger.csv" : "") << ")\n";
  if (log.end != replay::ReadEnd::Complete) {
    std::cerr << "warning: " << a.log << ": " << log.end_message << "; replayed the " << log.entries
              << " entries read before it\n";
    return a.allow_truncated ? 0 : 1;
  }
  return 0;
}

}  // namespace

void addReplayCommand(CLI::App& app, Commands& commands) {
  auto* cmd = app.add_subcommand("replay", "Replay an MRPT rawlog open loop through the IBIS controller (optionally faulted)");
  auto a = std::make_shared<ReplayArgs>();
  cmd->add_option("log", a->log, "MRPT rawlog (either format, plain or gzip)")->required();
  auto* robot = cmd->add_option("--robot", a->robot, "Robot file: the sensors the log's observations feed");
  cmd->add_option("--controller", a->controller, "Controller parameters (default: built-in defaults)");
  cmd->add_option("--labels", a->labels, "Label map binding the robot's sensors to the log's observations");
  auto* goal = cmd->add_option("--goal", a->goal, "Goal X,Y in the replay's frame (default: the last logged pose)")
                   ->delimiter(',')
                   ->expected(2);
  auto* exp = cmd->add_option("--experiment", a->experiment,
                              "Experiment the log was recorded from (robot, controller, start, goal, dt)");
  goal->excludes(exp);
  cmd->add_option("--faults", a->faults, "Fault schedule (a YAML file with a faults: list) to inject into the log");
  cmd->add_option("--seed", a->seed, "Seed of the fault injector (default: 1, or the experiment's)");
  cmd->add_option("--out", a->out, "Output directory (default runs/replay_<log name>)");
  cmd->add_flag("--allow-truncated", a->allow_truncated, "Exit 0 after replaying the readable part of a truncated log");
  (void)robot;
  cmd->callback([a, &commands] {
    commands.selected = [a] {
      if (a->robot.empty() && a->experiment.empty())
        throw ConfigError(Where{"ibis replay", 0, "--robot"}, "give --robot R.yaml (or --experiment EXP.yaml)");
      return runReplayCommand(*a);
    };
  });
}

}  // namespace ibis::apps
