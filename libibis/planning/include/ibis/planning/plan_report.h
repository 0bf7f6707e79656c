#pragma once
/// `ibis plan`: the exact optimum and OMPL planners on one world, compared.
/// Outputs (when out_dir is set): optimum.csv and <planner>.csv (x_m,y_m), plan.json
/// (optimum_length_m and, per planner, length_m, time_s, gap_to_optimum = length / optimum - 1,
/// solved), and with benchmark_runs > 0 an OMPL benchmark log benchmark.log (for
/// ompl_benchmark_statistics / Planner Arena).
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
  PlannerOptions options;       ///< time budget / iterations shared by all planners (planner name ignored)
  unsigned benchmark_runs{0};   ///< > 0: also run ompl::tools::Benchmark with this many runs per planner
  std::uint32_t seed{1};        ///< recorded in plan.json (seedOmpl is the caller's job: once per process)
  std::string out_dir;          ///< empty: nothing written
};

struct PlanReport {
  std::string world_name;
  std::string world_file;
  PlanRequest request;
  std::optional<ExactPath> optimum;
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
