// ibis sweep SWEEP.yaml [--out DIR] [--jobs J] [--resume] [--no-progress]
#include <thread>
#include <fstream>
#include <iostream>

#include "commands.h"
#include "ibis/io/files.h"
#include "ibis/sweep/run.h"

namespace ibis::apps {

void addSweepCommand(CLI::App& app, Commands& commands) {
  auto* cmd = app.add_subcommand("sweep", "Run a sensitivity sweep (failure sets x fault types x onsets x seeds x worlds) in parallel");
  struct Args {
    std::string sweep, out;
    int jobs{0};
    bool resume{false}, no_progress{false};
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("sweep", a->sweep, "Sweep file (experiments/**/*.yaml with a `factors:` section)")->required()->check(inputFile());
  cmd->add_option("--out", a->out, "Output directory (default results/<sweep name>)");
  cmd->add_option("--jobs,-j", a->jobs, "Worker processes (default: all cores)")->check(unsignedInteger())->check(CLI::Range(0, 1024));
  cmd->add_flag("--resume", a->resume, "Continue an interrupted sweep in --out: keep its complete rows, run the rest");
  cmd->add_flag("--no-progress", a->no_progress, "No progress bar");
  cmd->callback([a, &commands] {
    commands.selected = [a] {
      const sweep::SweepSpec spec = sweep::loadSweep(a->sweep);
      sweep::SweepOptions o;
      o.out_dir = a->out.empty() ? "results/" + spec.name : a->out;
      o.jobs = a->jobs > 0 ? a->jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
      o.resume = a->resume;
      o.progress = !a->no_progress;
      io::createDirectories(o.out_dir);  // an unwritable --out fails here, before any episode
      const auto r = sweep::runSweep(spec, o);
      std::cout << "sweep '" << spec.name << "': " << r.episodes_total << " episodes (" << r.episodes_run << " run now, "
                << r.episodes_skipped << " resumed) on " << o.jobs << " worker(s) in " << r.wall_s << " s; results in "
                << o.out_dir << "/results.csv\n";
      std::ifstream md(o.out_dir + "/summary.md");
      std::cout << md.rdbuf();
      return 0;
    };
  });
}

}  // namespace ibis::apps
