#pragma once
/// OMPL reference planners in R^2 for the disc clearance model (clearance.h). OMPL's headers stay
/// in libibis/planning/src: this header only speaks ibis types.
///
/// Setup (spec docs/library-notes.md#ompl): ob::RealVectorStateSpace(2) over the free bounds, state validity =
/// InflatedObstacles::pointFree, motions checked exactly against the inflated obstacles (a custom
/// motion validator, so no segment can clip a corner between two sampled states), the validity
/// resolution set to a fraction of the space extent (used by interpolation), a path-length
/// objective with an optional cost threshold, then simplification and interpolation.
///
/// Determinism: OMPL draws every sampler seed from one process-wide generator that can be seeded
/// only once, before any planner exists (seedOmpl). A run is then reproducible when it stops on an
/// iteration count (PlannerOptions::iterations) instead of wall time; PRM* is never reproducible
/// (OMPL grows its roadmap while a second thread searches it).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "ibis/core/geometry.h"
#include "ibis/planning/clearance.h"

namespace ibis::planning {

/// Planner names accepted by planOmpl: rrtstar, informed_rrtstar, prmstar, bitstar.
[[nodiscard]] const std::vector<std::string>& omplPlannerNames();
/// The exact shortest path (visibility_graph.h) as a reference planner.
inline constexpr const char* kExactPlannerName = "optimum";
/// Every reference planner: "optimum", then the OMPL planners.
[[nodiscard]] const std::vector<std::string>& referencePlannerNames();
[[nodiscard]] bool isOmplPlanner(const std::string& name);

/// Seeds OMPL's process-wide generator (seed >= 1). Returns false (and changes nothing) when it
/// was already seeded in this process or a planner already exists.
bool seedOmpl(std::uint32_t seed);

struct PlannerOptions {
  std::string planner{"rrtstar"};
  double time_s{1.0};                       ///< planning budget (wall time)
  std::optional<std::uint64_t> iterations;  ///< stop after this many planner iterations instead (reproducible)
  std::optional<double> cost_threshold_m;   ///< stop as soon as a path this short is found
  double range_m{0.0};                      ///< RRT* / InformedRRT* extension range; 0: OMPL's default (0.2 x extent)
  double validity_resolution{0.002};        ///< fraction of the space extent (0.002 x 41 m = 8 cm on the paper world)
  bool simplify{true};                      ///< shortcutting + smoothing after planning (deterministic simplifyMax)
  bool interpolate{true};                   ///< densify the path at the validity resolution
};

struct PlanResult {
  std::string planner;
  bool solved{false};          ///< an exact solution (reaches the goal) was found
  std::vector<Vec2> path;      ///< body-origin waypoints, start first (empty when not solved)
  double length_m{0.0};        ///< length of `path` (after simplification)
  double raw_length_m{0.0};    ///< planner's own best path length, before simplification
  double time_s{0.0};          ///< planning time (solve() only)
  double simplify_time_s{0.0};
};

/// Plans from start to goal. ConfigError-free: an unknown planner name is a logic error (check
/// with isOmplPlanner first). Start or goal not free: solved = false.
[[nodiscard]] PlanResult planOmpl(const InflatedObstacles& obstacles, const Vec2& start, const Vec2& goal,
                                  const PlannerOptions& options);

struct BenchmarkOptions {
  std::vector<std::string> planners;  ///< names as omplPlannerNames()
  double time_s{1.0};                 ///< per run
  unsigned runs{10};
  double max_memory_mb{4096.0};
  std::string experiment_name{"ibis"};
  /// Extra experiment parameters written to the log (name, value), e.g. the optimum length.
  std::vector<std::pair<std::string, double>> parameters;
};

/// Runs ompl::tools::Benchmark (each planner named as in omplPlannerNames) and writes its .log
/// (readable by ompl_benchmark_statistics -> Planner Arena SQLite database) to log_path.
/// The log is written atomically (io::AtomicFile): OutputError when it cannot be.
void runOmplBenchmark(const InflatedObstacles& obstacles, const Vec2& start, const Vec2& goal,
                      const BenchmarkOptions& options, const std::string& log_path);

}  // namespace ibis::planning
