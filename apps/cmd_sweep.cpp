// ibis sweep SWEEP.yaml [--out DIR] [--jobs J] [--resume] [--no-progress] [--shard K/N] [--episode K]
// ibis sweep SWEEP.yaml --slurm [--array N] [--partition P] [--submit] [--jobs J] --out DIR
// ibis sweep merge DIR... --out DIR
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <thread>

#include "commands.h"
#include "ibis/io/files.h"
#include "ibis/sweep/merge.h"
#include "ibis/sweep/run.h"
#include "ibis/sweep/slurm.h"

namespace ibis::apps {

namespace {

struct SweepArgs {
  std::string sweep, out, shard, partition;
  int jobs{0};
  bool resume{false}, no_progress{false}, slurm{false}, submit{false};
  std::optional<std::size_t> episode;
  std::size_t array{0};
};

std::string selfPath() {
  std::error_code ec;
  const auto p = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::string("ibis") : p.string();
}

int slurmCommand(const SweepArgs& a, const sweep::SweepSpec& spec) {
  sweep::SlurmOptions so;
  so.array = a.array;
  so.partition = a.partition;
  so.cpus_per_task = a.jobs > 0 ? a.jobs : 1;
  so.ibis = selfPath();
  const std::string out = a.out.empty() ? "results/" + spec.name : a.out;
  const std::string submit = sweep::writeSlurmJobs(spec, out, so);
  std::cout << "sweep '" << spec.name << "': Slurm job files in " << out << "/slurm/ (shards.sbatch, merge.sbatch); "
            << (a.submit ? "submitting with " : "submit with ") << submit << "\n";
  if (!a.submit) return 0;
  std::cout.flush();
  return std::system(("bash '" + submit + "'").c_str()) == 0 ? 0 : 1;
}

int runEpisodeCommand(const SweepArgs& a, const sweep::SweepSpec& spec) {
  const std::string out = a.out.empty() ? "runs/" + spec.name : a.out;
  const std::string row =
      sweep::runEpisode(spec, *a.episode, out, "ibis sweep " + a.sweep + " --episode " + std::to_string(*a.episode));
  std::cout << "sweep '" << spec.name << "' episode " << *a.episode << ": outputs in " << out << "/"
            << spec.episodes[*a.episode].run.name << "/, row in " << out << "/results.csv\n"
            << row << "\n";
  return 0;
}

int runSweepCommand(const SweepArgs& a) {
  const sweep::SweepSpec spec = sweep::loadSweep(a.sweep);
  if (a.episode) return runEpisodeCommand(a, spec);
  if (a.slurm) return slurmCommand(a, spec);
  sweep::SweepOptions o;
  o.out_dir = a.out.empty() ? "results/" + spec.name : a.out;
  o.jobs = a.jobs > 0 ? a.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  o.resume = a.resume;
  o.progress = !a.no_progress;
  if (!a.shard.empty()) o.shard = sweep::parseShard(a.shard);
  io::createDirectories(o.out_dir);  // an unwritable --out fails here, before any episode
  const auto r = sweep::runSweep(spec, o);
  std::cout << "sweep '" << spec.name << "'" << (o.shard.count > 1 ? " shard " + o.shard.str() : std::string()) << ": "
            << r.episodes_total << " episodes (" << r.episodes_run << " run now, " << r.episodes_skipped
            << " resumed) on " << o.jobs << " worker(s) in " << r.wall_s << " s; results in " << o.out_dir
            << "/results.csv\n";
  std::ifstream md(o.out_dir + "/summary.md");
  std::cout << md.rdbuf();
  return 0;
}

void addMergeCommand(CLI::App& sweep_cmd, Commands& commands) {
  auto* cmd = sweep_cmd.add_subcommand("merge", "Merge shard folders (--shard K/N) into the single-machine sweep's results");
  struct Args {
    std::vector<std::string> dirs;
    std::string out;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("dirs", a->dirs, "Shard folders")->required();
  cmd->add_option("--out", a->out, "Output directory")->required();
  cmd->callback([a, &commands] {
    commands.selected = [a] {
      const auto r = sweep::mergeShards(a->dirs, a->out);
      std::cout << "sweep '" << r.name << "': " << r.merged << " of " << r.episodes << " episodes merged into " << a->out
                << "/results.csv\n";
      if (!r.missing.empty()) {
        std::cout << "missing episodes: " << sweep::listEpisodes(r.missing)
                  << "\nno summary written; run them with: ibis sweep SWEEP --resume --out " << a->out << "\n";
        return 1;
      }
      std::ifstream md(a->out + "/summary.md");
      std::cout << md.rdbuf();
      return 0;
    };
  });
}

}  // namespace

void addSweepCommand(CLI::App& app, Commands& commands) {
  auto* cmd = app.add_subcommand("sweep", "Run a sensitivity sweep (failure sets x fault types x onsets x seeds x worlds) in parallel");
  auto a = std::make_shared<SweepArgs>();
  cmd->add_option("sweep", a->sweep, "Sweep file (experiments/**/*.yaml with a `factors:` section)")->check(inputFile());
  cmd->add_option("--out", a->out, "Output directory (default results/<sweep name>)");
  cmd->add_option("--jobs,-j", a->jobs, "Worker processes (default: all cores)")->check(unsignedInteger())->check(CLI::Range(0, 1024));
  cmd->add_flag("--resume", a->resume, "Continue an interrupted sweep in --out: keep its complete rows, run the rest");
  cmd->add_flag("--no-progress", a->no_progress, "No progress bar");
  cmd->add_option("--shard", a->shard, "Run only shard K of N (episodes i with i mod N = K-1), 1 <= K <= N");
  cmd->add_option("--episode", a->episode, "Re-run one row (episode index) with its full time series into --out")
      ->check(unsignedInteger());
  cmd->add_flag("--slurm", a->slurm, "Write a Slurm job array (one shard per task) and a dependent merge job into --out/slurm");
  cmd->add_option("--array", a->array, "--slurm: number of array tasks (shards; default min(episodes, 64))")
      ->check(unsignedInteger())->check(CLI::Range(1, 100000));
  cmd->add_option("--partition", a->partition, "--slurm: the partition to submit to");
  cmd->add_flag("--submit", a->submit, "--slurm: submit the jobs (sbatch) after writing them");
  cmd->require_subcommand(0, 1);
  addMergeCommand(*cmd, commands);
  cmd->callback([a, cmd, &commands] {
    if (cmd->got_subcommand("merge")) return;  // merge set its own command
    if (a->sweep.empty()) throw CLI::RequiredError("sweep");
    commands.selected = [a] { return runSweepCommand(*a); };
  });
}

}  // namespace ibis::apps
