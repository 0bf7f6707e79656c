#pragma once
/// The world suite (`ibis suite`): generated worlds (worldgen) x controllers x conditions x seeds,
/// run through the sweep executor's workers and scored as the BARN benchmark scores:
/// score = reached x min(1, optimum time / T), the optimum time being the exact shortest path of
/// the footprint's disc driven at the speed cap. docs/worlds.md describes the files.
///
///   name: suite
///   experiment: base.yaml            # robot, controller (the study's), dt, localisation, checks;
///                                    # its world, start, goal, Tmax and runs are replaced per world
///   speed_cap_mps: 1.31              # for the optimum time
///   t_max: {base_s: 30, per_optimum_s: 3}   # Tmax = base_s + per_optimum_s x optimum time
///   controllers:                     # name -> {type (ControllerRegistry), controller: file (type ibis)}
///     ibis: {type: ibis}
///     ibis_robust: {type: ibis, controller: ../controllers/robust.yaml}
///     mrpt_reactive: {type: mrpt_reactive}
///     path_tracker: {type: path_tracker}
///   default_controllers: [ibis, mrpt_reactive, path_tracker]
///   grid: {kinds: [field, corridor], difficulties: [0, 0.5, 1], seeds: {from: 1, to: 7}}   # and/or
///   worlds: [{kind: field, seed: 3, difficulty: 0.5}]
///
/// A conditions file (--faults F.yaml) adds failure conditions to the healthy one:
///   conditions: [{name: FR, faults: [{sensor: FR, type: comm_error, onset_s: 1.0}]}]
#include <cstdint>
#include <string>
#include <vector>

#include "ibis/experiment/experiment_spec.h"

namespace ibis::sweep {

struct SuiteWorldSpec {
  std::string kind;
  std::uint64_t seed{1};
  double difficulty{0.5};
};

struct SuiteController {
  std::string name;
  std::string type{"ibis"};
  control::ControllerParams params;  ///< type ibis: the controller file's, else the base's
};

struct SuiteCondition {
  std::string name{"healthy"};
  std::vector<faults::FaultSpec> faults;
};

struct SuiteSpec {
  std::string name;
  std::string source_file;
  experiment::ExperimentSpec base;
  double speed_cap_mps{1.0};
  double t_max_base_s{30.0};
  double t_max_per_optimum{3.0};
  std::vector<SuiteController> controllers;
  std::vector<std::string> default_controllers;
  std::vector<SuiteWorldSpec> worlds;
};

[[nodiscard]] SuiteSpec loadSuite(const std::string& path);
/// The conditions of a --faults file (names unique, not "healthy").
[[nodiscard]] std::vector<SuiteCondition> loadConditions(const std::string& path,
                                                         const SensorSuiteSpec& sensors);

struct SuiteOptions {
  std::string out_dir;
  std::vector<std::string> controllers;  ///< names from the suite; empty: default_controllers
  std::vector<SuiteCondition> conditions{SuiteCondition{}};  ///< healthy first
  int seeds{3};                          ///< run seeds 1..seeds per world
  int jobs{1};
  bool progress{false};
};

struct SuiteReport {
  std::size_t worlds{0};
  std::size_t episodes{0};
  double generate_s{0.0};
  double wall_s{0.0};
};

/// The suite.csv columns.
[[nodiscard]] const std::vector<std::string>& suiteColumns();

/// Generates the worlds (written to out_dir/worlds/), runs every episode in the workers and writes
/// out_dir/suite.csv (episode order, the same bytes for any number of jobs) and out_dir/summary.md.
/// ConfigError for an unknown controller name.
SuiteReport runSuite(const SuiteSpec& spec, const SuiteOptions& options);

/// summary.md from the rows of suite.csv (success, collision, fall and stuck rates and the mean
/// score per controller x condition, then by kind, by difficulty band, and by kind x band).
[[nodiscard]] std::string suiteSummary(const std::vector<std::vector<std::string>>& rows);

}  // namespace ibis::sweep
