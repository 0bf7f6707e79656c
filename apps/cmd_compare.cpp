// ibis compare EXPERIMENT.yaml [--out DIR] [--controllers NAME...] [--iterations N] [--seed N]
#include <iostream>

#include "commands.h"
#include "ibis/experiment/compare.h"
#include "ibis/io/files.h"
#include "ibis/planning/ompl_planner.h"

namespace ibis::apps {

void addCompareCommand(CLI::App& app, Commands& commands) {
  auto* cmd = app.add_subcommand("compare", "Drive every run of an experiment with IBIS, path trackers on planned paths and MRPT's reactive navigator; one table per run");
  struct Args {
    std::string experiment, out;
    std::vector<std::string> controllers;
    std::uint64_t iterations{5000};
    std::uint32_t ompl_seed{1};
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("experiment", a->experiment, "Experiment file")->required()->check(inputFile());
  cmd->add_option("--out", a->out, "Output directory (default results/compare_<experiment name>)");
  cmd->add_option("--controllers", a->controllers, "Subset of: " + experiment::compareControllerNames());
  cmd->add_option("--iterations", a->iterations, "OMPL planning budget in iterations (reproducible)")->check(unsignedInteger())->capture_default_str();
  cmd->add_option("--ompl-seed", a->ompl_seed, "OMPL's process-wide seed")->check(unsignedInteger())->check(CLI::Range(1u, 4294967295u))->capture_default_str();
  cmd->callback([a, &commands] {
    commands.selected = [a] {
      planning::seedOmpl(a->ompl_seed);  // once per process, before any planner exists
      const experiment::ExperimentSpec spec = experiment::loadExperiment(a->experiment);
      experiment::CompareOptions o;
      if (!a->controllers.empty()) o.controllers = a->controllers;
      o.plan_iterations = a->iterations;
      o.out_dir = a->out.empty() ? "results/compare_" + spec.name : a->out;
      io::createDirectories(o.out_dir);  // an unwritable --out fails here, before any run
      const auto cmp = experiment::compareControllers(spec, o);
      std::cout << experiment::formatComparisonMarkdown(spec, cmp) << "\nwritten: " << o.out_dir << "/compare.md, "
                << o.out_dir << "/compare.csv\n";
      return 0;
    };
  });
}

}  // namespace ibis::apps
