// ibis suite SUITE.yaml [--controllers a,b,c] [--faults F.yaml] [--seeds N] [--jobs J] --out DIR
#include <fstream>
#include <iostream>
#include <thread>

#include "commands.h"
#include "ibis/io/files.h"
#include "ibis/sweep/suite.h"

namespace ibis::apps {

void addSuiteCommand(CLI::App& app, Commands& commands) {
  auto* cmd = app.add_subcommand("suite", "Run controllers over a suite of generated worlds, scored like BARN (docs/worlds.md)");
  struct Args {
    std::string suite, faults, out;
    std::vector<std::string> controllers;
    int seeds{3}, jobs{0};
    bool no_progress{false};
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("suite", a->suite, "Suite file (experiments/suite/suite.yaml)")->required()->check(inputFile());
  cmd->add_option("--controllers", a->controllers, "Controllers of the suite to run (default: its default_controllers)")
      ->delimiter(',');
  cmd->add_option("--faults", a->faults, "Conditions file: failure conditions run besides the healthy one")->check(inputFile());
  cmd->add_option("--seeds", a->seeds, "Run seeds 1..N per world")->check(unsignedInteger())->check(CLI::Range(1, 1000))->capture_default_str();
  cmd->add_option("--jobs,-j", a->jobs, "Worker processes (default: all cores)")->check(unsignedInteger())->check(CLI::Range(0, 1024));
  cmd->add_option("--out", a->out, "Output directory")->required();
  cmd->add_flag("--no-progress", a->no_progress, "No progress counter");
  cmd->callback([a, &commands] {
    commands.selected = [a] {
      const sweep::SuiteSpec spec = sweep::loadSuite(a->suite);
      sweep::SuiteOptions o;
      o.out_dir = a->out;
      o.controllers = a->controllers;
      if (!a->faults.empty()) {
        const auto more = sweep::loadConditions(a->faults, spec.base.robot.sensors);
        o.conditions.insert(o.conditions.end(), more.begin(), more.end());
      }
      o.seeds = a->seeds;
      o.jobs = a->jobs > 0 ? a->jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
      o.progress = !a->no_progress;
      io::createDirectories(o.out_dir);
      const auto r = sweep::runSuite(spec, o);
      std::cout << "suite '" << spec.name << "': " << r.worlds << " worlds (generated in " << r.generate_s << " s), "
                << r.episodes << " episodes on " << o.jobs << " worker(s) in " << r.wall_s << " s; results in "
                << o.out_dir << "/suite.csv\n";
      std::ifstream md(o.out_dir + "/summary.md");
      std::cout << md.rdbuf();
      return 0;
    };
  });
}

}  // namespace ibis::apps
