#include "ibis/sweep/slurm.h"

#include <sys/stat.h>

#include <algorithm>
#include <filesystem>
#include <sstream>

#include "ibis/core/error.h"
#include "ibis/io/files.h"

namespace ibis::sweep {
namespace {

/// A word for a shell script in single quotes (a quote inside as '\'').
std::string quoted(const std::string& s) {
  std::string q = "'";
  for (const char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string common(const std::string& job, const std::string& log, const SlurmOptions& o) {
  std::ostringstream os;
  os << "#!/bin/bash\n#SBATCH --job-name=" << job << "\n#SBATCH --output=" << log << "\n";
  if (!o.partition.empty()) os << "#SBATCH --partition=" << o.partition << "\n";
  return os.str();
}

}  // namespace

std::string writeSlurmJobs(const SweepSpec& spec, const std::string& out_dir, const SlurmOptions& o) {
  namespace fs = std::filesystem;
  const std::string out = fs::absolute(out_dir).lexically_normal().string();
  const std::string sweep = fs::absolute(spec.source_file).lexically_normal().string();
  const std::size_t n = o.array > 0 ? o.array : std::min<std::size_t>(spec.episodes.size(), 64);
  if (n > spec.episodes.size())
    throw ConfigError(Where{"--array", 0, ""}, std::to_string(n) + " tasks for " + std::to_string(spec.episodes.size()) +
                                                   " episodes: at most one task per episode");
  const std::string dir = out + "/slurm";
  io::createDirectories(dir);
  io::createDirectories(out + "/shards");
  const std::string job = "ibis-" + spec.name;

  std::ostringstream shards;
  shards << common(job, dir + "/shard_%a.log", o) << "#SBATCH --array=1-" << n << "\n#SBATCH --cpus-per-task="
         << o.cpus_per_task << "\n# " << spec.episodes.size() << " episodes of " << sweep << " in " << n
         << " shards; a requeued task resumes its shard.\nset -euo pipefail\nexec " << quoted(o.ibis) << " sweep "
         << quoted(sweep) << " --shard \"${SLURM_ARRAY_TASK_ID}/" << n << "\" --out " << quoted(out + "/shards")
         << "/\"${SLURM_ARRAY_TASK_ID}\" --jobs \"${SLURM_CPUS_PER_TASK:-" << o.cpus_per_task
         << "}\" --resume --no-progress\n";
  io::writeFileAtomically(dir + "/shards.sbatch", shards.str());

  std::ostringstream merge;
  merge << common(job + "-merge", dir + "/merge.log", o) << "set -euo pipefail\nexec " << quoted(o.ibis)
        << " sweep merge";
  for (std::size_t k = 1; k <= n; ++k) merge << ' ' << quoted(out + "/shards/" + std::to_string(k));
  merge << " --out " << quoted(out) << "\n";
  io::writeFileAtomically(dir + "/merge.sbatch", merge.str());

  std::ostringstream submit;
  submit << "#!/bin/bash\n# Submits the shard array, then the merge once every task has succeeded.\nset -euo pipefail\n"
         << "array=$(sbatch --parsable " << quoted(dir + "/shards.sbatch") << ")\narray=${array%%;*}\n"
         << "merge=$(sbatch --parsable --dependency=afterok:\"$array\" " << quoted(dir + "/merge.sbatch") << ")\n"
         << "echo \"submitted array job $array (" << n << " shards) and merge job ${merge%%;*}\"\n";
  const std::string submit_file = dir + "/submit.sh";
  io::writeFileAtomically(submit_file, submit.str());
  ::chmod(submit_file.c_str(), 0755);
  return submit_file;
}

}  // namespace ibis::sweep
