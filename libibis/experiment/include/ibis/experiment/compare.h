#pragma once
/// `ibis compare`: every run of an experiment driven by each controller — the IBIS algorithm, a
/// path tracker on the exact shortest path and on each OMPL planner's path, and MRPT's reactive
/// navigator — under the same world, sensors and fault schedule, in one table per run.
#include <string>
#include <vector>

#include "ibis/experiment/experiment_spec.h"
#include "ibis/experiment/runner.h"

namespace ibis::experiment {

struct ComparisonRow {
  RunResult result;
  double path_length_ratio{0.0};  ///< s / optimum length (inf when the goal was missed)
  double time_ratio{0.0};         ///< T / (optimum length / speed cap)
};

struct RunComparison {
  std::string run;
  double optimum_length_m{0.0};   ///< exact shortest path (footprint's enclosing disc) to the goal tolerance circle (NaN: none)
  double optimum_time_s{0.0};     ///< optimum length driven at the semiautonomy speed cap
  std::vector<ComparisonRow> rows;
};

struct CompareOptions {
  /// PRM* is not in the default list: OMPL's PRM* grows its roadmap in time slices (and checks
  /// for a solution in a second thread), so no iteration budget makes it reproducible. Name it
  /// with --controllers to include it; its rows then vary from run to run.
  std::vector<std::string> controllers{"ibis", "path_tracker(optimum)", "path_tracker(rrtstar)",
                                       "path_tracker(informed_rrtstar)", "path_tracker(bitstar)", "mrpt_reactive"};
  std::uint64_t plan_iterations{5000};  ///< OMPL budget in iterations (reproducible; PRM* ignores it)
  std::string out_dir;                  ///< writes compare.md and compare.csv there when set
};

/// The controller names compare accepts: the registered controllers, the path tracker as
/// "path_tracker(<reference planner>)" ("ibis, path_tracker(optimum|rrtstar|...), mrpt_reactive").
[[nodiscard]] std::string compareControllerNames();

/// Runs the comparison; throws ConfigError for an unknown controller name.
[[nodiscard]] std::vector<RunComparison> compareControllers(const ExperimentSpec& spec, const CompareOptions& options);
[[nodiscard]] std::string formatComparisonMarkdown(const ExperimentSpec& spec, const std::vector<RunComparison>& cmp);
[[nodiscard]] std::string formatComparisonCsv(const std::vector<RunComparison>& cmp);

}  // namespace ibis::experiment
