#include "ibis/experiment/experiment_spec.h"

#include <algorithm>

#include <filesystem>
#include <set>

#include "ibis/experiment/controllers.h"
#include "ibis/io/yaml.h"
#include "ibis/planning/ompl_planner.h"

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

std::string requireExistingFile(const io::Node& n) {
  const std::string p = n.resolvePath(n.asString());
  if (!std::filesystem::is_regular_file(p)) n.fail("file not found: " + p);
  return p;
}

ReferenceIndices parseReference(const io::Node& ref) {
  static const std::vector<std::string> kKeys = {"E_m2s", "S_mps", "s_m", "T_s", "vmax_mps", "vmean_mps"};
  std::vector<std::string> allowed = kKeys;
  allowed.push_back("source");
  ref.allowKeys(allowed);
  ReferenceIndices r;
  r.source = ref.getString("source", "reference");
  for (const auto& k : kKeys)
    if (ref.has(k)) r.values[k] = ref.getDouble(k, 0.0, 0.0, 1e9);
  return r;
}

}  // namespace

const char* toString(IndexSource s) { return s == IndexSource::Truth ? "truth" : "estimate"; }

ExperimentSpec loadExperiment(const std::string& path) {
  const io::Node root = io::Node::loadFile(path);
  root.allowKeys({"name", "description", "world", "robot", "controller", "start", "goal", "t_max_s", "dt_s",
                  "failure_t_s", "faults", "localisation", "indices", "operator", "baseline", "reference", "runs"});
  ExperimentSpec s;
  s.source_file = path;
  s.name = root.getString("name", std::filesystem::path(path).stem().string());

  s.world_file = requireExistingFile(root.at("world"));
  s.world = world::loadWorld(s.world_file);
  s.robot_file = requireExistingFile(root.at("robot"));
  s.robot = sensors::loadRobot(s.robot_file);

  if (const auto c = root.find("controller")) {
    if (c->isScalar()) {
      s.controller_file = requireExistingFile(*c);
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
  const double control_period_s = 1.0 / s.controller.control_rate_hz;
  if (control_period_s + 1e-12 < s.dt_s)
    root.fail("dt_s (" + std::to_string(s.dt_s) + " s) is longer than the control period (" +
              std::to_string(control_period_s) + " s): lower dt_s or the control rate");

  s.baseline.mrpt_config_file =
      (std::filesystem::path(s.robot_file).parent_path() / "../baselines/reactive2d-ibis.ini").lexically_normal().string();
  if (const auto b = root.find("baseline")) {
    b->allowKeys({"type", "planner", "margin_m", "plan_time_s", "iterations", "config", "yaw_rate_max_degps"});
    s.baseline.type = choiceOf(*b, "type", "ibis", ControllerRegistry::instance().names());
    s.baseline.planner = choiceOf(*b, "planner", planning::kExactPlannerName, planning::referencePlannerNames());
    s.baseline.margin_m = b->getDouble("margin_m", 0.1, 0.0, 2.0);
    s.baseline.plan_time_s = b->getDouble("plan_time_s", 0.5, 0.001, 600.0);
    s.baseline.plan_iterations = static_cast<std::uint64_t>(b->getInt("iterations", 0, 0, 100000000));
    s.baseline.mrpt_yaw_rate_max_degps = b->getDouble("yaw_rate_max_degps", 60.0, 1.0, 720.0);
    if (const auto c = b->find("config")) s.baseline.mrpt_config_file = requireExistingFile(*c);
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
  return s;
}

}  // namespace ibis::experiment
