#include "ibis/experiment/runner.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <limits>
#include <memory>
#include <sstream>

#include "ibis/control/teleop_script.h"
#include "ibis/experiment/provenance.h"
#include "ibis/experiment/simulation.h"
#include "ibis/mrpt/ibis_navigator.h"
#include "ibis/mrpt/rawlog_writer.h"
#include "sim_robot_interface.h"

namespace ibis::experiment {
namespace {

using Json = nlohmann::ordered_json;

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
    out_ << "t_s,x_m,y_m,yaw_rad,speed_mps,goal_distance_m,goal_heading_error_rad,nearest_obstacle_m";
    for (int j = 1; j <= 4; ++j) out_ << ",u_L" << j << "_mps,u_R" << j << "_mps";
    out_ << ",u_L_mps,u_R_mps,wheel_L_mps,wheel_R_mps,c1,c2,c3,c4,water_tank,behaviour,mode";
    for (const auto& b : beams_) out_ << ",scan_" << b.first << "_m";
    for (const auto& r : spec.rangefinders) out_ << ",rf_" << r.name << "_m";
    out_ << ",bumper_contact,body_contact,scanner_failed,rangefinders_failed\n";
  }
  void write(double t_s, const robot::PlatformState& truth, const control::ControllerOutput& o, const SensorFrame& f,
             const control::SensorHealth& h, bool body_contact) {
    out_ << t_s << ',' << truth.X_WB.x_m << ',' << truth.X_WB.y_m << ',' << truth.X_WB.yaw_rad << ',' << truth.v_mps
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
    out_ << ',' << bumper << ',' << body_contact << ',' << h.scanner_failed << ',' << h.failedRangefinders() << '\n';
  }

 private:
  std::ofstream out_;
  std::vector<std::pair<std::string, int>> beams_;
};

}  // namespace

RunResult runOne(const ExperimentSpec& spec, const RunSpec& run, const RunOutputs& outputs) {
  RunResult result;
  result.name = run.name;
  result.seed = run.seed;

  const Rng run_rng = Rng(run.seed).child("run/" + run.name);
  Simulation sim(spec.world, spec.robot, spec.start, run_rng);
  std::unique_ptr<control::TeleopScript> teleop;
  if (!spec.op.teleop_file.empty()) teleop = std::make_unique<control::TeleopScript>(control::TeleopScript::loadFile(spec.op.teleop_file));

  mrptnav::SimulatedClock clock(0.0);
  SimRobotInterface robot(sim, teleop.get());
  mrptnav::IbisNavigator nav(robot, spec.controller, spec.robot.sensors, spec.robot.platform.track_m);
  nav.initialize();

  std::unique_ptr<TimeseriesWriter> ts;
  std::unique_ptr<mrpt_glue::RawlogWriter> rawlog;
  if (!outputs.dir.empty()) {
    std::filesystem::create_directories(outputs.dir);
    ts = std::make_unique<TimeseriesWriter>(outputs.dir + "/timeseries.csv", spec.robot.sensors);
  }
  if (!outputs.rawlog_file.empty()) {
    rawlog = std::make_unique<mrpt_glue::RawlogWriter>(outputs.rawlog_file, "ibis run " + spec.name + "/" + run.name +
                                                                               " seed " + std::to_string(run.seed));
  }
  if (!outputs.navlog_file.empty()) nav.enableNavlog(outputs.navlog_file);

  if (spec.op.start_mode == "teleoperation") nav.requestTeleoperation("experiment starts in teleoperation");
  nav.navigateTo(spec.goal_m, spec.controller.goal_reach_tolerance_m);

  const double dt = spec.dt_s;
  const long control_every = std::max(1L, std::lround(1.0 / (spec.controller.control_rate_hz * dt)));
  const long max_steps = std::lround(spec.t_max_s / dt);
  metrics::IndexAccumulator acc(dt, spec.failure_t_s, spec.controller.goal_reach_tolerance_m, spec.t_max_s);
  double min_clearance = std::numeric_limits<double>::infinity();
  control::Mode prev_mode = control::Mode::Semiautonomy;
  control::Behaviour prev_beh = control::Behaviour::GoToGoalAvoid;
  double control_period = control_every * dt;

  auto goalDistance = [&] { return (sim.truth().X_WB.position() - spec.goal_m).norm(); };
  for (long k = 0; k < max_steps; ++k) {
    const double t = k * dt;
    if (k % control_every == 0) {
      clock.set(t);
      nav.navigationStep();
      ++result.control_steps;
      if (nav.hasOutput()) {
        const auto& o = nav.lastOutput();
        result.behaviour_time_s[control::toString(o.behaviour)] += control_period;
        result.mode_time_s[control::toString(o.mode)] += control_period;
        if (o.behaviour != prev_beh) ++result.behaviour_switches;
        if (o.mode == control::Mode::Teleoperation && prev_mode == control::Mode::Semiautonomy) ++result.handovers;
        if (o.mode == control::Mode::EmergencyStop) result.emergency_stop = true;
        if (o.mode == control::Mode::Aborted) result.aborted = true;
        prev_beh = o.behaviour;
        prev_mode = o.mode;
        if (ts) ts->write(t, sim.truth(), o, sim.sensors(), robot.health(), sim.inContact());
      }
    }
    if (rawlog) rawlog->writeFrame(sim.sensors(), spec.robot.sensors, sim.truth().X_WB, t);
    sim.step(robot.command(), dt);
    min_clearance = std::min(min_clearance, sim.clearance_m());
    const double e = goalDistance();
    acc.add(metrics::RunSample{sim.time_s(), e, std::abs(sim.truth().v_mps)});
    if (e <= spec.controller.goal_reach_tolerance_m) break;
  }

  result.indices = acc.finish();
  result.collisions = sim.collisions();
  result.min_clearance_m = min_clearance;
  result.duration_s = sim.time_s();
  result.final_goal_distance_m = goalDistance();

  if (!outputs.dir.empty()) {
    std::ofstream(outputs.dir + "/summary.json") << summaryJson(result) << "\n";
    std::ofstream(outputs.dir + "/provenance.json") << provenanceJson(spec, run, outputs.command_line) << "\n";
  }
  return result;
}

std::string summaryJson(const RunResult& r) {
  Json j;
  j["name"] = r.name;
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
  j["aborted"] = r.aborted;
  j["handovers"] = r.handovers;
  j["behaviour_switches"] = r.behaviour_switches;
  j["behaviour_time_s"] = r.behaviour_time_s;
  j["mode_time_s"] = r.mode_time_s;
  j["control_steps"] = r.control_steps;
  return j.dump(2);
}

std::string formatResultsTable(const ExperimentSpec& spec, const std::vector<RunResult>& results) {
  std::ostringstream os;
  auto num = [&os](double v, int w, int prec) {
    if (std::isfinite(v))
      os << std::setw(w) << std::fixed << std::setprecision(prec) << v;
    else
      os << std::setw(w) << "inf";
  };
  os << std::left << std::setw(14) << "run" << std::right << std::setw(10) << "E[m2s]" << std::setw(9) << "S[m/s]"
     << std::setw(8) << "s[m]" << std::setw(8) << "T[s]" << std::setw(11) << "vmax[m/s]" << std::setw(11)
     << "vmean[m/s]" << std::setw(9) << "reached" << std::setw(11) << "collisions" << std::setw(14)
     << "min_clear[m]" << "\n";
  os << std::string(105, '-') << "\n";
  for (const RunResult& r : results) {
    os << std::left << std::setw(14) << r.name << std::right;
    num(r.indices.E_m2s, 10, 0);
    num(r.indices.S_mps, 9, 3);
    num(r.indices.s_m, 8, 1);
    num(r.indices.T_s, 8, 1);
    num(r.indices.vmax_mps, 11, 2);
    num(r.indices.vmean_mps, 11, 3);
    os << std::setw(9) << (r.indices.reached ? "yes" : "no") << std::setw(11) << r.collisions;
    num(r.min_clearance_m, 14, 2);
    os << "\n";
  }
  if (spec.reference && !results.empty()) {
    const auto& ref = spec.reference->values;
    auto refv = [&ref](const char* k) {
      const auto it = ref.find(k);
      return it == ref.end() ? std::nan("") : it->second;
    };
    os << std::left << std::setw(14) << spec.reference->source.substr(0, 13) << std::right;
    num(refv("E_m2s"), 10, 0);
    num(refv("S_mps"), 9, 3);
    num(refv("s_m"), 8, 1);
    num(refv("T_s"), 8, 1);
    num(refv("vmax_mps"), 11, 2);
    num(refv("vmean_mps"), 11, 3);
    os << "\n";
    const metrics::QualityIndices& q = results.front().indices;
    // Relative difference of the first run against the reference, in the column of each index.
    auto rel = [&](double ours, const char* key, int width) {
      const double r = refv(key);
      std::ostringstream cell;
      if (std::isfinite(ours) && std::isfinite(r) && r != 0.0)
        cell << std::showpos << std::fixed << std::setprecision(1) << 100.0 * (ours - r) / r << "%";
      else
        cell << "-";
      os << std::setw(width) << cell.str();
    };
    os << std::left << std::setw(14) << "difference" << std::right;
    rel(q.E_m2s, "E_m2s", 10);
    rel(q.S_mps, "S_mps", 9);
    rel(q.s_m, "s_m", 8);
    rel(q.T_s, "T_s", 8);
    rel(q.vmax_mps, "vmax_mps", 11);
    rel(q.vmean_mps, "vmean_mps", 11);
    os << "   (first run vs " << spec.reference->source << ")\n";
  }
  return os.str();
}

}  // namespace ibis::experiment
