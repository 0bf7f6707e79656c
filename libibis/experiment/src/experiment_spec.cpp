#include "ibis/experiment/experiment_spec.h"

#include "ibis/core/data_files.h"

#include <algorithm>

#include <filesystem>
#include <set>

#include "ibis/core/format.h"
#include "ibis/experiment/controllers.h"
#include "ibis/io/yaml.h"
#include "ibis/planning/ompl_planner.h"
#include "ibis/world/contact.h"

namespace ibis::experiment {
namespace {

/// An optional string key that must name one of `names` (a registry's entries).
std::string choiceOf(const io::Node& n, const std::string& key, const std::string& def,
                     const std::vector<std::string>& names) {
  const std::string v = n.getString(key, def);
  if (std::find(names.begin(), names.end(), v) != names.end()) return v;
  std::string list;
  for (const std::string& c : names) list += (list.empty() ? "" : ", ") + c;
  n.at(key).fail("unknown value '" + v + "'; expected one of: " + list);
}

ReferenceIndices parseReference(const io::Node& ref) {
  static const std::vector<std::string> kKeys = {"E_m2s", "S_mps", "s_m", "T_s", "vmax_mps", "vmean_mps"};
  std::vector<std::string> allowed = kKeys;
  allowed.push_back("source");
  allowed.push_back("fitted");
  ref.allowKeys(allowed);
  ReferenceIndices r;
  r.source = ref.getString("source", "reference");
  r.fitted = ref.getBool("fitted", false);
  for (const auto& k : kKeys)
    if (ref.has(k)) r.values[k] = ref.getDouble(k, 0.0, 0.0, 1e9);
  return r;
}


std::string obstacleName(const world::World& w, const world::Contact& c) {
  if (c.kind == 1) return "box '" + w.boxes[static_cast<std::size_t>(c.index)].name + "'";
  if (c.kind == 2) return "cylinder '" + w.cylinders[static_cast<std::size_t>(c.index)].name + "'";
  return "hole '" + w.holes[static_cast<std::size_t>(c.index)].name + "'";
}

/// A name that becomes a folder (runs/<experiment>/<run>): not empty, no '/', not . or .., printable.
void checkFolderName(const io::Node& n, const std::string& name) {
  const bool printable = format::printable(name) == name;
  if (name.empty() || name == "." || name == ".." || name.find('/') != std::string::npos || !printable)
    n.fail("must be usable as a folder name (not empty, no '/', not '.' or '..', printable), got " +
           format::quoted(name));
}

/// dt_s against the control period and every sensor period: a step longer than a period would
/// silently run that loop slower than the file says.
void checkRates(const io::Node& root, const ExperimentSpec& s) {
  const io::Node at = root.has("dt_s") ? root.at("dt_s") : root;
  const auto check = [&](const std::string& what, double rate_hz) {
    if (1.0 / rate_hz + 1e-12 < s.dt_s)
      at.fail("dt_s (" + format::general(s.dt_s) + " s) is longer than the period of " + what + " (" +
              format::general(rate_hz) + " Hz = " + format::general(1.0 / rate_hz) + " s): lower dt_s or the rate");
  };
  check("the controller", s.controller.control_rate_hz);
  const SensorSuiteSpec& r = s.robot.sensors;
  check("the scanner", r.scanner.rate_hz);
  for (const auto& x : r.rangefinders) check("rangefinder " + x.name, x.rate_hz);
  for (const auto& x : r.radars) check("radar " + x.name, x.rate_hz);
  check("the GPS", r.gps.rate_hz);
  check("the compass", r.compass.rate_hz);
  check("the inclinometer", r.inclinometer.rate_hz);
  check("the IMU", r.imu.rate_hz);
  check("the odometry", r.odometry.rate_hz);
}

/// Every fault of the list `faults` (the node `list`, whose entries are faults[first..]) starts before t_max_s.
void checkOnsets(const io::Node& list, const std::vector<faults::FaultSpec>& faults, std::size_t first, double t_max_s) {
  for (std::size_t j = first; j < faults.size(); ++j) {
    if (faults[j].onset_s < t_max_s) continue;
    const io::Node f = list.isSequence() && j - first < list.size() ? list[j - first] : list;
    (f.has("onset_s") ? f.at("onset_s") : f)
        .fail("the fault starts at " + format::general(faults[j].onset_s) + " s, not before t_max_s (" +
              format::general(t_max_s) + " s): it would never happen");
  }
}

/// The checks that need more than one key (see loadExperiment in the header).
void checkScenario(const io::Node& root, const ExperimentSpec& s) {
  checkFolderName(root.has("name") ? root.at("name") : root, s.name);
  const double steps = s.t_max_s / s.dt_s;
  if (steps > ExperimentLimits::kMaxSteps)
    (root.has("t_max_s") ? root.at("t_max_s") : root)
        .fail("t_max_s / dt_s = " + format::general(steps) + " steps; at most " +
              format::general(ExperimentLimits::kMaxSteps) + ": lower t_max_s or raise dt_s");
  checkRates(root, s);
  if (root.has("faults")) checkOnsets(root.at("faults"), s.faults, 0, s.t_max_s);
  const io::Node runs = root.at("runs");
  for (std::size_t i = 0; i < s.runs.size(); ++i) {
    if (runs[i].has("name")) checkFolderName(runs[i].at("name"), s.runs[i].name);
    if (runs[i].has("faults")) checkOnsets(runs[i].at("faults"), s.runs[i].faults, s.faults.size(), s.t_max_s);
  }
  if (s.op.abort_t_s && !(*s.op.abort_t_s < s.t_max_s))
    root.at("operator").at("abort_t_s").fail("the operator aborts at " + format::general(*s.op.abort_t_s) +
                                             " s, not before t_max_s (" + format::general(s.t_max_s) + " s)");
  const io::Node start = root.has("start") ? root.at("start") : root.at("world");
  const std::string where = root.has("start") ? "" : " (the world's start)";
  const double gap_m = (s.goal_m - s.start.position()).norm();
  if (!(gap_m > s.controller.goal_reach_tolerance_m))
    (root.has("goal") ? root.at("goal") : start)
        .fail("the goal is " + format::general(gap_m) + " m from the start" + where +
              ", within the goal tolerance (" + format::general(s.controller.goal_reach_tolerance_m) +
              " m): the run would end before it starts");
  const std::string problem = startFootprintProblem(s.world, s.robot, s.start);
  if (!problem.empty()) start.fail(problem + where);
}

}  // namespace

std::string startFootprintProblem(const world::World& w, const sensors::RobotDescription& robot, const Pose2& start) {
  const Footprint fp = robot.platform.footprint();
  const std::string size = format::general(fp.length_m) + " x " + format::general(fp.width_m) + " m";
  for (const double sx : {-0.5, 0.5})
    for (const double sy : {-0.5, 0.5})
      if (!w.bounds.contains(start.transformPoint(Vec2(fp.x_offset_m + sx * fp.length_m, sy * fp.width_m))))
        return "the robot's footprint (" + size + ") at the start reaches outside the world bounds";
  const std::vector<world::Contact> hit = world::ContactChecker(w).contacts(start, fp);
  if (!hit.empty()) return "the robot's footprint (" + size + ") at the start overlaps " + obstacleName(w, hit.front());
  return "";
}

RunChecks parseRunChecks(const io::Node& node) {
  node.allowKeys({"fall_fraction", "bounds", "stuck_time_s", "stuck_progress_m"});
  RunChecks c;
  c.enabled = true;
  c.fall_fraction = node.getDouble("fall_fraction", c.fall_fraction, 1e-3, 1.0);
  c.bounds = node.getBool("bounds", c.bounds);
  c.stuck_time_s = node.getDouble("stuck_time_s", c.stuck_time_s, 0.0, 1e5);
  c.stuck_progress_m = node.getDouble("stuck_progress_m", c.stuck_progress_m, 0.0, 100.0);
  return c;
}

const char* toString(IndexSource s) { return s == IndexSource::Truth ? "truth" : "estimate"; }

ExperimentSpec loadExperiment(const std::string& path) {
  const io::Node root = io::Node::loadFile(path);
  root.allowKeys({"name", "description", "world", "robot", "controller", "start", "goal", "t_max_s", "dt_s",
                  "failure_t_s", "faults", "localisation", "indices", "operator", "baseline", "reference", "checks", "runs"});
  ExperimentSpec s;
  s.source_file = path;
  s.name = root.getString("name", std::filesystem::path(path).stem().string());

  s.world_file = root.at("world").inputFile();
  s.world = world::loadWorld(s.world_file);
  s.robot_file = root.at("robot").inputFile();
  s.robot = sensors::loadRobot(s.robot_file);

  if (const auto c = root.find("controller")) {
    if (c->isScalar()) {
      s.controller_file = c->inputFile();
      s.controller = control::parseControllerParams(io::Node::loadFile(s.controller_file));
    } else {
      s.controller = control::parseControllerParams(*c);
    }
  }

  s.start = s.world.start;
  if (const auto st = root.find("start")) {
    st->allowKeys({"x_m", "y_m", "yaw_deg"});
    s.start = Pose2{st->requireDouble("x_m"), st->requireDouble("y_m"), st->getAngleDeg("yaw_deg", 0.0, -360, 360)};
    if (!s.world.bounds.contains(s.start.position())) st->fail("start lies outside the world bounds");
    if (world::pointInsideObstacle(s.world, s.start.position(), 0.5 * s.robot.platform.body.width_m))
      st->fail("start lies inside (or within half a robot width of) an obstacle");
  }
  s.goal_m = s.world.goal_m;
  if (const auto g = root.find("goal")) {
    g->allowKeys({"x_m", "y_m"});
    s.goal_m = Vec2(g->requireDouble("x_m"), g->requireDouble("y_m"));
    if (!s.world.bounds.contains(s.goal_m)) g->fail("goal lies outside the world bounds");
    if (world::pointInsideObstacle(s.world, s.goal_m)) g->fail("goal lies inside an obstacle");
  }
  s.t_max_s = root.getDouble("t_max_s", 100.0, 0.1, 1e5);
  s.dt_s = root.getDouble("dt_s", 0.01, 1e-4, 0.1);
  if (root.has("failure_t_s")) s.failure_t_s = root.getDouble("failure_t_s", 0.0, 0.0, s.t_max_s);
  if (const auto f = root.find("faults")) s.faults = faults::parseFaults(*f, s.robot.sensors);

  s.baseline.mrpt_config_file = shippedDataFile("experiments/baselines/reactive2d-ibis.ini");
  if (const auto b = root.find("baseline")) {
    b->allowKeys({"type", "planner", "margin_m", "plan_time_s", "iterations", "config", "yaw_rate_max_degps"});
    s.baseline.type = choiceOf(*b, "type", "ibis", ControllerRegistry::instance().names());
    s.baseline.planner = choiceOf(*b, "planner", planning::kExactPlannerName, planning::referencePlannerNames());
    s.baseline.margin_m = b->getDouble("margin_m", 0.1, 0.0, 2.0);
    s.baseline.plan_time_s = b->getDouble("plan_time_s", 0.5, 0.001, 600.0);
    s.baseline.plan_iterations = static_cast<std::uint64_t>(b->getInt("iterations", 0, 0, 100000000));
    s.baseline.mrpt_yaw_rate_max_degps = b->getDouble("yaw_rate_max_degps", 60.0, 1.0, 720.0);
    if (const auto c = b->find("config")) s.baseline.mrpt_config_file = c->inputFile();
  }
  if (const auto loc = root.find("localisation")) s.localisation = localisation::parseLocalisationParams(*loc);
  if (const auto ix = root.find("indices")) {
    ix->allowKeys({"source"});
    s.index_source = ix->getChoice("source", "estimate", {"estimate", "truth"}) == "truth" ? IndexSource::Truth
                                                                                       : IndexSource::Estimate;
  }
  if (const auto op = root.find("operator")) {
    s.op.model = teleop::parseOperatorModelSpec(*op, {"start_mode", "abort_t_s"});
    s.op.start_mode = op->getChoice("start_mode", "semiautonomy", {"semiautonomy", "teleoperation"});
    if (op->has("abort_t_s")) {
      s.op.abort_t_s = op->getDouble("abort_t_s", 0.0, 0.0, 1e5);
      s.controller.operator_abort_t_s = s.op.abort_t_s;  // the controller latches the Aborted mode
    }
  }

  if (const auto ref = root.find("reference")) s.reference = parseReference(*ref);
  if (const auto ch = root.find("checks")) s.checks = parseRunChecks(*ch);

  const io::Node runs = root.at("runs");
  runs.expectSequence();
  if (runs.size() == 0) runs.fail("needs at least one run");
  std::set<std::string> names;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const io::Node r = runs[i];
    r.allowKeys({"name", "seed", "reference", "faults"});
    RunSpec rs;
    rs.name = r.getString("name", "run" + std::to_string(i));
    rs.seed = static_cast<std::uint64_t>(r.getInt("seed", 1, 0));
    if (const auto ref = r.find("reference")) rs.reference = parseReference(*ref);
    else rs.reference = s.reference;
    rs.faults = s.faults;
    if (const auto f = r.find("faults")) {
      const auto own = faults::parseFaults(*f, s.robot.sensors);
      rs.faults.insert(rs.faults.end(), own.begin(), own.end());
    }
    if (!names.insert(rs.name).second) r.at("name").fail("duplicate run name '" + rs.name + "'");
    s.runs.push_back(rs);
  }
  checkScenario(root, s);
  return s;
}

}  // namespace ibis::experiment
