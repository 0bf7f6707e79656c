#pragma once
/// Model identification of the study's unpublished laws (`ibis reconstruct`, docs/readings.md).
///
/// A readings file names candidate readings; each is a set of overrides on a base controller file
/// (sub-behaviour variants, the alpha law, WaterTank settings, any key) and optionally its own
/// free-parameter set. For every reading:
///   1. calibrate() on the calibration run alone (the study's Simulation 1);
///   2. run every run with a reference (the calibration run and the predicted ones) with the fitted
///      controller on the same seeds;
///   3. score: pairwise orderings matched on the seed means (6 indices x pairs of runs; 18 for three
///      runs), their range over the individual seeds, the mean absolute relative error per run, and
///      the calibration run's largest relative error.
/// The table is sorted by: the target met (orderings >= kTargetOrderings and the calibration run
/// within kTargetSim1Error on every index) first, then orderings (more first), then the mean
/// relative error of the predicted runs (smaller first), then the name. Deterministic: readings run
/// in forked workers (sweep::execute) and their rows come back in file order.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "ibis/calibration/calibration.h"
#include "ibis/control/params.h"
#include "ibis/core/error.h"
#include "ibis/experiment/experiment_spec.h"

namespace ibis::calibration {

inline constexpr int kTargetOrderings = 15;
inline constexpr double kTargetSim1Error = 0.05;

struct Reading {
  std::string name;                  ///< [A-Za-z0-9_-]+, unique in the file
  std::string rests_on;              ///< the study's sentence the reading rests on
  std::string doc;                   ///< what the reading changes
  control::ControllerParams controller;  ///< the base controller with the reading's overrides
  std::vector<std::string> params;   ///< free parameters (empty: defaultCalibrationParams())
  Where where;
};

struct ReadingsSpec {
  std::string source_file;
  std::string base_file;             ///< controller file the overrides apply to
  std::string calibrate_on;          ///< run to calibrate on (default: the experiment's first)
  int seeds{3}, starts{4}, max_iterations{16};
  std::vector<Reading> readings;
};

/// Loads and validates a readings file against the experiment (`file:line: key.path` errors,
/// ConfigError). `base` applies when the file has no `base:` key.
[[nodiscard]] ReadingsSpec loadReadings(const std::string& path, const experiment::ExperimentSpec& spec);

struct RunPrediction {
  std::string run;
  bool calibrated{false};            ///< the calibration run (not a prediction)
  std::array<double, 6> reference{};
  std::vector<SeedIndices> seeds;
  std::array<double, 6> mean{}, sd{};  ///< over the seeds (sd: sample, 0 for one seed)
  double mare{0.0};                  ///< mean over the six indices of |mean - reference| / reference
  double max_error{0.0};             ///< largest |mean - reference| / reference
  int reached{0};
};

struct ReadingScore {
  std::string name;
  double cost_before{0.0}, cost_after{0.0};
  std::vector<std::string> params;
  std::vector<double> fitted;
  long simulations{0};
  std::vector<RunPrediction> runs;   ///< every run with a reference, in the experiment's order
  int orderings{0}, pairs{0};        ///< on the seed means
  int orderings_min{0}, orderings_max{0};  ///< over the individual seeds
  double sim1_max_error{0.0};        ///< the calibration run's largest relative error
  double prediction_mare{0.0};       ///< mean of the predicted runs' mare
  bool target{false};
};

struct ReconstructOptions {
  int jobs{1};
  /// Override the file's budget when > 0.
  int seeds{0}, starts{0}, max_iterations{0};
  std::vector<std::string> only;     ///< run only these readings (empty: all)
};

/// Calibrates and scores one reading; writes nothing.
[[nodiscard]] ReadingScore scoreReading(const experiment::ExperimentSpec& spec, const ReadingsSpec& readings,
                                        const Reading& reading, std::string* calibrated_yaml);

/// Everything: scores all readings (forked workers), writes DIR/<reading>/controller.yaml, and
/// returns the scores sorted as documented above.
[[nodiscard]] std::vector<ReadingScore> reconstruct(const experiment::ExperimentSpec& spec, ReadingsSpec readings,
                                                    const ReconstructOptions& options, const std::string& out_dir);

/// Outputs: the sorted Markdown table, its CSV, and the per-index predictions CSV.
[[nodiscard]] std::string reconstructMarkdown(const std::vector<ReadingScore>& sorted, const ReadingsSpec& readings);
[[nodiscard]] std::string reconstructCsv(const std::vector<ReadingScore>& sorted);
[[nodiscard]] std::string predictionsCsv(const std::vector<ReadingScore>& sorted);

/// Ordering count of index means (helper, exposed for tests): for each index k and each pair of
/// runs (a, b), whether sign(ours_a - ours_b) == sign(ref_a - ref_b).
[[nodiscard]] int countOrderings(const std::vector<std::array<double, 6>>& ours,
                                 const std::vector<std::array<double, 6>>& reference, int* pairs = nullptr);

}  // namespace ibis::calibration
