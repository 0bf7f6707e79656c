#include "ibis/experiment/runner.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <limits>
#include <memory>
#include <sstream>

#include "ibis/localisation/gps_integrity.h"
#include "ibis/localisation/localisation_metrics.h"
#include "ibis/faults/fault_injector.h"
#include "ibis/experiment/provenance.h"
#include "ibis/sim/simulation.h"
#include "ibis/navigation/baselines.h"
#include "ibis/navigation/ibis_navigator.h"
#include "ibis/planning/clearance.h"
#include "ibis/planning/ompl_planner.h"
#include "ibis/planning/visibility_graph.h"
#include "ibis/interop/rawlog_writer.h"
#include "sim_robot_interface.h"

namespace ibis::experiment {
namespace {

using Json = nlohmann::ordered_json;

/// min_clearance_m is searched within this radius (a run that never comes closer reports it):
/// what matters is how close the robot came, and a small radius keeps the per-step check cheap.
constexpr double kClearanceSearch_m = 5.0;

Json finiteOrNull(double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); }

/// The 11 scanner beams of the study's Fig. 4f: L-50, L-40, ..., L+50 (indices into the scan).
std::vector<std::pair<std::string, int>> figureBeams(const ScannerSpec& sc) {
  std::vector<std::pair<std::string, int>> out;
  for (int deg = -50; deg <= 50; deg += 10) {
    int best = -1;
    double best_err = 1e9;
    for (int i = 0; i < sc.beams; ++i) {
      const double err = std::abs(rad2deg(sc.beamAngle(i)) - deg);
      if (err < best_err) best_err = err, best = i;
    }
    if (best >= 0 && best_err < 0.51) out.emplace_back("L" + std::string(deg > 0 ? "+" : "") + std::to_string(deg), best);
  }
  return out;
}

class TimeseriesWriter {
 public:
  TimeseriesWriter(const std::string& path, const SensorSuiteSpec& spec) : out_(path), beams_(figureBeams(spec.scanner)) {
    out_ << std::setprecision(6);
    out_ << "t_s,x_m,y_m,yaw_rad,est_x_m,est_y_m,est_yaw_rad,est_std_x_m,est_std_y_m,est_std_yaw_rad,loc_error_m,"
            "speed_mps,goal_distance_m,goal_heading_error_rad,nearest_obstacle_m";
    for (int j = 1; j <= 4; ++j) out_ << ",u_L" << j << "_mps,u_R" << j << "_mps";
    out_ << ",u_L_mps,u_R_mps,wheel_L_mps,wheel_R_mps,c1,c2,c3,c4,water_tank,behaviour,mode";
    for (const auto& b : beams_) out_ << ",scan_" << b.first << "_m";
    for (const auto& r : spec.rangefinders) out_ << ",rf_" << r.name << "_m";
    out_ << ",bumper_contact,body_contact,scanner_failed,rangefinders_failed,faults_active\n";
  }
  void write(double t_s, const robot::PlatformState& truth, const Pose2& estimate, const Eigen::Matrix3d& cov,
             const control::ControllerOutput& o, const SensorFrame& f, std::uint64_t faults_active_mask,
             bool body_contact) {
    out_ << t_s << ',' << truth.X_WB.x_m << ',' << truth.X_WB.y_m << ',' << truth.X_WB.yaw_rad << ',' << estimate.x_m
         << ',' << estimate.y_m << ',' << estimate.yaw_rad << ',' << std::sqrt(std::max(0.0, cov(0, 0))) << ','
         << std::sqrt(std::max(0.0, cov(1, 1))) << ',' << std::sqrt(std::max(0.0, cov(2, 2))) << ','
         << (estimate.position() - truth.X_WB.position()).norm() << ',' << truth.v_mps
         << ',' << o.goal_distance_m << ',' << o.goal_heading_error_rad << ',' << o.nearest_obstacle_m;
    for (int j = 0; j < 4; ++j) out_ << ',' << o.sub_behaviour[j].left_mps << ',' << o.sub_behaviour[j].right_mps;
    out_ << ',' << o.command.left_mps << ',' << o.command.right_mps << ',' << truth.left_wheel_mps << ','
         << truth.right_wheel_mps;
    for (double c : o.weights) out_ << ',' << c;
    out_ << ',' << o.water_tank_level << ',' << control::toString(o.behaviour) << ',' << control::toString(o.mode);
    for (const auto& b : beams_) out_ << ',' << (f.scan.valid[b.second] ? f.scan.range_m[b.second] : std::nan(""));
    for (const auto& r : f.ranges) out_ << ',' << (r.echo ? r.range_m : std::nan(""));
    bool bumper = false;
    for (const auto& b : f.bumpers) bumper = bumper || b.contact;
    out_ << ',' << bumper << ',' << body_contact << ',' << o.health.scanner_failed << ',' << o.health.failed_rangefinders
         << ',' << __builtin_popcountll(faults_active_mask) << '\n';
  }

 private:
  std::ofstream out_;
  std::vector<std::pair<std::string, int>> beams_;
};

/// A baseline's step in the IBIS output format (so the time series and counters are shared).
const control::ControllerOutput& baselineOutput(const mrpt::nav::CAbstractNavigator& nav, const WheelSpeeds& cmd,
                                                const Pose2& X_WB, const Vec2& goal_W, control::ControllerOutput& o) {
  o.command = {cmd.left_mps, cmd.right_mps};
  o.weights = {0.0, 0.0, 0.0, 0.0};
  o.sub_behaviour = {};
  const auto state = nav.getCurrentState();
  o.mode = state == mrpt::nav::CAbstractNavigator::NAV_ERROR ? control::Mode::EmergencyStop
           : state == mrpt::nav::CAbstractNavigator::IDLE    ? control::Mode::GoalReached
                                                              : control::Mode::Semiautonomy;
  const Vec2 d = goal_W - X_WB.position();
  o.goal_distance_m = d.norm();
  o.goal_heading_error_rad = wrapAngle(std::atan2(d.y(), d.x()) - X_WB.yaw_rad);
  return o;
}

/// The path a path-tracking baseline drives: the exact shortest path or an OMPL plan with full
/// knowledge of the world, for the footprint's enclosing disc plus the margin.
std::vector<Vec2> plannedPath(const ExperimentSpec& spec, RunResult& result) {
  const Footprint fp = spec.robot.platform.footprint();
  const double radius_m = planning::footprintRadius(fp) + spec.baseline.margin_m;
  const planning::InflatedObstacles obstacles(spec.world, radius_m, fp.height_m);
  std::vector<Vec2> path;
  if (spec.baseline.planner == "optimum") {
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

/// The detected rangefinder flags as the scorer takes them (into a buffer kept across steps).
const std::vector<bool>& detectedRangefinders(const control::HealthSummary& h, std::vector<bool>& out) {
  for (std::size_t k = 0; k < out.size(); ++k) out[k] = h.rangefinderFailed(static_cast<int>(k));
  return out;
}

}  // namespace

RunResult runOne(const ExperimentSpec& spec, const RunSpec& run, const RunOutputs& outputs) {
  RunResult result;
  result.name = run.name;
  result.seed = run.seed;

  const Rng run_rng = Rng(run.seed).child("run/" + run.name);
  sim::Simulation sim(spec.world, spec.robot, spec.start, run_rng);
  std::unique_ptr<teleop::OperatorModel> op = teleop::makeOperatorModel(spec.op.model);

  // Faults sit between the ideal sensors and the controller: the navigator only sees `delivered`.
  faults::FaultInjector injector(run.faults, spec.robot.sensors, spec.world.origin, run_rng);
  SensorFrame delivered = sim.sensors();
  injector.apply(sim.sensors(), 0.0, delivered);
  const auto& det = spec.controller.detection;
  faults::DetectionScorer scorer(run.faults, spec.robot.sensors,
                                 faults::DetectorThresholds{det.silence_timeout_periods, det.silence_margin_s,
                                                            det.scanner_sentinel_fraction});
  double failure_t_s = 0.0;
  if (spec.failure_t_s) {
    failure_t_s = *spec.failure_t_s;
  } else if (!run.faults.empty()) {
    failure_t_s = run.faults.front().onset_s;
    for (const auto& f : run.faults) failure_t_s = std::min(failure_t_s, f.onset_s);
  }

  // The position controller: GPS/INS EKF on the delivered (possibly faulted) readings, and the
  // GPS integrity monitor that hands over to the operator.
  localisation::GpsInsLocaliser localiser(spec.localisation, spec.robot.sensors, spec.world.origin, spec.start);
  const bool ideal_localisation = spec.localisation.mode == localisation::LocalisationMode::Ideal;
  auto updateLocalisation = [&] {
    if (ideal_localisation)
      localiser.updateIdeal(sim.truth());
    else
      localiser.update(delivered, sim.time_s());
  };
  updateLocalisation();
  localisation::GpsIntegrityMonitor integrity(spec.localisation.integrity, spec.world.origin);
  localisation::LocalisationMetrics loc_metrics;
  double first_gps_fault_s = std::numeric_limits<double>::infinity();
  for (const auto& f : run.faults)
    if (f.id.kind == SensorKind::Gps) first_gps_fault_s = std::min(first_gps_fault_s, f.onset_s);

  navigation::SimulatedClock clock(0.0);
  SimRobotInterface robot(sim, delivered, localiser, *op, spec.goal_m);
  robot.setMinLoggingLevel(mrpt::system::LVL_WARN);  // MRPT's interface logs every event at INFO
  // The controller: the IBIS navigator, or a baseline, all MRPT navigators on the same interface.
  const double control_period_s = 1.0 / spec.controller.control_rate_hz;
  std::unique_ptr<mrpt::nav::CAbstractNavigator> nav_owner;
  navigation::IbisNavigator* ibis_nav = nullptr;
  if (spec.baseline.type == "ibis") {
    auto n = std::make_unique<navigation::IbisNavigator>(robot, &robot, spec.controller, spec.robot.sensors);
    ibis_nav = n.get();
    nav_owner = std::move(n);
  } else if (spec.baseline.type == "path_tracker") {
    const std::vector<Vec2> path = plannedPath(spec, result);
    nav_owner = std::make_unique<navigation::PathTrackerNavigator>(
        robot, control::pathTrackerParamsFrom(spec.controller), path, spec.robot.platform.body.track_m, control_period_s);
  } else {
    nav_owner = navigation::makeMrptReactiveNavigator(
        robot, spec.robot.platform, spec.controller.semiautonomy_speed_max_mps, spec.baseline.mrpt_yaw_rate_max_degps,
        spec.baseline.mrpt_config_file, (std::filesystem::temp_directory_path() / "ibis_ptg_cache").string());
  }
  mrpt::nav::CAbstractNavigator& nav = *nav_owner;
  nav.initialize();
  result.controller = spec.baseline.label();

  std::unique_ptr<TimeseriesWriter> ts;
  std::unique_ptr<interop::RawlogWriter> rawlog;
  if (!outputs.dir.empty()) {
    std::filesystem::create_directories(outputs.dir);
    ts = std::make_unique<TimeseriesWriter>(outputs.dir + "/timeseries.csv", spec.robot.sensors);
  }
  if (!outputs.rawlog_file.empty()) {
    rawlog = std::make_unique<interop::RawlogWriter>(outputs.rawlog_file, "ibis run " + spec.name + "/" + run.name +
                                                                               " seed " + std::to_string(run.seed));
  }
  if (!outputs.navlog_file.empty() && ibis_nav) ibis_nav->enableNavlog(outputs.navlog_file);

  if (spec.op.start_mode == "teleoperation" && ibis_nav) {
    ibis_nav->requestTeleoperation("experiment starts in teleoperation");
    op->startTeleoperation(0.0);
  }
  if (ibis_nav) {
    ibis_nav->navigateTo(spec.goal_m, spec.controller.goal_reach_tolerance_m);
  } else if (!(spec.baseline.type == "path_tracker" && !result.plan_found)) {
    mrpt::nav::CAbstractNavigator::TNavigationParams np;
    np.target.target_coords = mrpt::math::TPose2D(spec.goal_m.x(), spec.goal_m.y(), 0.0);
    np.target.targetAllowedDistance = spec.controller.goal_reach_tolerance_m;
    nav.navigate(&np);
  }

  const double dt = spec.dt_s;
  const long control_every = std::max(1L, std::lround(1.0 / (spec.controller.control_rate_hz * dt)));
  const long max_steps = std::lround(spec.t_max_s / dt);
  metrics::IndexAccumulator acc(dt, failure_t_s, spec.controller.goal_reach_tolerance_m, spec.t_max_s);
  double min_clearance = std::numeric_limits<double>::infinity();
  control::Mode prev_mode = control::Mode::Semiautonomy;
  control::Behaviour prev_beh = control::Behaviour::GoToGoalAvoid;
  double control_period = control_every * dt;
  control::ControllerOutput baseline_out;
  std::vector<bool> rangefinder_flags(spec.robot.sensors.rangefinders.size());

  // The indices use what the robot knows (the estimate), as the study's controller computed them;
  // safety (collisions, clearance) uses ground truth.
  auto goalDistance = [&] { return (localiser.estimate().position() - spec.goal_m).norm(); };
  for (long k = 0; k < max_steps; ++k) {
    const double t = k * dt;
    if (k % control_every == 0) {
      clock.set(t);
      if (!ideal_localisation) {
        const auto& st = integrity.check(delivered.gps, t, spec.goal_m);
        if (st.handover_now && ibis_nav) {
          ibis_nav->requestTeleoperation(std::string("GPS integrity: ") + localisation::toString(st.handover_reason));
          op->startTeleoperation(t);
          result.handover_reason = localisation::toString(st.handover_reason);
        }
        if (st.resumed_now && ibis_nav) ibis_nav->requestSemiautonomy();
      }
      nav.navigationStep();
      ++result.control_steps;
      const bool has_output = ibis_nav ? ibis_nav->hasOutput() : true;
      if (has_output) {
        const control::ControllerOutput& o =
            ibis_nav ? ibis_nav->lastOutput()
                     : baselineOutput(nav, robot.command(), localiser.estimate(), spec.goal_m, baseline_out);
        result.behaviour_time_s[control::toString(o.behaviour)] += control_period;
        result.mode_time_s[control::toString(o.mode)] += control_period;
        if (o.behaviour != prev_beh) ++result.behaviour_switches;
        if (o.mode == control::Mode::Teleoperation && prev_mode == control::Mode::Semiautonomy) ++result.handovers;
        if (o.mode == control::Mode::EmergencyStop) result.emergency_stop = true;
        if (o.mode == control::Mode::Aborted) result.aborted = true;
        prev_beh = o.behaviour;
        prev_mode = o.mode;
        scorer.step(t, o.health.scanner_failed, detectedRangefinders(o.health, rangefinder_flags));
        loc_metrics.add(t, localiser.estimate(), sim.truth().X_WB, o.mode == control::Mode::Teleoperation);
        if (ts)
          ts->write(t, sim.truth(), localiser.estimate(), localiser.covariance(), o, delivered, injector.activeMask(t),
                    sim.inContact());
      }
    }
    if (rawlog) rawlog->writeFrame(delivered, spec.robot.sensors, sim.truth().X_WB, t);
    sim.step(robot.command(), dt);
    injector.apply(sim.sensors(), sim.time_s(), delivered);
    updateLocalisation();
    min_clearance = std::min(min_clearance, sim.clearance_m(kClearanceSearch_m));
    const double e = goalDistance();
    acc.add(metrics::RunSample{sim.time_s(), e, std::abs(localiser.speed_mps())});
    if (e <= spec.controller.goal_reach_tolerance_m) break;
    // A latched emergency stop with the robot at rest ends the motion for good: the robot stands
    // still until Tmax. The rest of the run is not simulated; the indices count it as the study
    // defines them (e at its last value, v = 0, over [0, Tmax]). This saves a large share of a
    // failure sweep, in which runs that end at a bumper stop would otherwise simulate to Tmax.
    if (result.emergency_stop && sim.truth().left_wheel_mps == 0.0 && sim.truth().right_wheel_mps == 0.0) {
      for (long j = k + 1; j < max_steps && !acc.done(); ++j) acc.add(metrics::RunSample{(j + 1) * dt, e, 0.0});
      result.stopped_at_s = sim.time_s();
      break;
    }
  }

  result.indices = acc.finish();
  result.collisions = sim.collisions();
  result.min_clearance_m = min_clearance;
  result.duration_s = sim.time_s();
  if (std::isfinite(result.stopped_at_s)) {  // the robot stood still, e-stopped, until Tmax
    result.duration_s = max_steps * dt;
    result.mode_time_s[control::toString(control::Mode::EmergencyStop)] += result.duration_s - result.stopped_at_s;
  }
  result.final_goal_distance_m = goalDistance();
  result.detection = scorer.finish();
  const auto loc = loc_metrics.summary();
  result.loc_rmse_m = loc.loc_rmse_m;
  result.loc_max_error_m = loc.loc_max_error_m;
  result.handover_t_s = loc.handover_t_s;
  result.handover_latency_s = std::isfinite(first_gps_fault_s) && std::isfinite(loc.handover_t_s)
                                  ? loc.handover_t_s - first_gps_fault_s
                                  : std::nan("");
  result.teleop_distance_m = loc.teleop_distance_m;
  result.teleop_time_s = loc.teleop_time_s;

  if (!outputs.dir.empty()) {
    std::ofstream(outputs.dir + "/summary.json") << summaryJson(result) << "\n";
    std::ofstream(outputs.dir + "/provenance.json") << provenanceJson(spec, run, outputs.command_line) << "\n";
  }
  return result;
}

std::string summaryJson(const RunResult& r) {
  Json j;
  j["name"] = r.name;
  j["controller"] = r.controller;
  j["seed"] = r.seed;
  j["reached"] = r.indices.reached;
  j["E_m2s"] = finiteOrNull(r.indices.E_m2s);
  j["S_mps"] = finiteOrNull(r.indices.S_mps);
  j["s_m"] = finiteOrNull(r.indices.s_m);
  j["T_s"] = finiteOrNull(r.indices.T_s);
  j["vmax_mps"] = finiteOrNull(r.indices.vmax_mps);
  j["vmean_mps"] = finiteOrNull(r.indices.vmean_mps);
  j["collisions"] = r.collisions;
  j["min_clearance_m"] = finiteOrNull(r.min_clearance_m);
  j["duration_s"] = r.duration_s;
  j["final_goal_distance_m"] = r.final_goal_distance_m;
  j["emergency_stop"] = r.emergency_stop;
  j["stopped_at_s"] = finiteOrNull(r.stopped_at_s);
  j["aborted"] = r.aborted;
  j["handovers"] = r.handovers;
  j["behaviour_switches"] = r.behaviour_switches;
  j["behaviour_time_s"] = r.behaviour_time_s;
  j["mode_time_s"] = r.mode_time_s;
  j["control_steps"] = r.control_steps;
  if (r.controller.rfind("path_tracker", 0) == 0) {
    j["plan_found"] = r.plan_found;
    j["plan_length_m"] = finiteOrNull(r.plan_length_m);
  }
  const auto& d = r.detection;
  j["loc_rmse_m"] = finiteOrNull(r.loc_rmse_m);
  j["loc_max_error_m"] = finiteOrNull(r.loc_max_error_m);
  j["handover_t_s"] = finiteOrNull(r.handover_t_s);
  j["handover_latency_s"] = finiteOrNull(r.handover_latency_s);
  j["handover_reason"] = r.handover_reason;
  j["teleop_distance_m"] = r.teleop_distance_m;
  j["teleop_time_s"] = r.teleop_time_s;
  j["faults_injected"] = d.faults_injected;
  j["detection"] = {{"detectable", d.detectable},
                    {"detected", d.detected},
                    {"missed_detections", d.missed},
                    {"false_alarms", d.false_alarms},
                    {"undetectable_by_design", d.undetectable_by_design},
                    {"latency_mean_s", finiteOrNull(d.latency_mean_s)},
                    {"latency_max_s", finiteOrNull(d.latency_max_s)}};
  return j.dump(2);
}

namespace {

/// The six indices of the study in table order, with their summary.json keys.
struct IndexColumn {
  const char* key;
  const char* header;
  int width;
  int precision;
  double (*get)(const metrics::QualityIndices&);
};
const IndexColumn kIndexColumns[] = {
    {"E_m2s", "E[m2s]", 10, 0, [](const metrics::QualityIndices& q) { return q.E_m2s; }},
    {"S_mps", "S[m/s]", 9, 3, [](const metrics::QualityIndices& q) { return q.S_mps; }},
    {"s_m", "s[m]", 8, 1, [](const metrics::QualityIndices& q) { return q.s_m; }},
    {"T_s", "T[s]", 8, 1, [](const metrics::QualityIndices& q) { return q.T_s; }},
    {"vmax_mps", "vmax[m/s]", 11, 2, [](const metrics::QualityIndices& q) { return q.vmax_mps; }},
    {"vmean_mps", "vmean[m/s]", 11, 3, [](const metrics::QualityIndices& q) { return q.vmean_mps; }},
};

double referenceValue(const std::optional<ReferenceIndices>& ref, const char* key) {
  if (!ref) return std::nan("");
  const auto it = ref->values.find(key);
  return it == ref->values.end() ? std::nan("") : it->second;
}

}  // namespace

std::string formatResultsTable(const ExperimentSpec& spec, const std::vector<RunResult>& results) {
  std::ostringstream os;
  auto cell = [&os](double v, int w, int prec) {
    if (std::isnan(v))
      os << std::setw(w) << "-";
    else if (!std::isfinite(v))
      os << std::setw(w) << "inf";
    else
      os << std::setw(w) << std::fixed << std::setprecision(prec) << v;
  };
  auto referenceOf = [&spec](const std::string& run_name) -> std::optional<ReferenceIndices> {
    for (const RunSpec& r : spec.runs)
      if (r.name == run_name) return r.reference;
    return std::nullopt;
  };

  os << std::left << std::setw(22) << "run" << std::right;
  for (const auto& c : kIndexColumns) os << std::setw(c.width) << c.header;
  os << std::setw(9) << "reached" << std::setw(11) << "collisions" << std::setw(14) << "min_clear[m]" << "\n";
  os << std::string(113, '-') << "\n";
  for (const RunResult& r : results) {
    os << std::left << std::setw(22) << r.name << std::right;
    for (const auto& c : kIndexColumns) cell(c.get(r.indices), c.width, c.precision);
    os << std::setw(9) << (r.indices.reached ? "yes" : "no") << std::setw(11) << r.collisions;
    cell(r.min_clearance_m, 14, 2);
    os << "\n";
    const auto ref = referenceOf(r.name);
    if (!ref) continue;
    os << std::left << std::setw(22) << ("  " + ref->source).substr(0, 21) << std::right;
    for (const auto& c : kIndexColumns) cell(referenceValue(ref, c.key), c.width, c.precision);
    os << "\n" << std::left << std::setw(22) << "  difference" << std::right;
    for (const auto& c : kIndexColumns) {
      const double ours = c.get(r.indices), theirs = referenceValue(ref, c.key);
      std::ostringstream d;
      if (std::isfinite(ours) && std::isfinite(theirs) && theirs != 0.0)
        d << std::showpos << std::fixed << std::setprecision(1) << 100.0 * (ours - theirs) / theirs << "%";
      else
        d << "-";
      os << std::setw(c.width) << d.str();
    }
    os << "\n";
  }

  // Do the runs order like the study's? For each index and each pair of runs that both have a
  // reference, compare the sign of (run i - run j) with the sign of (reference i - reference j).
  std::vector<std::size_t> with_ref;
  for (std::size_t i = 0; i < results.size(); ++i)
    if (referenceOf(results[i].name)) with_ref.push_back(i);
  if (with_ref.size() >= 2) {
    int total_match = 0, total = 0;
    os << "\nordering vs the reference (pairs of runs whose index order matches):";
    for (const auto& c : kIndexColumns) {
      int match = 0, n = 0;
      for (std::size_t a = 0; a < with_ref.size(); ++a) {
        for (std::size_t b = a + 1; b < with_ref.size(); ++b) {
          const RunResult& ra = results[with_ref[a]];
          const RunResult& rb = results[with_ref[b]];
          const double oa = c.get(ra.indices), ob = c.get(rb.indices);
          const double ta = referenceValue(referenceOf(ra.name), c.key), tb = referenceValue(referenceOf(rb.name), c.key);
          if (std::isnan(ta) || std::isnan(tb)) continue;
          ++n;
          const int sign_ours = (oa > ob) - (oa < ob), sign_ref = (ta > tb) - (ta < tb);
          match += sign_ours == sign_ref ? 1 : 0;
        }
      }
      os << "  " << c.key << " " << match << "/" << n;
      total_match += match;
      total += n;
    }
    os << "\n  total: " << total_match << " of " << total << " pairwise orderings match\n";
  }
  return os.str();
}

}  // namespace ibis::experiment
