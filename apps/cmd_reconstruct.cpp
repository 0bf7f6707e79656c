// ibis reconstruct EXPERIMENT.yaml --readings R.yaml --out DIR [--jobs J] [--seeds N] [--starts K]
//                  [--max-iterations M] [--only name,...]
#include <chrono>
#include <iostream>

#include "commands.h"
#include "ibis/calibration/reconstruct.h"
#include "ibis/experiment/experiment_spec.h"
#include "ibis/io/files.h"
#include "ibis/sweep/executor.h"

namespace ibis::apps {

void addReconstructCommand(CLI::App& app, Commands& commands) {
  auto* cmd = app.add_subcommand(
      "reconstruct", "Calibrate each candidate reading of the unpublished laws on one run, score its predictions of the others");
  struct Args {
    std::string experiment, readings, out;
    int jobs{1}, seeds{0}, starts{0}, max_iterations{0};
    std::vector<std::string> only;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("experiment", a->experiment, "Experiment file with the runs and their references")->required()->check(inputFile());
  cmd->add_option("--readings", a->readings, "Readings file (docs/readings.md)")->required()->check(inputFile());
  cmd->add_option("--out", a->out, "Output folder: reconstruct.md, reconstruct.csv, predictions.csv, <reading>/controller.yaml")
      ->required();
  cmd->add_option("--jobs,-j", a->jobs, "Worker processes (readings in parallel)")
      ->check(unsignedInteger())->check(CLI::Range(1, 64))->capture_default_str();
  cmd->add_option("--seeds", a->seeds, "Seeds per evaluation (default: the file's budget)")
      ->check(unsignedInteger())->check(CLI::Range(1, 100));
  cmd->add_option("--starts", a->starts, "Calibration starts per reading (default: the file's budget)")
      ->check(unsignedInteger())->check(CLI::Range(1, 100));
  cmd->add_option("--max-iterations", a->max_iterations, "Ceres iterations per start (default: the file's budget)")
      ->check(unsignedInteger())->check(CLI::Range(1, 1000));
  cmd->add_option("--only", a->only, "Only these readings (comma separated)")->delimiter(',');
  cmd->callback([a, &commands] {
    commands.selected = [a] {
      const experiment::ExperimentSpec spec = experiment::loadExperiment(a->experiment);
      const calibration::ReadingsSpec rs = calibration::loadReadings(a->readings, spec);
      calibration::ReconstructOptions o;
      o.jobs = a->jobs;
      o.seeds = a->seeds;
      o.starts = a->starts;
      o.max_iterations = a->max_iterations;
      o.only = a->only;
      calibration::ReadingsSpec used = rs;  // the budget the table reports
      if (o.seeds > 0) used.seeds = o.seeds;
      if (o.starts > 0) used.starts = o.starts;
      if (o.max_iterations > 0) used.max_iterations = o.max_iterations;
      io::createDirectories(a->out);
      const auto t0 = std::chrono::steady_clock::now();
      std::vector<calibration::ReadingScore> scores;
      try {
        scores = calibration::reconstruct(spec, rs, o, a->out);
      } catch (const sweep::ExecutionError& e) {
        std::cerr << "error: " << e.what() << "\n";
        return 1;
      }
      const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const std::string md = calibration::reconstructMarkdown(scores, used);
      io::writeFileAtomically(a->out + "/reconstruct.md", md);
      io::writeFileAtomically(a->out + "/reconstruct.csv", calibration::reconstructCsv(scores));
      io::writeFileAtomically(a->out + "/predictions.csv", calibration::predictionsCsv(scores));
      std::cout << md << "\n" << scores.size() << " readings on " << o.jobs << " worker(s) in " << wall_s
                << " s; written: " << a->out << "/reconstruct.md, reconstruct.csv, predictions.csv\n";
      return 0;
    };
  });
}

}  // namespace ibis::apps
