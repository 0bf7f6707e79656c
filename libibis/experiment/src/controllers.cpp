#include "ibis/experiment/controllers.h"

#include <mrpt/nav/reactive/CAbstractNavigator.h>

#include <cmath>

#include "ibis/experiment/runner.h"
#include "ibis/navigation/baselines.h"
#include "ibis/navigation/ibis_navigator.h"
#include "ibis/planning/clearance.h"
#include "ibis/planning/ompl_planner.h"
#include "ibis/planning/visibility_graph.h"

namespace ibis::experiment {
namespace {

/// The IBIS semiautonomy algorithm as an MRPT CWaypointsNavigator.
class IbisDriver final : public Driver {
 public:
  explicit IbisDriver(const DriverContext& c)
      : nav_(c.robot, &c.sensors, c.spec.controller, c.spec.robot.sensors) {
    nav_.initialize();
    // The world's bounds are the mission's operating area (the run ends when the robot leaves
    // them); only the route guidance uses it.
    const world::Bounds& b = c.spec.world.bounds;
    nav_.setOperatingArea({b.x_min_m, b.y_min_m}, {b.x_max_m, b.y_max_m});
  }
  void start(const Vec2& goal_W, double tolerance_m) override { nav_.navigateTo(goal_W, tolerance_m); }
  const control::ControllerOutput* step() override {
    nav_.navigationStep();
    return nav_.hasOutput() ? &nav_.lastOutput() : nullptr;
  }
  [[nodiscard]] bool canHandOver() const override { return true; }
  void requestTeleoperation(const std::string& reason) override { nav_.requestTeleoperation(reason); }
  void requestSemiautonomy() override { nav_.requestSemiautonomy(); }
  bool enableNavlog(const std::string& path) override {
    nav_.enableNavlog(path);
    return true;
  }
  void closeNavlog() override { nav_.closeNavlog(); }

 private:
  navigation::IbisNavigator nav_;
};

/// A baseline MRPT navigator; its step is reported in the IBIS output format (weights and
/// sub-behaviours zero, the mode from MRPT's navigation state).
class MrptDriver : public Driver {
 public:
  MrptDriver(std::unique_ptr<mrpt::nav::CAbstractNavigator> nav, const DriverContext& c, bool has_path)
      : nav_(std::move(nav)), robot_(c.robot), commanded_(c.commanded), has_path_(has_path) {
    nav_->initialize();
  }
  void start(const Vec2& goal_W, double tolerance_m) override {
    goal_W_ = goal_W;
    if (!has_path_) return;  // a path tracker without a path stays put
    mrpt::nav::CAbstractNavigator::TNavigationParams np;
    np.target.target_coords = mrpt::math::TPose2D(goal_W.x(), goal_W.y(), 0.0);
    np.target.targetAllowedDistance = tolerance_m;
    nav_->navigate(&np);
  }
  const control::ControllerOutput* step() override;

 private:
  std::unique_ptr<mrpt::nav::CAbstractNavigator> nav_;
  mrpt::nav::CRobot2NavInterface& robot_;
  const WheelSpeeds& commanded_;
  bool has_path_;
  Vec2 goal_W_{0.0, 0.0};
  control::ControllerOutput out_;
};

const control::ControllerOutput* MrptDriver::step() {
  nav_->navigationStep();
  out_.command = commanded_;
  out_.weights = {0.0, 0.0, 0.0, 0.0};
  out_.sub_behaviour = {};
  const auto state = nav_->getCurrentState();
  out_.mode = state == mrpt::nav::CAbstractNavigator::NAV_ERROR ? control::Mode::EmergencyStop
              : state == mrpt::nav::CAbstractNavigator::IDLE    ? control::Mode::GoalReached
                                                                 : control::Mode::Semiautonomy;
  mrpt::math::TPose2D pose, odo;
  mrpt::math::TTwist2D vel;
  mrpt::system::TTimeStamp ts;
  std::string frame;
  robot_.getCurrentPoseAndSpeeds(pose, vel, ts, odo, frame);
  const Vec2 d = goal_W_ - Vec2(pose.x, pose.y);
  out_.goal_distance_m = d.norm();
  out_.goal_heading_error_rad = wrapAngle(std::atan2(d.y(), d.x()) - pose.phi);
  return &out_;
}

/// The path a path-tracking baseline drives: the exact shortest path or an OMPL plan with full
/// knowledge of the world, for the footprint's enclosing disc plus the margin.
std::vector<Vec2> plannedPath(const ExperimentSpec& spec, RunResult& result) {
  const Footprint fp = spec.robot.platform.footprint();
  const double radius_m = planning::footprintRadius(fp) + spec.baseline.margin_m;
  const planning::InflatedObstacles obstacles(spec.world, radius_m, fp.height_m);
  std::vector<Vec2> path;
  if (spec.baseline.planner == planning::kExactPlannerName) {
    if (const auto p = planning::exactShortestPath(obstacles, spec.start.position(), spec.goal_m)) {
      path = p->polyline;
      result.plan_length_m = p->length_m;
    }
  } else {
    planning::PlannerOptions po;
    po.planner = spec.baseline.planner;
    po.time_s = spec.baseline.plan_time_s;
    if (spec.baseline.plan_iterations > 0) po.iterations = spec.baseline.plan_iterations;
    const planning::PlanResult r = planning::planOmpl(obstacles, spec.start.position(), spec.goal_m, po);
    if (r.solved) {
      path = r.path;
      result.plan_length_m = r.length_m;
    }
  }
  result.plan_found = !path.empty();
  if (path.empty()) path = {spec.start.position(), spec.start.position()};  // no path: stay put
  return path;
}

std::unique_ptr<Driver> makePathTracker(const DriverContext& c) {
  std::vector<Vec2> path = plannedPath(c.spec, c.result);
  auto nav = std::make_unique<navigation::PathTrackerNavigator>(
      c.robot, control::pathTrackerParamsFrom(c.spec.controller), std::move(path), c.spec.robot.platform.body.track_m,
      c.control_period_s);
  return std::make_unique<MrptDriver>(std::move(nav), c, c.result.plan_found);
}

std::unique_ptr<Driver> makeMrptReactive(const DriverContext& c) {
  const BaselineSpec& b = c.spec.baseline;
  auto nav = navigation::makeMrptReactiveNavigator(c.robot, c.spec.robot.platform,
                                                   c.spec.controller.semiautonomy_speed_max_mps,
                                                   b.mrpt_yaw_rate_max_degps, b.mrpt_config_file, c.cache_dir);
  return std::make_unique<MrptDriver>(std::move(nav), c, true);
}

}  // namespace

ControllerRegistry& ControllerRegistry::instance() {
  static ControllerRegistry r = [] {
    ControllerRegistry reg;
    reg.add("ibis", "the study's semiautonomy algorithm (four weighted sub-behaviours, WaterTank, failure detection)",
            [](const DriverContext& c) { return std::make_unique<IbisDriver>(c); });
    reg.add("path_tracker",
            "regulated pure pursuit on a reference path planned with full knowledge of the world (baseline.planner)",
            makePathTracker);
    reg.add("mrpt_reactive", "MRPT's CReactiveNavigationSystem on the scanner's obstacle points", makeMrptReactive);
    return reg;
  }();
  return r;
}

void ControllerRegistry::add(const std::string& name, const std::string& doc, DriverFactory factory) {
  IBIS_CHECK(!has(name), "controller '" + name + "' registered twice");
  entries_.push_back({name, doc, std::move(factory)});
}

bool ControllerRegistry::has(const std::string& name) const {
  for (const Entry& e : entries_)
    if (e.name == name) return true;
  return false;
}

std::vector<std::string> ControllerRegistry::names() const {
  std::vector<std::string> out;
  for (const Entry& e : entries_) out.push_back(e.name);
  return out;
}

std::string ControllerRegistry::doc(const std::string& name) const {
  for (const Entry& e : entries_)
    if (e.name == name) return e.doc;
  return "";
}

std::unique_ptr<Driver> ControllerRegistry::make(const std::string& name, const DriverContext& context) const {
  for (const Entry& e : entries_)
    if (e.name == name) return e.factory(context);
  std::string known;
  for (const Entry& e : entries_) known += (known.empty() ? "" : ", ") + e.name;
  throw ConfigError(Where{context.spec.source_file, 0, "baseline.type"}, "unknown controller '" + name + "'; known: " + known);
}

}  // namespace ibis::experiment
