// ibis run EXPERIMENT.yaml [--out DIR] [--seed N] [--rawlog FILE] [--navlog FILE]
#include <filesystem>
#include <iostream>

#include "commands.h"
#include "ibis/experiment/experiment_spec.h"
#include "ibis/experiment/runner.h"
#include "ibis/io/files.h"

namespace ibis::apps {

namespace {
std::string withRunSuffix(const std::string& file, const std::string& run, bool several) {
  if (file.empty() || !several) return file;
  const std::filesystem::path p(file);
  return (p.parent_path() / (p.stem().string() + "_" + run + p.extension().string())).string();
}
}  // namespace

void addRunCommand(CLI::App& app, Commands& commands) {
  auto* cmd = app.add_subcommand("run", "Run an experiment (closed loop) and print the study's quality indices");
  struct Args {
    std::string experiment, out, rawlog, navlog;
    std::optional<std::uint64_t> seed;
    bool require_goal{false};
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("experiment", a->experiment, "Experiment file (experiments/**/*.yaml)")->required()->check(inputFile());
  cmd->add_option("--out", a->out, "Output directory (default runs/<experiment name>); one sub-directory per run");
  cmd->add_option("--seed", a->seed, "Override the seed of every run")->check(unsignedInteger());
  cmd->add_option("--rawlog", a->rawlog, "Write an MRPT rawlog (observations only) of the run(s)");
  cmd->add_option("--navlog", a->navlog, "Write an MRPT navlog (CLogFileRecord per control step) of the run(s)");
  cmd->add_flag("--require-goal", a->require_goal, "Exit with 1 unless every run reaches the goal without collision");
  cmd->callback([a, &commands] {
    commands.selected = [a] {
      experiment::ExperimentSpec spec = experiment::loadExperiment(a->experiment);
      if (a->seed)
        for (auto& r : spec.runs) r.seed = *a->seed;
      const std::string out = a->out.empty() ? "runs/" + spec.name : a->out;
      const bool several = spec.runs.size() > 1;
      for (const auto& run : spec.runs) io::createDirectories(out + "/" + run.name);  // fail before any run
      std::vector<experiment::RunResult> results;
      bool all_ok = true;
      for (const auto& run : spec.runs) {
        experiment::RunOutputs o;
        o.dir = out + "/" + run.name;
        o.rawlog_file = withRunSuffix(a->rawlog, run.name, several);
        o.navlog_file = withRunSuffix(a->navlog, run.name, several);
        o.command_line = "ibis run " + a->experiment;
        results.push_back(experiment::runOne(spec, run, o));
        all_ok = all_ok && results.back().indices.reached && results.back().collisions == 0;
      }
      std::cout << "experiment '" << spec.name << "' (" << spec.source_file << "), results in " << out << "/\n\n"
                << experiment::formatResultsTable(spec, results);
      return (a->require_goal && !all_ok) ? 1 : 0;
    };
  });
}

}  // namespace ibis::apps
