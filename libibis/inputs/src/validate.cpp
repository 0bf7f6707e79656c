#include "ibis/inputs/validate.h"

#include <filesystem>

#include "ibis/control/params.h"
#include "ibis/teleop/teleop_script.h"
#include "ibis/experiment/experiment_spec.h"
#include "ibis/sweep/sweep.h"
#include "ibis/io/yaml.h"
#include "ibis/sensors/robot_file.h"
#include "ibis/world/world.h"

namespace ibis::inputs {

std::string validateFile(const std::string& path) {
  if (std::filesystem::path(path).extension() == ".csv") {
    const teleop::TeleopScript script = teleop::TeleopScript::loadFile(path);
    return "teleoperation script: " + std::to_string(script.size()) + " commands";
  }
  const io::Node root = io::Node::loadFile(path);
  root.expectMap();
  if (root.has("factors") && root.has("experiment")) {
    const sweep::SweepSpec spec = sweep::loadSweep(path);
    return "sweep '" + spec.name + "': " + std::to_string(spec.episodes.size()) + " episodes";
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
      "(platform/sensors), an experiment (world + robot) or controller parameters (control_rate_hz/weights/vfh/...)");
}

}  // namespace ibis::inputs
