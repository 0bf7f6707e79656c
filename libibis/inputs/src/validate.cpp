#include "ibis/inputs/validate.h"

#include <filesystem>

#include "ibis/control/params.h"
#include "ibis/core/sensor_registry.h"
#include "ibis/teleop/teleop_script.h"
#include "ibis/experiment/experiment_spec.h"
#include "ibis/sweep/sweep.h"
#include "ibis/calibration/reconstruct.h"
#include "ibis/io/yaml.h"
#include "ibis/replay/label_map.h"
#include "ibis/replay/recorded_log.h"
#include "ibis/sensors/robot_file.h"
#include "ibis/world/world.h"

namespace ibis::inputs {

namespace {

/// Reads the whole rawlog with MRPT's deserializer: entries, format, time span, classes.
std::string validateRawlog(const std::string& path) {
  const replay::RecordedLog log = replay::readRecordedLog(path, SensorSuiteSpec{}, replay::LabelMap{"none", {}});
  if (log.end != replay::ReadEnd::Complete)
    throw ConfigError(Where{path, 0, ""}, "MRPT rawlog, " + std::string(replay::toString(log.end)) + ": " +
                                             log.end_message);
  return "MRPT rawlog: " + std::to_string(log.entries) + " entries (" + log.format + "), " +
         std::to_string(log.found.size()) + " observation classes/labels, " + std::to_string(log.duration_s) + " s" +
         (log.exact ? ", ibis step records" : "");
}

std::string validateLabelMap(const io::Node& root, const std::string& path) {
  if (const auto robot = root.find("robot")) {
    const sensors::RobotDescription r = sensors::loadRobot(root.resolvePath(robot->asString()));
    const replay::LabelMap m = replay::loadLabelMap(path, r.sensors);
    return "label map: " + std::to_string(m.bindings.size()) + " bindings onto robot '" + r.name + "'";
  }
  return "label map: " + std::to_string(replay::checkLabelMapSyntax(path)) +
         " bindings (sensor names checked against the robot of a replay)";
}

/// A sensitivity file (ibis sensitivity, scripts/sensitivity.py): its keys, its base experiment
/// or analytic kind, and that every factor names a sensor of the robot. Ranges and the rest are
/// checked by the driver when it runs.
std::string validateSensitivity(const io::Node& root) {
  root.allowKeys({"name", "description", "experiment", "analytic", "method", "samples", "sampling_seed", "seed",
                  "fault", "factors", "outputs", "bootstrap", "confidence", "second_order", "levels"});
  const std::string method = root.getChoice("method", "sobol", {"sobol", "morris"});
  if (const auto kind = root.find("analytic")) {
    if (kind->asString() != "ishigami") kind->fail("unknown analytic kind; known: ishigami");
    return "sensitivity (" + method + ") of the analytic function " + kind->asString();
  }
  const experiment::ExperimentSpec base = experiment::loadExperiment(root.at("experiment").inputFile());
  const io::Node factors = root.at("factors");
  factors.expectSequence();
  const SensorRegistry registry(base.robot.sensors);
  for (std::size_t i = 0; i < factors.size(); ++i) {
    factors[i].allowKeys({"sensor", "key", "range", "name"});
    const std::string sensor = factors[i].at("sensor").asString();
    if (!registry.find(sensor))
      factors[i].at("sensor").fail("no sensor '" + sensor + "' on the robot; known: " + registry.namesList());
  }
  return "sensitivity (" + method + ") of '" + base.name + "': " + std::to_string(factors.size()) + " factors";
}

}  // namespace

std::string validateFile(const std::string& path) {
  switch (replay::sniffFile(path)) {
    case replay::FileKind::MrptRawlog: return validateRawlog(path);
    case replay::FileKind::GzipOther:
      throw ConfigError(Where{path, 0, ""}, "gzip data that is not an MRPT rawlog (or is corrupt)");
    case replay::FileKind::Text: break;
  }
  if (std::filesystem::path(path).extension() == ".csv") {
    const teleop::TeleopScript script = teleop::TeleopScript::loadFile(path);
    return "teleoperation script: " + std::to_string(script.size()) + " commands";
  }
  const io::Node root = io::Node::loadFile(path);
  root.expectMap();
  if (root.has("bindings")) return validateLabelMap(root, path);
  if (root.has("method") || root.has("samples")) return validateSensitivity(root);
  if ((root.has("factors") || root.has("design") || root.has("analytic")) && (root.has("experiment") || root.has("analytic"))) {
    const sweep::SweepSpec spec = sweep::loadSweep(path);
    return "sweep '" + spec.name + "': " + std::to_string(spec.episodes.size()) + " episodes";
  }
  if (root.has("readings") && root.at("readings").isSequence()) {  // a controller file's `readings:` is a map
    // A readings file is checked against the experiment it names (ibis reconstruct takes its own).
    if (!root.has("experiment")) root.fail("a readings file needs `experiment:` to be validated on its own");
    const experiment::ExperimentSpec spec = experiment::loadExperiment(root.at("experiment").inputFile());
    const calibration::ReadingsSpec rs = calibration::loadReadings(path, spec);
    return "readings: " + std::to_string(rs.readings.size()) + " readings, calibrated on " + rs.calibrate_on;
  }
  if (root.has("world") && root.has("robot")) {
    const experiment::ExperimentSpec spec = experiment::loadExperiment(path);
    return "experiment '" + spec.name + "': " + std::to_string(spec.runs.size()) + " run(s)";
  }
  if (root.has("obstacles") || root.has("bounds")) {
    const world::World w = world::loadWorld(path);
    return "world '" + w.name + "': " + std::to_string(w.obstacleCount()) + " obstacles";
  }
  if (root.has("platform") || root.has("sensors")) {
    const sensors::RobotDescription r = sensors::loadRobot(path);
    return "robot '" + r.name + "': " + std::to_string(r.sensors.rangefinders.size()) + " rangefinders, " +
           std::to_string(r.sensors.radars.size()) + " radars, " + std::to_string(r.sensors.bumpers.size()) +
           " bumpers";
  }
  if (root.has("control_rate_hz") || root.has("weights") || root.has("vfh") || root.has("water_tank") ||
      root.has("braitenberg")) {
    (void)control::parseControllerParams(root);
    return "controller parameters";
  }
  root.fail(
      "cannot tell what kind of ibis file this is: expected a world (obstacles/bounds), a robot "
      "(platform/sensors), an experiment (world + robot), controller parameters (control_rate_hz/weights/vfh/...), "
      "a label map (bindings) or an MRPT rawlog");
}

}  // namespace ibis::inputs
