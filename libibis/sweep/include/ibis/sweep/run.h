#pragma once
/// Running a sweep: every episode in forked worker processes (sweep/executor.h), results.csv
/// written in episode order (byte-identical whatever the number of workers), resumable.
#include <cstddef>
#include <string>
#include <vector>

#include "ibis/sweep/sweep.h"

namespace ibis::sweep {

struct SweepOptions {
  std::string out_dir;
  int jobs{1};
  bool resume{false};
  bool progress{false};  ///< a progress bar on stderr (only when it is a terminal)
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
SweepReport runSweep(const SweepSpec& spec, const SweepOptions& options);

/// The columns of results.csv, in order.
[[nodiscard]] const std::vector<std::string>& resultColumns();

}  // namespace ibis::sweep
