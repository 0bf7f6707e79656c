#pragma once
/// Sweep specification: one base experiment, factors expanded into episodes (failure sets ×
/// fault types × onset times × seeds × worlds). Running them is sweep/run.h (worker processes,
/// results.csv in episode order, byte-identical whatever the number of workers, resumable);
/// the tables are sweep/aggregate.h (per-factor mean and 95 % confidence interval).
///
///   name: single_failures
///   experiment: sim1.yaml                 # the base (world, robot, controller, start, goal, Tmax)
///   factors:
///     failed_sensors:                     # exactly one of:
///       each_of: [FL, FC, FR, scanner]    #   every single sensor (+ the nominal run unless include_nominal: false)
///       # subsets_of: [FL, FC, FR]        #   every subset, the empty set included (2^n)
///       # k_subsets_of: {sensors: [...], k: 2}
///       # sets: [[], [FR], [FR, FL]]      #   explicit sets
///     include_nominal: true               # optional, for each_of / k_subsets_of
///     faults: [{type: comm_error}]        # fault templates (type + parameters), applied to every failed sensor
///     onset_s: [1.0]                      # fault onset times
///     seeds: [1, 2, 3, 4]                 # or {from: 1, to: 4}
///     worlds: [../../maps/paper.yaml]     # optional: other worlds with the same start/goal
#include <cstdint>
#include <string>
#include <vector>

#include "ibis/experiment/experiment_spec.h"
#include "ibis/io/yaml.h"

namespace ibis::sweep {

struct Episode {
  std::size_t index{0};
  std::size_t base{0};                     ///< index into SweepSpec::bases (one per world)
  std::vector<std::string> failed_sensors;
  std::size_t fault_template{0};           ///< index into SweepSpec::fault_templates
  double onset_s{0.0};
  experiment::RunSpec run;                             ///< name, seed and the faults of this episode
  std::vector<double> x;                   ///< the inputs of an analytic episode (sweep/analytic.h)
};

struct SweepSpec {
  /// The largest sweep ibis expands (checked from the factor sizes, before any episode exists).
  static constexpr std::size_t kMaxEpisodes = 10'000'000;
  std::string name;
  std::string source_file;
  std::string design_file;  ///< `design: FILE.csv`, empty without one
  std::string analytic;     ///< `analytic: KIND` (sweep/analytic.h): no robot, no base experiment
  std::vector<experiment::ExperimentSpec> bases;        ///< the base experiment on each world
  std::vector<std::string> world_names;
  std::vector<std::string> fault_template_names;  ///< e.g. "comm_error", "noise(sigma_m=0.5)"
  std::vector<Episode> episodes;
};

/// Loads and validates a sweep file and expands it. Every episode's fault schedule is parsed
/// and validated here, before anything runs; a factor that expands to nothing is an error.
[[nodiscard]] SweepSpec loadSweep(const std::string& path);

/// The reference of the sweep factors (docs/parameters.md).
[[nodiscard]] std::string sweepFactorsMarkdown();

/// A failure set as results.csv names it: "none", "FR", "FR+scanner" (sensors in set order).
[[nodiscard]] std::string failureSetName(const std::vector<std::string>& set);

/// A `seeds:` value of a sweep or a suite: a list of integers >= 0, or {from, to} (inclusive), at
/// most `max_seeds` of them; errors at the node (file:line: key).
[[nodiscard]] std::vector<std::uint64_t> expandSeeds(const io::Node& n, long long max_seeds);

}  // namespace ibis::sweep
