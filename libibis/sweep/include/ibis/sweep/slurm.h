#pragma once
/// Slurm job files for a sweep: a job array with one shard per task and a merge job that depends
/// on it (`ibis sweep SWEEP --slurm [--array N] [--partition P] [--submit] --out DIR`).
///
///   DIR/slurm/shards.sbatch   array 1..N: `ibis sweep SWEEP --shard $SLURM_ARRAY_TASK_ID/N
///                             --out DIR/shards/<task> --resume` (a requeued task resumes)
///   DIR/slurm/merge.sbatch    `ibis sweep merge DIR/shards/1 ... DIR/shards/N --out DIR`
///   DIR/slurm/submit.sh       submits the array, then the merge with --dependency=afterok:<array>
/// Every path is absolute; the cluster's nodes must see DIR, the sweep's files and ibis.
#include <string>

#include "ibis/sweep/sweep.h"

namespace ibis::sweep {

struct SlurmOptions {
  std::size_t array{0};      ///< tasks (shards); 0: min(episodes, 64)
  std::string partition;     ///< empty: the cluster's default
  int cpus_per_task{1};      ///< worker processes per task (--jobs)
  std::string ibis;          ///< the ibis executable the jobs run
};

/// Writes the three files; returns the path of submit.sh.
std::string writeSlurmJobs(const SweepSpec& spec, const std::string& out_dir, const SlurmOptions& options);

}  // namespace ibis::sweep
