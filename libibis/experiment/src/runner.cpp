#include "ibis/experiment/runner.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <limits>
#include <memory>
#include <sstream>

#include "ibis/core/error.h"
#include "ibis/experiment/closed_loop.h"
#include "ibis/experiment/controllers.h"
#include "ibis/experiment/observers.h"
#include "ibis/experiment/provenance.h"
#include "ibis/io/files.h"
#include "ibis/navigation/baselines.h"
#include "ibis/sim/simulation.h"

namespace ibis::experiment {
namespace {

using Json = nlohmann::ordered_json;

Json finiteOrNull(double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); }

/// Start of the vmax window (the study's t0): the experiment's failure_t_s, else the earliest
/// fault onset of the run, 0 without faults.
double failureTime(const ExperimentSpec& spec, const RunSpec& run) {
  if (spec.failure_t_s) return *spec.failure_t_s;
  double t = run.faults.empty() ? 0.0 : run.faults.front().onset_s;
  for (const auto& f : run.faults) t = std::min(t, f.onset_s);
  return t;
}

double firstGpsFault(const RunSpec& run) {
  double t = std::numeric_limits<double>::infinity();
  for (const auto& f : run.faults)
    if (f.id.kind == SensorKind::Gps) t = std::min(t, f.onset_s);
  return t;
}

/// Where MRPT's reactive navigator caches its PTG collision grids (4 MB, reused across runs).
std::string ptgCacheDir() { return navigation::defaultPtgCacheDir(); }

}  // namespace

RunResult runOne(const ExperimentSpec& spec, const RunSpec& run, const RunOutputs& outputs) {
  RunResult result;
  result.name = run.name;
  result.seed = run.seed;
  ClosedLoop loop(spec, run, result, ptgCacheDir());

  const auto& det = spec.controller.detection;
  IndexObserver indices(spec.dt_s, failureTime(spec, run), spec.controller.goal_reach_tolerance_m, spec.t_max_s,
                        spec.robot.platform.footprint(), spec.index_source == IndexSource::Truth);
  ModeObserver modes;
  DetectionObserver detection(run.faults, spec.robot.sensors,
                              faults::DetectorThresholds{det.silence_timeout_periods, det.silence_margin_s,
                                                         det.scanner_sentinel_fraction});
  LocalisationObserver localisation(firstGpsFault(run));
  for (LoopObserver* o : std::initializer_list<LoopObserver*>{&indices, &modes, &detection, &localisation})
    loop.addObserver(*o);
  std::unique_ptr<TimeseriesObserver> timeseries;
  std::unique_ptr<RawlogObserver> rawlog;
  if (!outputs.dir.empty()) {
    io::createDirectories(outputs.dir);
    if (outputs.timeseries != TimeseriesColumns::none) {
      timeseries = std::make_unique<TimeseriesObserver>(outputs.dir + "/timeseries.csv", spec.robot.sensors,
                                                        outputs.timeseries);
      loop.addObserver(*timeseries);
    }
  }
  if (!outputs.rawlog_file.empty()) {
    rawlog = std::make_unique<RawlogObserver>(
        outputs.rawlog_file, "ibis run " + spec.name + "/" + run.name + " seed " + std::to_string(run.seed),
        spec.robot.sensors);
    loop.addObserver(*rawlog);
  }
  if (!outputs.navlog_file.empty() && !loop.driver().enableNavlog(outputs.navlog_file))
    throw ConfigError(Where{"<command line>", 0, "--navlog"},
                      "only the ibis controller writes a navlog; run '" + run.name + "' is driven by " + result.controller);

  loop.run();
  if (!outputs.navlog_file.empty()) loop.driver().closeNavlog();  // a navlog that cannot be written whole: exit 1

  const LoopEndInfo end = loop.end();
  result.collisions = loop.simulation().collisions();
  result.duration_s = end.why == LoopEnd::StoppedAtRest ? static_cast<double>(end.max_steps) * end.dt_s
                                                       : loop.time_s();
  const Vec2 final_position = spec.index_source == IndexSource::Truth ? loop.truth()->X_WB.position()
                                                                       : loop.estimate().position();
  result.final_goal_distance_m = (final_position - spec.goal_m).norm();
  result.checks = spec.checks.enabled;
  result.end = toString(end.why);
  result.fell = end.why == LoopEnd::Fell;
  result.out_of_bounds = end.why == LoopEnd::OutOfBounds;
  result.stuck = end.why == LoopEnd::Stuck;
  if (!outputs.dir.empty()) {
    io::writeFileAtomically(outputs.dir + "/summary.json", summaryJson(result) + "\n");
    io::writeFileAtomically(outputs.dir + "/provenance.json", provenanceJson(spec, run, outputs.command_line) + "\n");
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
  if (r.checks) {
    j["end"] = r.end;
    j["fell"] = r.fell;
    j["out_of_bounds"] = r.out_of_bounds;
    j["stuck"] = r.stuck;
  }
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
    os << "\n" << std::left << std::setw(22) << (ref->fitted ? "  difference (fitted)" : "  difference") << std::right;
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
  bool any_fitted = false;
  for (const RunResult& r : results)
    if (const auto ref = referenceOf(r.name)) any_fitted = any_fitted || ref->fitted;
  if (any_fitted)
    os << "\n(fitted): the controller's free gains were calibrated to this reference (ibis calibrate), so its\n"
          "difference shows the quality of the fit; the other differences are predictions.\n";
  return os.str();
}

}  // namespace ibis::experiment
