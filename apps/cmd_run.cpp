// ibis run EXPERIMENT.yaml [--out DIR] [--seed N] [--jobs J] [--timeseries none|control|full]
//                          [--rawlog FILE] [--navlog FILE] [--require-goal]
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <thread>

#include "commands.h"
#include "ibis/core/error.h"
#include "ibis/experiment/experiment_spec.h"
#include "ibis/experiment/runner.h"
#include "ibis/io/files.h"
#include "ibis/sweep/executor.h"

namespace ibis::apps {

namespace {

/// With several runs, FILE becomes FILE's stem + "_" + run name + its extension (printed at the end).
std::string withRunSuffix(const std::string& file, const std::string& run, bool several) {
  if (file.empty() || !several) return file;
  const std::filesystem::path p(file);
  return (p.parent_path() / (p.stem().string() + "_" + run + p.extension().string())).string();
}

// What a worker process hands back for the console table: exact (hexadecimal) doubles, one line.
std::string encodeForTable(const experiment::RunResult& r) {
  std::ostringstream os;
  char buf[64];
  auto put = [&](double v) {
    std::snprintf(buf, sizeof buf, " %a", v);
    os << buf;
  };
  os << r.indices.reached << ' ' << r.collisions;
  const auto& q = r.indices;
  for (double v : {q.E_m2s, q.S_mps, q.s_m, q.T_s, q.vmax_mps, q.vmean_mps, r.min_clearance_m}) put(v);
  return os.str();
}

experiment::RunResult decodeForTable(const std::string& name, const std::string& row) {
  experiment::RunResult r;
  r.name = name;
  std::istringstream is(row);
  std::string tok;
  is >> r.indices.reached >> r.collisions;
  auto& q = r.indices;
  for (double* v : {&q.E_m2s, &q.S_mps, &q.s_m, &q.T_s, &q.vmax_mps, &q.vmean_mps, &r.min_clearance_m}) {
    is >> tok;
    *v = std::strtod(tok.c_str(), nullptr);
  }
  return r;
}

}  // namespace

void addRunCommand(CLI::App& app, Commands& commands) {
  auto* cmd = app.add_subcommand("run", "Run an experiment (closed loop) and print the study's quality indices");
  struct Args {
    std::string experiment, out, rawlog, navlog, timeseries{"full"};
    std::optional<std::uint64_t> seed;
    int jobs{1};
    bool require_goal{false};
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("experiment", a->experiment, "Experiment file (experiments/**/*.yaml)")->required()->check(inputFile());
  cmd->add_option("--out", a->out, "Output directory (default runs/<experiment name>); one sub-directory per run");
  cmd->add_option("--seed", a->seed, "Override the seed of every run")->check(unsignedInteger());
  cmd->add_option("--jobs,-j", a->jobs, "Runs at once, in worker processes (0: all cores); results do not depend on it")
      ->check(unsignedInteger())->check(CLI::Range(0, 1024))->capture_default_str();
  cmd->add_option("--timeseries", a->timeseries,
                  "timeseries.csv per run: full (every column), control (no per-sensor or per-sub-behaviour columns), none")
      ->check(CLI::IsMember({"none", "control", "full"}))->capture_default_str();
  cmd->add_option("--rawlog", a->rawlog,
                  "Write an MRPT rawlog (observations only); with several runs, one per run: FILE's stem + _<run>");
  cmd->add_option("--navlog", a->navlog,
                  "Write an MRPT navlog (CLogFileRecord per control step); with several runs, one per run: FILE's stem + _<run>");
  cmd->add_flag("--require-goal", a->require_goal, "Exit with 1 unless every run reaches the goal without collision");
  cmd->callback([a, &commands] {
    commands.selected = [a, command_line = commands.command_line] {
      experiment::ExperimentSpec spec = experiment::loadExperiment(a->experiment);
      if (a->seed)
        for (auto& r : spec.runs) r.seed = *a->seed;
      if (!a->navlog.empty() && spec.baseline.type != "ibis")
        throw ConfigError(Where{"<command line>", 0, "--navlog"},
                          "only the ibis controller writes a navlog; " + spec.source_file + " is driven by " +
                              spec.baseline.label());
      const std::string out = a->out.empty() ? "runs/" + spec.name : a->out;
      const bool several = spec.runs.size() > 1;
      for (const auto& run : spec.runs) io::createDirectories(out + "/" + run.name);  // fail before any run
      std::vector<experiment::RunOutputs> outputs;
      for (const auto& run : spec.runs) {
        experiment::RunOutputs o;
        o.dir = out + "/" + run.name;
        o.rawlog_file = withRunSuffix(a->rawlog, run.name, several);
        o.navlog_file = withRunSuffix(a->navlog, run.name, several);
        o.command_line = command_line;
        o.timeseries = experiment::timeseriesColumnsFromString(a->timeseries);
        outputs.push_back(o);
      }

      std::vector<experiment::RunResult> results(spec.runs.size());
      std::vector<std::size_t> tasks(spec.runs.size());
      for (std::size_t i = 0; i < tasks.size(); ++i) tasks[i] = i;
      sweep::ExecutorOptions eo;
      eo.jobs = a->jobs > 0 ? a->jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
      eo.jobs = std::min<int>(eo.jobs, static_cast<int>(std::max<std::size_t>(1, tasks.size())));
      if (eo.jobs == 1) {  // in this process: no fork for the common single-run case
        for (std::size_t i = 0; i < tasks.size(); ++i) results[i] = experiment::runOne(spec, spec.runs[i], outputs[i]);
      } else {
        sweep::execute(
            tasks, [&](std::size_t i) { return encodeForTable(experiment::runOne(spec, spec.runs[i], outputs[i])); },
            [&](std::size_t i, const std::string& row) { results[i] = decodeForTable(spec.runs[i].name, row); }, eo);
      }
      bool all_ok = true;
      for (const auto& r : results) all_ok = all_ok && r.indices.reached && r.collisions == 0;

      std::cout << "experiment '" << spec.name << "' (" << spec.source_file << "), results in " << out << "/\n\n"
                << experiment::formatResultsTable(spec, results) << "\nwritten:\n";
      for (const auto& o : outputs) {
        std::cout << "  " << o.dir << "/summary.json, provenance.json"
                  << (o.timeseries == experiment::TimeseriesColumns::none ? "" : ", timeseries.csv") << "\n";
        if (!o.rawlog_file.empty()) std::cout << "  " << o.rawlog_file << "\n";
        if (!o.navlog_file.empty()) std::cout << "  " << o.navlog_file << "\n";
      }
      return (a->require_goal && !all_ok) ? 1 : 0;
    };
  });
}

}  // namespace ibis::apps
