#pragma once
/// `ibis plan`: the exact optimum and OMPL planners on one world, compared.
/// Outputs (when out_dir is set): optimum.csv and <planner>.csv (x_m,y_m), plan.json
/// (optimum_length_m and, per planner, length_m, time_s, gap_to_optimum = length / optimum - 1,
/// solved), and with benchmark_runs > 0 an OMPL benchmark log benchmark.log (for
/// ompl_benchmark_statistics / Planner Arena).
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "ibis/planning/ompl_planner.h"
#include "ibis/planning/visibility_graph.h"
#include "ibis/world/world.h"

namespace ibis::planning {

struct PlanRequest {
  Vec2 start{0.0, 0.0};
  Vec2 goal{0.0, 0.0};
  double radius_m{0.7766};      ///< disc radius (footprint half-diagonal + margin)
  double robot_height_m{0.95};
  std::vector<std::string> planners;  ///< OMPL planner names, in output order
  PlannerOptions options;       ///< iterations (or time) per planner (planner name ignored)
  /// Wall-clock budget of the whole comparison [s] (infinite: none). The exact search gets what
  /// is left of it, then each planner in turn an equal share of the rest (options.time_s is then
  /// ignored unless options.iterations is set, which bounds work instead of time).
  double time_budget_s{std::numeric_limits<double>::infinity()};
  unsigned benchmark_runs{0};   ///< > 0: also run ompl::tools::Benchmark with this many runs per planner
  std::uint32_t seed{1};        ///< recorded in plan.json (seedOmpl is the caller's job: once per process)
  std::string out_dir;          ///< empty: nothing written
};

struct PlanReport {
  std::string world_name;
  std::string world_file;
  PlanRequest request;
  std::optional<ExactPath> optimum;
  bool optimum_timed_out{false};  ///< the exact search ran out of the budget (no optimum known)
  double optimum_time_s{0.0};
  std::vector<PlanResult> results;
  std::string benchmark_log;  ///< path of the written log (empty: none)
};

/// Runs the exact planner and every requested OMPL planner; writes the outputs when
/// request.out_dir is set (creating it). Unknown planner names: ConfigError.
[[nodiscard]] PlanReport runPlanComparison(const world::World& world, const PlanRequest& request);

/// Relative gap length / optimum - 1 (NaN without an optimum or a solution).
[[nodiscard]] double gapToOptimum(const PlanReport& report, const PlanResult& result);

/// The comparison as a text table.
[[nodiscard]] std::string formatPlanTable(const PlanReport& report);

}  // namespace ibis::planning
