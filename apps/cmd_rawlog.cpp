// ibis rawlog inject LOG.rawlog --robot R.yaml [--labels MAP.yaml] --faults F.yaml --out FAULTED.rawlog [--seed N]
// ibis rawlog info LOG.rawlog [--robot R.yaml [--labels MAP.yaml]]
#include <filesystem>
#include <iostream>

#include "commands.h"
#include "ibis/io/files.h"
#include "ibis/replay/inject.h"
#include "ibis/replay/replay.h"

namespace ibis::apps {
namespace {

struct RawlogArgs {
  std::string log, robot, labels, faults, out;
  std::uint64_t seed{1};
};

replay::LabelMap labelsFor(const RawlogArgs& a, const SensorSuiteSpec& sensors) {
  return a.labels.empty() ? replay::defaultLabelMap(sensors) : replay::loadLabelMap(a.labels, sensors);
}

int inject(const RawlogArgs& a) {
  const sensors::RobotDescription robot = sensors::loadRobot(a.robot);
  const replay::LabelMap labels = labelsFor(a, robot.sensors);
  const replay::RecordedLog log = replay::readRecordedLog(a.log, robot.sensors, labels);
  const std::vector<faults::FaultSpec> faults = replay::loadFaultFile(a.faults, robot.sensors, log);
  const replay::InjectStats s = replay::injectRawlog(a.log, robot.sensors, labels, faults, replay::logOrigin(log), a.seed, a.out);
  const std::filesystem::path p(a.out);
  const std::string ledger = (p.parent_path() / (p.stem().string() + "_ledger.csv")).string();
  io::writeFileAtomically(ledger, s.ledger_csv);
  std::cout << "wrote " << a.out << ": " << s.entries_out << " of " << s.entries_in << " entries, "
            << s.observations_changed << " observations changed, " << s.observations_withheld
            << " withheld; fault ledger " << ledger << "\n";
  if (!s.read_message.empty()) {
    std::cerr << "warning: " << a.log << ": " << s.read_message << "; the copy ends there\n";
    return 1;
  }
  return 0;
}

int info(const RawlogArgs& a) {
  const SensorSuiteSpec sensors = a.robot.empty() ? SensorSuiteSpec{} : sensors::loadRobot(a.robot).sensors;
  const replay::LabelMap labels = a.robot.empty() ? replay::LabelMap{"no robot", {}} : labelsFor(a, sensors);
  const replay::RecordedLog log = replay::readRecordedLog(a.log, sensors, labels);
  std::cout << a.log << ": " << log.entries << " entries (" << log.format << "), " << log.duration_s << " s"
            << (log.synthetic_time ? " (no time stamps: 0.1 s per entry assumed)" : "")
            << (log.exact ? ", ibis step records" : "") << ", read " << replay::toString(log.end) << "\n";
  if (!log.end_message.empty()) std::cout << "  " << log.end_message << "\n";
  std::cout << "observations (class 'label': count):\n";
  for (const auto& [what, n] : log.found) std::cout << "  " << what << ": " << n << "\n";
  for (const auto& [cls, n] : log.skipped)
    if (log.found.lower_bound(cls + " ") == log.found.end() || log.found.lower_bound(cls + " ")->first.rfind(cls, 0) != 0)
      std::cout << "  (entry) " << cls << ": " << n << "\n";
  if (!a.robot.empty()) {
    std::cout << "matched per sensor of " << a.robot << ":\n";
    const SensorRegistry reg(sensors);
    for (const SensorInfo& s : reg.all())
      std::cout << "  " << s.name << ": " << replay::matchedCount(log, sensors, s.id) << "\n";
  }
  return log.end == replay::ReadEnd::Complete ? 0 : 1;
}

}  // namespace

void addRawlogCommand(CLI::App& app, Commands& commands) {
  auto* cmd = app.add_subcommand("rawlog", "MRPT rawlogs: inject faults into a copy, list what a log holds");
  cmd->require_subcommand(1);
  auto a = std::make_shared<RawlogArgs>();
  auto* inj = cmd->add_subcommand("inject", "Write a copy of a rawlog with a fault schedule applied to its observations");
  inj->add_option("log", a->log, "MRPT rawlog")->required();
  inj->add_option("--robot", a->robot, "Robot file")->required();
  inj->add_option("--labels", a->labels, "Label map (default: ibis's own labels)");
  inj->add_option("--faults", a->faults, "Fault schedule (YAML with a faults: list)")->required();
  inj->add_option("--out", a->out, "The faulted copy (its ledger: <name>_ledger.csv beside it)")->required();
  inj->add_option("--seed", a->seed, "Seed of the fault injector");
  inj->callback([a, &commands] { commands.selected = [a] { return inject(*a); }; });
  auto* inf = cmd->add_subcommand("info", "List the entries, classes, labels and time span of a rawlog");
  inf->add_option("log", a->log, "MRPT rawlog")->required();
  inf->add_option("--robot", a->robot, "Robot file: also count the observations each sensor matches");
  inf->add_option("--labels", a->labels, "Label map (with --robot)");
  inf->callback([a, &commands] { commands.selected = [a] { return info(*a); }; });
}

}  // namespace ibis::apps
