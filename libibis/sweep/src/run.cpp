#include "ibis/sweep/run.h"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "ibis/core/format.h"
#include "ibis/experiment/runner.h"
#include "ibis/io/csv.h"
#include "ibis/io/files.h"
#include "ibis/sweep/aggregate.h"
#include "ibis/sweep/executor.h"

namespace ibis::sweep {

const std::vector<std::string>& resultColumns() {
  static const std::vector<std::string> cols = {
      "episode", "world", "failed_sensors", "n_failed", "fault", "onset_s", "seed",
      "reached", "E_m2s", "S_mps", "s_m", "T_s", "vmax_mps", "vmean_mps", "collisions", "min_clearance_m",
      "duration_s", "final_goal_distance_m", "emergency_stop", "aborted", "handovers", "behaviour_switches",
      "faults_injected", "detected", "missed_detections", "false_alarms", "detection_latency_mean_s"};
  return cols;
}

namespace {

/// A results.csv cell: 9 significant digits, empty for NaN (no value), "inf" for a missed goal.
std::string num(double v) { return std::isnan(v) ? "" : format::general(v, 9); }

std::string resultRow(const SweepSpec& spec, const Episode& e, const experiment::RunResult& r) {
  std::ostringstream os;
  os << e.index << ',' << spec.world_names[e.base] << ',' << failureSetName(e.failed_sensors) << ','
     << e.failed_sensors.size() << ',' << '"' << spec.fault_template_names[e.fault_template] << '"' << ','
     << num(e.onset_s) << ',' << e.run.seed << ',' << (r.indices.reached ? 1 : 0) << ',' << num(r.indices.E_m2s)
     << ',' << num(r.indices.S_mps) << ',' << num(r.indices.s_m) << ',' << num(r.indices.T_s) << ','
     << num(r.indices.vmax_mps) << ',' << num(r.indices.vmean_mps) << ',' << r.collisions << ','
     << num(r.min_clearance_m) << ',' << num(r.duration_s) << ',' << num(r.final_goal_distance_m) << ','
     << (r.emergency_stop ? 1 : 0) << ',' << (r.aborted ? 1 : 0) << ',' << r.handovers << ','
     << r.behaviour_switches << ',' << r.detection.faults_injected << ',' << r.detection.detected << ','
     << r.detection.missed << ',' << r.detection.false_alarms << ',' << num(r.detection.latency_mean_s);
  return os.str();
}

std::string header() {
  std::string h;
  for (const auto& c : resultColumns()) h += (h.empty() ? "" : ",") + c;
  return h;
}

/// Number of complete rows already in results.csv; a torn last row (an interrupted write) is cut off.
std::size_t completedRows(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return 0;
  io::CsvReader reader(in);
  std::vector<std::string> fields;
  if (!reader.next(fields) || !reader.complete()) return 0;
  if (fields != resultColumns())
    throw ConfigError(Where{file, 1, ""}, "results.csv has other columns than this version of ibis writes; use another --out");
  std::size_t rows = 0;
  std::streamoff good_end = reader.endOfLastComplete();
  while (reader.next(fields) && reader.complete() && fields.size() == resultColumns().size()) {
    ++rows;
    good_end = reader.endOfLastComplete();
  }
  in.close();
  std::filesystem::resize_file(file, static_cast<std::uintmax_t>(good_end));
  return rows;
}

void drawProgress(std::size_t done, std::size_t total, double elapsed_s, std::size_t done_here) {
  const int width = 30;
  const double frac = total ? static_cast<double>(done) / total : 1.0;
  const int filled = static_cast<int>(frac * width);
  const double rate = elapsed_s > 0 ? done_here / elapsed_s : 0.0;
  const double left = rate > 0 ? (total - done) / rate : 0.0;
  std::fprintf(stderr, "\r[%s%s] %zu/%zu episodes, %.1f/s, %dm%02ds left ", std::string(filled, '=').c_str(),
               std::string(width - filled, ' ').c_str(), done, total, rate, static_cast<int>(left) / 60,
               static_cast<int>(left) % 60);
  std::fflush(stderr);
}

}  // namespace

SweepReport runSweep(const SweepSpec& spec, const SweepOptions& opt) {
  namespace fs = std::filesystem;
  io::createDirectories(opt.out_dir);
  const std::string results_file = opt.out_dir + "/results.csv";
  const std::string timings_file = opt.out_dir + "/timings.csv";
  SweepReport report;
  report.episodes_total = spec.episodes.size();
  std::size_t start = 0;
  if (opt.resume) {
    start = completedRows(results_file);
  } else if (fs::exists(results_file)) {
    fs::remove(results_file);
  }
  report.episodes_skipped = start;
  std::ofstream results(results_file, std::ios::app | std::ios::binary);
  if (start == 0) results << header() << '\n' << std::flush;
  std::ofstream timings(timings_file, opt.resume ? std::ios::app : std::ios::trunc);
  if (!opt.resume || fs::file_size(timings_file) == 0) timings << "episode,worker,wall_s\n" << std::flush;
  if (!results || !timings) throw io::OutputError(results ? timings_file : results_file, "cannot open for writing");

  std::vector<std::size_t> tasks;
  for (std::size_t i = start; i < spec.episodes.size(); ++i) tasks.push_back(i);
  const auto t0 = std::chrono::steady_clock::now();
  const bool bar = opt.progress && isatty(STDERR_FILENO);
  ExecutorOptions eo;
  eo.jobs = opt.jobs;
  eo.on_done = [&](std::size_t task, int worker, double wall_s) {
    timings << task << ',' << worker << ',' << wall_s << '\n' << std::flush;  // kept if the sweep is killed
  };
  const auto row = [&spec](std::size_t i) {
    const Episode& e = spec.episodes[i];
    return resultRow(spec, e, experiment::runOne(spec.bases[e.base], e.run, experiment::RunOutputs{}));
  };
  const auto sink = [&](std::size_t, const std::string& r) {
    results << r << '\n' << std::flush;
    if (!results) throw io::OutputError(results_file, "write failed (disk full?)");
    ++report.episodes_run;
    if (bar)
      drawProgress(start + report.episodes_run, spec.episodes.size(),
                   std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), report.episodes_run);
  };
  execute(tasks, row, sink, eo);
  if (bar) std::fprintf(stderr, "\n");
  report.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  results.close();
  if (!results) throw io::OutputError(results_file, "write failed (disk full?)");
  io::writeFileAtomically(opt.out_dir + "/summary.md", aggregateResults(results_file, opt.out_dir + "/summary.csv"));
  return report;
}

}  // namespace ibis::sweep
