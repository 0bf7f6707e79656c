#include "ibis/sweep/run.h"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>

#include "ibis/core/format.h"
#include "ibis/experiment/runner.h"
#include "ibis/io/csv.h"
#include "ibis/io/files.h"
#include "ibis/sweep/aggregate.h"
#include "ibis/sweep/analytic.h"
#include "ibis/sweep/executor.h"
#include "ibis/sweep/folder.h"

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

}  // namespace

std::string episodeRow(const SweepSpec& spec, const Episode& e, const experiment::RunResult& r) {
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

namespace {

std::string header(const std::vector<std::string>& columns) {
  std::string h;
  for (const auto& c : columns) h += (h.empty() ? "" : ",") + c;
  return h;
}

}  // namespace

std::vector<std::string> columnsOf(const SweepSpec& spec) {
  return spec.analytic.empty() ? resultColumns() : analyticColumns(spec.analytic);
}

std::map<std::size_t, std::string> readResultRows(const std::string& file, std::size_t n_episodes, bool cut_torn,
                                                  const std::vector<std::string>& columns) {
  std::map<std::size_t, std::string> rows;
  std::ifstream in(file, std::ios::binary);
  if (!in) return rows;
  const std::string content((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::istringstream is(content);
  io::CsvReader reader(is);
  std::vector<std::string> fields;
  if (!reader.next(fields) || !reader.complete()) return rows;
  if (fields != columns)
    throw ConfigError(Where{file, 1, ""}, "results.csv has other columns than this sweep and version of ibis write; use another --out");
  std::streamoff good_end = reader.endOfLastComplete();
  while (reader.next(fields) && reader.complete() && fields.size() == columns.size()) {
    const std::streamoff end = reader.endOfLastComplete();
    const std::string line = content.substr(static_cast<std::size_t>(good_end), static_cast<std::size_t>(end - good_end - 1));
    good_end = end;
    std::size_t k = 0;
    if (fields[0].empty() || fields[0].find_first_not_of("0123456789") != std::string::npos || fields[0].size() > 12 ||
        (k = std::stoul(fields[0])) >= n_episodes || !rows.emplace(k, line).second)
      throw ConfigError(Where{file, reader.line(), "episode"}, "'" + fields[0] + "': not an episode of this sweep, or listed twice");
  }
  in.close();
  if (cut_torn) std::filesystem::resize_file(file, static_cast<std::uintmax_t>(good_end));  // a torn last row
  return rows;
}

void writeResultRows(const std::string& file, const std::map<std::size_t, std::string>& rows,
                     const std::vector<std::string>& columns) {
  io::AtomicFile out(file);
  out.stream() << header(columns) << '\n';
  for (const auto& [k, line] : rows) out.stream() << line << '\n';
  out.commit();
}

namespace {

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
  const FolderLock lock(opt.out_dir);  // refuses a second sweep racing for this folder
  claimFolder(opt.out_dir, identityOf(spec, opt.shard), opt.resume);
  const std::string results_file = opt.out_dir + "/results.csv";
  const std::string timings_file = opt.out_dir + "/timings.csv";
  SweepReport report;
  std::map<std::size_t, std::string> done;
  if (opt.resume) done = readResultRows(results_file, spec.episodes.size(), true, columnsOf(spec));
  if (done.empty() && fs::exists(results_file)) fs::remove(results_file);  // nothing to keep (a torn header at most)
  std::vector<std::size_t> tasks;
  for (std::size_t i = 0; i < spec.episodes.size(); ++i) {
    if (!opt.shard.holds(i)) continue;
    ++report.episodes_total;
    if (!done.count(i)) tasks.push_back(i);
  }
  report.episodes_skipped = report.episodes_total - tasks.size();
  // Resuming a merged folder with gaps: rows come in out of order, so the file is rewritten sorted.
  const bool in_order = tasks.empty() || done.empty() || done.rbegin()->first < tasks.front();
  std::ofstream results(results_file, std::ios::app | std::ios::binary);
  if (done.empty()) results << header(columnsOf(spec)) << '\n' << std::flush;
  std::ofstream timings(timings_file, opt.resume ? std::ios::app : std::ios::trunc);
  if (!opt.resume || fs::file_size(timings_file) == 0) timings << "episode,worker,wall_s\n" << std::flush;
  if (!results || !timings) throw io::OutputError(results ? timings_file : results_file, "cannot open for writing");

  const auto t0 = std::chrono::steady_clock::now();
  const bool bar = opt.progress && isatty(STDERR_FILENO);
  ExecutorOptions eo;
  eo.jobs = opt.jobs;
  eo.on_done = [&](std::size_t task, int worker, double wall_s) {
    timings << task << ',' << worker << ',' << wall_s << '\n' << std::flush;  // kept if the sweep is killed
  };
  const auto row = [&spec](std::size_t i) {
    const Episode& e = spec.episodes[i];
    if (!spec.analytic.empty()) return analyticRow(spec, e);
    return episodeRow(spec, e, experiment::runOne(spec.bases[e.base], e.run, experiment::RunOutputs{}));
  };
  const auto sink = [&](std::size_t, const std::string& r) {
    results << r << '\n' << std::flush;
    if (!results) throw io::OutputError(results_file, "write failed (disk full?)");
    ++report.episodes_run;
    if (bar)
      drawProgress(report.episodes_skipped + report.episodes_run, report.episodes_total,
                   std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), report.episodes_run);
  };
  execute(tasks, row, sink, eo);
  if (bar) std::fprintf(stderr, "\n");
  report.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  results.close();
  if (!results) throw io::OutputError(results_file, "write failed (disk full?)");
  if (!in_order)
    writeResultRows(results_file, readResultRows(results_file, spec.episodes.size(), false, columnsOf(spec)), columnsOf(spec));
  if (spec.analytic.empty())  // an analytic sweep has no factor levels to summarise
    io::writeFileAtomically(opt.out_dir + "/summary.md", aggregateResults(results_file, opt.out_dir + "/summary.csv"));
  return report;
}

std::string runEpisode(const SweepSpec& spec, std::size_t k, const std::string& out_dir, const std::string& command_line) {
  if (k >= spec.episodes.size())
    throw ConfigError(Where{spec.source_file, 0, ""}, "--episode " + std::to_string(k) + ": the sweep has " +
                                                          std::to_string(spec.episodes.size()) + " episodes (0.." +
                                                          std::to_string(spec.episodes.size() - 1) + ")");
  const Episode& e = spec.episodes[k];
  if (!spec.analytic.empty()) {
    io::createDirectories(out_dir);
    const std::string row = analyticRow(spec, e);
    io::writeFileAtomically(out_dir + "/results.csv", header(columnsOf(spec)) + "\n" + row + "\n");
    return row;
  }
  experiment::RunOutputs o;
  o.dir = out_dir + "/" + e.run.name;
  o.command_line = command_line;
  io::createDirectories(o.dir);
  const std::string row = episodeRow(spec, e, experiment::runOne(spec.bases[e.base], e.run, o));
  io::writeFileAtomically(out_dir + "/results.csv", header(columnsOf(spec)) + "\n" + row + "\n");
  return row;
}

}  // namespace ibis::sweep
