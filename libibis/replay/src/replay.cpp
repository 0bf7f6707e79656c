#include "ibis/replay/replay.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <limits>

#include "ibis/experiment/observers.h"
#include "ibis/io/yaml.h"
#include "replay_loop.h"

namespace ibis::replay {
namespace {

using Json = nlohmann::ordered_json;

Json finiteOrNull(double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); }

double firstGpsOnset(const std::vector<faults::FaultSpec>& faults) {
  double t = std::numeric_limits<double>::infinity();
  for (const auto& f : faults)
    if (f.id.kind == SensorKind::Gps) t = std::min(t, f.onset_s);
  return t;
}

Json passJson(const ReplayPass& p) {
  const experiment::RunResult& r = p.result;
  const auto& d = r.detection;
  const Json detection = {{"detectable", d.detectable},
                          {"detected", d.detected},
                          {"missed_detections", d.missed},
                          {"false_alarms", d.false_alarms},
                          {"undetectable_by_design", d.undetectable_by_design},
                          {"undetectable_flagged", d.undetectable_flagged},
                          {"latency_mean_s", finiteOrNull(d.latency_mean_s)},
                          {"latency_max_s", finiteOrNull(d.latency_max_s)}};
  return Json{{"controller", p.controller ? "ibis" : "none (GPS-only log: localisation and GPS integrity only)"},
              {"control_steps", r.control_steps},
              {"goal_reached_s", p.goal_reached_s >= 0.0 ? Json(p.goal_reached_s) : Json(nullptr)},
              {"handovers", r.handovers},
              {"handover_t_s", finiteOrNull(r.handover_t_s)},
              {"handover_reason", r.handover_reason},
              {"behaviour_switches", r.behaviour_switches},
              {"behaviour_time_s", r.behaviour_time_s},
              {"mode_time_s", r.mode_time_s},
              {"emergency_stop", r.emergency_stop},
              {"loc_rmse_m", finiteOrNull(r.loc_rmse_m)},
              {"loc_max_error_m", finiteOrNull(r.loc_max_error_m)},
              {"faults_injected", d.faults_injected},
              {"detection", detection}};
}

Json logJson(const RecordedLog& log, const SensorSuiteSpec& sensors) {
  Json j;
  j["path"] = log.path;
  j["entries"] = log.entries;
  j["format"] = log.format;
  j["read"] = toString(log.end);
  if (!log.end_message.empty()) j["read_message"] = log.end_message;
  j["exact_step_records"] = log.exact;
  j["synthetic_time"] = log.synthetic_time;
  j["labels"] = log.label_source;
  Json cov = Json::object(), rates = Json::object();
  const SensorRegistry reg(sensors);
  for (const SensorInfo& s : reg.all()) {
    cov[s.name] = matchedCount(log, sensors, s.id);
    if (log.duration_s > 0.0 && cov[s.name].get<long>() > 1)
      rates[s.name] = static_cast<double>(cov[s.name].get<long>() - 1) / log.duration_s;
  }
  cov[kGroundTruth] = log.truth_matched;
  j["observed_rate_hz"] = rates;
  j["scan"] = {{"beams_recorded", log.scan_beams_recorded},
               {"beams_model", sensors.scanner.beams},
               {"model_beams_covered_fraction", log.scan_coverage}};
  j["coverage"] = cov;
  j["skipped_classes"] = log.skipped;
  j["unmatched_observations"] = log.unmatched;
  return j;
}

}  // namespace

ReplaySetup setupFromFiles(const std::string& robot_file, const std::string& controller_file) {
  ReplaySetup s;
  s.spec.name = "replay";
  s.spec.robot_file = robot_file;
  s.spec.robot = sensors::loadRobot(robot_file);
  if (!controller_file.empty()) {
    s.spec.controller_file = controller_file;
    s.spec.controller = control::loadControllerParams(controller_file);
  }
  return s;
}

ReplaySetup setupFromExperiment(const std::string& experiment_file) {
  ReplaySetup s;
  s.spec = experiment::loadExperiment(experiment_file);
  s.from_experiment = true;
  s.goal = s.spec.goal_m;
  s.goal_source = "experiment " + experiment_file;
  if (!s.spec.runs.empty()) {
    s.recorded = s.spec.runs.front().faults;  // already in the recording: scored, not injected again
    s.seed = s.spec.runs.front().seed;
  }
  return s;
}

std::vector<faults::FaultSpec> loadFaultFile(const std::string& path, const SensorSuiteSpec& sensors,
                                             const RecordedLog& log) {
  const io::Node root = io::Node::loadFile(path);
  root.expectMap();
  root.allowKeys({"faults"});
  std::vector<faults::FaultSpec> list = faults::parseFaults(root.at("faults"), sensors);
  for (const faults::FaultSpec& f : list)
    if (matchedCount(log, sensors, f.id) == 0)
      throw ConfigError(f.where, "sensor '" + f.sensor + "' has no observations in " + log.path +
                                     " (bound by " + log.label_source + "): nothing to inject into");
  return list;
}

ReplayPass runReplay(const RecordedLog& log, const ReplaySetup& setup, bool with_faults,
                     const std::string& timeseries_path) {
  ReplayPass pass;
  ReplayLoop loop(log, setup, with_faults, pass);
  const auto& det = setup.spec.controller.detection;
  std::vector<faults::FaultSpec> scored = setup.recorded;
  if (with_faults) scored.insert(scored.end(), setup.injected.begin(), setup.injected.end());
  experiment::ModeObserver modes;
  experiment::DetectionObserver detection(scored, setup.spec.robot.sensors,
                                          faults::DetectorThresholds{det.silence_timeout_periods, det.silence_margin_s,
                                                                     det.scanner_sentinel_fraction});
  experiment::LocalisationObserver localisation(firstGpsOnset(scored));
  loop.addObserver(modes);
  loop.addObserver(detection);
  loop.addObserver(localisation);
  std::unique_ptr<experiment::TimeseriesObserver> ts;
  if (!timeseries_path.empty()) {
    ts = std::make_unique<experiment::TimeseriesObserver>(timeseries_path, setup.spec.robot.sensors);
    loop.addObserver(*ts);
  }
  loop.run();
  return pass;
}

Divergence divergence(const std::vector<CommandSample>& a, const std::vector<CommandSample>& b) {
  Divergence d;
  const std::size_t n = std::max(a.size(), b.size());
  if (n == 0) return d;
  double sum2 = 0.0;
  std::size_t mismatched = 0;
  for (std::size_t i = 0; i < n; ++i) {
    // A pass that stopped earlier (goal reached) commands nothing: zero.
    const CommandSample none{i < a.size() ? a[i].t_s : b[i].t_s, {0.0, 0.0}, {}, control::Mode::GoalReached};
    const CommandSample& x = i < a.size() ? a[i] : none;
    const CommandSample& y = i < b.size() ? b[i] : none;
    const double dl = std::abs(x.command.left_mps - y.command.left_mps);
    const double dr = std::abs(y.command.right_mps - x.command.right_mps);
    if (!std::isfinite(dl) || !std::isfinite(dr)) continue;  // no controller (GPS-only)
    sum2 += 0.5 * (dl * dl + dr * dr);
    d.max_mps = std::max({d.max_mps, dl, dr});
    if (!d.first_s && std::max(dl, dr) > kDivergenceThreshold_mps) d.first_s = x.t_s;
    if (x.behaviour != y.behaviour || x.mode != y.mode) ++mismatched;
  }
  d.rms_mps = std::sqrt(sum2 / static_cast<double>(n));
  d.behaviour_mismatch_fraction = static_cast<double>(mismatched) / static_cast<double>(n);
  return d;
}

std::vector<std::string> rateWarnings(const RecordedLog& log, const SensorSuiteSpec& sensors) {
  std::vector<std::string> out;
  if (log.duration_s <= 0.0) return out;
  const SensorRegistry reg(sensors);
  for (const SensorInfo& s : reg.all()) {
    const long n = matchedCount(log, sensors, s.id);
    if (!isEnvironmental(s.id.kind) || n < 2 || s.rate_hz <= 0.0) continue;
    const double rate_hz = static_cast<double>(n - 1) / log.duration_s;
    if (rate_hz < 0.5 * s.rate_hz)
      out.push_back(s.name + " is logged at " + std::to_string(rate_hz) + " Hz, the robot file says " +
                    std::to_string(s.rate_hz) + " Hz: failure detection will take its gaps for silence");
  }
  return out;
}

std::string replaySummaryJson(const RecordedLog& log, const ReplaySetup& setup, const ReplayPass& nominal,
                              const ReplayPass* faulted, const Divergence* div) {
  Json j;
  j["steps"] = nominal.commands.size();
  j["log_duration_s"] = log.duration_s;
  j["log"] = logJson(log, setup.spec.robot.sensors);
  j["coverage"] = j["log"]["coverage"];
  j["pose_source"] = nominal.pose_source;
  j["goal"] = {nominal.goal.x(), nominal.goal.y()};
  j["goal_source"] = nominal.goal_source;
  j["seed"] = setup.seed;
  const ReplayPass& scored = faulted != nullptr ? *faulted : nominal;
  j["handovers"] = scored.result.handovers;
  j["faults_injected"] = scored.result.detection.faults_injected;
  j["detection"] = passJson(scored)["detection"];
  j["nominal"] = passJson(nominal);
  if (faulted != nullptr) j["faulted"] = passJson(*faulted);
  if (div != nullptr) {
    j["divergence_rms_mps"] = div->rms_mps;
    j["divergence_max_mps"] = div->max_mps;
    j["first_divergence_s"] = div->first_s ? Json(*div->first_s) : Json(nullptr);
    j["divergence_threshold_mps"] = kDivergenceThreshold_mps;
    j["behaviour_mismatch_fraction"] = div->behaviour_mismatch_fraction;
  }
  return j.dump(2);
}

}  // namespace ibis::replay
