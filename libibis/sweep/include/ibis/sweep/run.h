#pragma once
/// Running a sweep: every episode in forked worker processes (sweep/executor.h), results.csv
/// written in episode order (byte-identical whatever the number of workers), resumable.
#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include "ibis/experiment/runner.h"
#include "ibis/sweep/folder.h"
#include "ibis/sweep/sweep.h"

namespace ibis::sweep {

struct SweepOptions {
  std::string out_dir;
  int jobs{1};
  bool resume{false};
  bool progress{false};  ///< a progress bar on stderr (only when it is a terminal)
  Shard shard{};         ///< run only this shard's episodes (--shard K/N)
};

struct SweepReport {
  std::size_t episodes_total{0};
  std::size_t episodes_run{0};      ///< in this invocation
  std::size_t episodes_skipped{0};  ///< already in results.csv (--resume)
  double wall_s{0.0};
};

/// Runs the sweep into out_dir: results.csv (one row per episode, in episode order),
/// timings.csv (wall-clock per episode, not part of the results), summary.md and summary.csv
/// (per factor level: episodes, success rate, mean and 95 % CI of each index).
/// The folder is locked while it runs (a second sweep into it is refused) and records the sweep's
/// identity (sweep/folder.h); --resume refuses a folder of another sweep and runs the episodes
/// of the shard that results.csv lacks, wherever they are.
SweepReport runSweep(const SweepSpec& spec, const SweepOptions& options);

/// Re-runs episode `k` alone with its full outputs (summary.json, timeseries.csv,
/// provenance.json in out_dir/episode<k>/) and writes out_dir/results.csv with the header and
/// that episode's row, identical to its row in the sweep's results.csv (common random numbers:
/// an episode's streams depend on its world and seed only). Returns the row.
std::string runEpisode(const SweepSpec& spec, std::size_t k, const std::string& out_dir, const std::string& command_line);

/// An episode's row of results.csv (no line break).
[[nodiscard]] std::string episodeRow(const SweepSpec& spec, const Episode& e, const experiment::RunResult& r);

/// The complete rows of a results.csv by episode (the raw lines, without line breaks); none when
/// the file does not exist. ConfigError for other columns, an episode outside [0, n_episodes)
/// or listed twice, or a header other than `columns`. cut_torn: a torn last row (an interrupted write) is cut off the file.
[[nodiscard]] std::map<std::size_t, std::string> readResultRows(const std::string& file, std::size_t n_episodes, bool cut_torn,
                                                                const std::vector<std::string>& columns);

/// Writes results.csv (header + rows in episode order) atomically.
void writeResultRows(const std::string& file, const std::map<std::size_t, std::string>& rows,
                     const std::vector<std::string>& columns);

/// The columns of the sweep's results.csv: resultColumns(), or an analytic sweep's (sweep/analytic.h).
[[nodiscard]] std::vector<std::string> columnsOf(const SweepSpec& spec);

/// The columns of results.csv, in order.
[[nodiscard]] const std::vector<std::string>& resultColumns();

}  // namespace ibis::sweep
