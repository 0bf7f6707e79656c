#pragma once
/// The local worker pool of sweeps and suites: runs a list of tasks (episodes) in forked worker
/// processes and hands their result rows back in task order.
///
///  - Work is handed out dynamically: each idle worker gets the next task, so a slow episode
///    does not hold up a whole stripe.
///  - Rows reach `sink` in the order of `tasks`, whatever the number of workers: the output is
///    byte-identical for 1 or N workers.
///  - Workers are forked after stdout/stderr are flushed (no duplicated buffered output); a task
///    that throws is reported (task index and message) and the worker leaves with _exit, never
///    running the parent's code; the parent then stops handing out work, collects what the other
///    workers finish, and throws ExecutionError naming the failed task.
///  - Processes, not threads: MRPT's simulated clock is process-wide.
#include <cstddef>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace ibis::sweep {

class ExecutionError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ExecutorOptions {
  int jobs{1};
  /// Called in the parent after each completed task (timing rows, progress): task, worker, wall time.
  std::function<void(std::size_t task, int worker, double wall_s)> on_done;
};

struct ExecutionReport {
  std::size_t completed{0};  ///< rows handed to the sink
  double wall_s{0.0};
};

/// Runs row(t) for every t in `tasks` in worker processes; sink(t, row) in the parent, in the
/// order of `tasks`. A row must not contain a line break.
ExecutionReport execute(const std::vector<std::size_t>& tasks, const std::function<std::string(std::size_t)>& row,
                        const std::function<void(std::size_t, const std::string&)>& sink, const ExecutorOptions& options);

}  // namespace ibis::sweep
