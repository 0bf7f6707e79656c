#pragma once
/// Calibration of the controller's free gains to one reported simulation (`ibis calibrate`).
///
/// The study publishes only the weights c1..c4 and alpha(n) (docs/study.md#3-the-semiautonomy-algorithm-as-published); the sub-behaviour
/// gains and the WaterTank law are reimplementation choices. This fits a few of them, within
/// documented bounds, to the six indices of one run (the study's Simulation 1): nonlinear least
/// squares (Ceres, Levenberg-Marquardt with bounds, single-threaded) on the relative errors
///   r_k = (mean over seeds of index_k - reference_k) / reference_k,  k = E, S, s, T, vmax, vmean,
/// plus a collision residual (share of the seeds that touched an obstacle). The other simulations
/// are then predictions of the fitted controller.
///
/// The indices are only piecewise smooth in the gains (a gap the robot threads or not, a WaterTank
/// switch, the step at which e <= 0.5 m): each index is averaged over several seeds, the Jacobian
/// is a central difference with a step of a few per cent of each parameter's range (in normalised
/// [0, 1] coordinates, the stencil kept inside the bounds) so that it sees the trend rather than
/// the steps, and a run that does not reach the goal gets a large but finite substitute for s and
/// T (s: the distance driven plus the remaining goal distance; T: Tmax scaled up by the remaining
/// share of the start-goal distance). Residuals are clipped to +-kResidualCap.
///
/// Multi-start: start 0 is the base controller (clamped into the bounds), starts 1..K-1 are
/// uniform in [0.05, 0.95]^p from ibis::Rng(start_seed).child("calibration/start/<k>"); the lowest
/// final cost wins. Everything is deterministic: same spec, options -> same result.
///
/// Free parameters (the catalogue: the calibratable rows of control/params_table.h, with their
/// bounds; the default set is marked *):
///  * semiautonomy_speed_max_mps        [1.0, 1.6] m/s  wheel-command cap: vmax (study 1.34 m/s)
///  * speed.proximity_slowdown_m        [1.0, 8.0] m    clearance below which V ramps down: vmean, S
///  * speed.proximity_speed_min         [0.1, 0.8]      V share kept right beside an obstacle: vmean, S
///  * speed.goal_slowdown_distance_m    [1.0, 8.0] m    final approach ramp: T, E, vmean
///  * speed.obstacle_slowdown_distance_m [3.0, 12.0] m  braking for an obstacle on the path: vmean, S
///  * vfh.safety_distance_m             [0.0, 0.6] m    enlarges obstacles in the histogram: detour s
///  * heading.gain_per_s                [0.4, 2.0] 1/s  K_psi; vfh.heading_gain_per_s follows as
///                                                      K_psi / c3 (params.h): swerve and return, s
///    speed.avoid_speed_share           [0.3, 0.9]      forward share carried by sub-behaviours 3-4
///                                                      (weakly seen in Sim 1, drives Sim 3's vmax)
///    vfh.wide_valley_deg               [8, 40] deg     candidate offset inside wide valleys: detour s
///    braitenberg.turn_gain             [0.5, 3.0]      crossed inhibition of the rangefinders
///    water_tank.capacity_m             [1.0, 8.0] m    WaterTank overflow level (behaviour switching)
/// Not free: the study's weights c1..c4 and alpha(n), the geometry (footprint, corridor), detection.
#include <array>
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "ibis/control/params.h"
#include "ibis/experiment/experiment_spec.h"
#include "ibis/experiment/runner.h"

namespace ibis::calibration {

/// One free parameter: a name (its YAML key path in the controller file), physical bounds and
/// accessors into ControllerParams (from its row of the controller table).
struct CalibParam {
  std::string name;
  double lo{0.0}, hi{1.0};  ///< physical bounds (YAML units: *_deg keys in degrees)
  std::string unit;
  std::string doc;
  std::function<double(const control::ControllerParams&)> get;  ///< in YAML units
  std::function<void(control::ControllerParams&, double)> set;

  [[nodiscard]] double toNormalised(double physical) const { return (physical - lo) / (hi - lo); }
  /// u is clamped to [0, 1], so the result is always within the bounds.
  [[nodiscard]] double toPhysical(double u) const;
};

/// Every parameter that can be calibrated, in a fixed order.
[[nodiscard]] const std::vector<CalibParam>& calibrationCatalogue();
/// Names of the default free set (the * entries above).
[[nodiscard]] std::vector<std::string> defaultCalibrationParams();
/// The named parameters in the given order; ConfigError on an unknown or repeated name.
[[nodiscard]] std::vector<CalibParam> selectCalibrationParams(const std::vector<std::string>& names);

/// Normalised coordinates of `p`'s values (clamped to [0, 1]).
[[nodiscard]] std::vector<double> normalisedFrom(const std::vector<CalibParam>& set, const control::ControllerParams& p);
/// Writes the physical values of the normalised vector u (clamped) into p.
void applyNormalised(const std::vector<CalibParam>& set, const std::vector<double>& u, control::ControllerParams& p);

/// The six indices, in residual order.
inline constexpr std::array<const char*, 6> kCalibIndexNames{{"E_m2s", "S_mps", "s_m", "T_s", "vmax_mps", "vmean_mps"}};
inline constexpr int kCalibResiduals = 7;  ///< six relative errors + the collision share
inline constexpr double kResidualCap = 10.0;

/// One evaluation of the objective at a parameter point.
struct CalibEvaluation {
  std::array<double, 6> index{};     ///< seed means (finite substitutes for unreached runs)
  std::array<double, kCalibResiduals> residual{};
  int reached{0};                    ///< seeds that reached the goal
  int collided{0};                   ///< seeds with at least one collision
  double cost{0.0};                  ///< 0.5 sum r^2 (Ceres' convention)
};

/// One run's indices with the calibration's finite substitutes for an unreached goal.
struct SeedIndices {
  std::array<double, 6> v{};  ///< kCalibIndexNames order
  bool reached{false}, collided{false};
};
[[nodiscard]] SeedIndices runIndices(const experiment::ExperimentSpec& spec, const experiment::RunSpec& run);

struct CalibrationOptions {
  std::vector<std::string> params;   ///< empty: defaultCalibrationParams()
  std::vector<std::uint64_t> seeds;  ///< empty: {run.seed, run.seed + 1, run.seed + 2}
  int starts{4};
  int max_iterations{16};            ///< per start (Ceres iterations)
  double diff_step{0.04};            ///< central-difference step in normalised coordinates
  std::uint64_t start_seed{1};       ///< seeds the random start points
  /// Progress lines (one per Ceres iteration and per start); may be empty.
  std::function<void(const std::string&)> log;
};

struct CalibStart {
  std::vector<double> u0, u;  ///< normalised start and end point
  double cost0{0.0}, cost{0.0};
  int iterations{0};
  std::string termination;    ///< Ceres' report
};

struct CalibrationResult {
  std::vector<CalibParam> params;
  std::vector<std::uint64_t> seeds;
  std::vector<double> initial, fitted;   ///< physical values: base controller, best fit
  CalibEvaluation before, after;          ///< at the base controller and at the best fit
  std::vector<CalibStart> starts;
  int best_start{0};
  control::ControllerParams controller;  ///< the base controller with the fitted values
  experiment::ReferenceIndices reference;
  long evaluations{0};                    ///< distinct parameter points simulated
  long simulations{0};                    ///< closed-loop runs (evaluations x seeds)
};

/// The objective: the indices of `run` of `spec` with the free parameters at u, averaged over
/// the seeds, against the reference. Evaluations are memoised by the exact point.
class CalibrationObjective {
 public:
  CalibrationObjective(experiment::ExperimentSpec spec, experiment::RunSpec run, std::vector<CalibParam> params,
                       std::vector<std::uint64_t> seeds, experiment::ReferenceIndices reference);
  [[nodiscard]] const CalibEvaluation& evaluate(const std::vector<double>& u);
  [[nodiscard]] std::size_t size() const { return params_.size(); }
  [[nodiscard]] long evaluations() const { return static_cast<long>(cache_.size()); }
  [[nodiscard]] long simulations() const { return evaluations() * static_cast<long>(seeds_.size()); }
  [[nodiscard]] const experiment::ExperimentSpec& spec() const { return spec_; }

 private:
  experiment::ExperimentSpec spec_;
  experiment::RunSpec run_;
  std::vector<CalibParam> params_;
  std::vector<std::uint64_t> seeds_;
  std::array<double, 6> ref_{};
  std::map<std::vector<double>, CalibEvaluation> cache_;
};

/// The run's reference (run-level, else the experiment's); ConfigError when absent or when one
/// of the six indices is missing or not a positive finite number.
[[nodiscard]] experiment::ReferenceIndices calibrationReference(const experiment::ExperimentSpec& spec, const experiment::RunSpec& run);

/// Fits the free parameters of spec.controller (the base) to `run`. ConfigError on bad options.
[[nodiscard]] CalibrationResult calibrate(const experiment::ExperimentSpec& spec, const experiment::RunSpec& run, const CalibrationOptions& options);

/// A complete controller file: `header` (each line prefixed "# "), a block recording the seeds,
/// the fitted values with their bounds and the residuals before/after, then toYaml(controller).
[[nodiscard]] std::string calibratedControllerYaml(const CalibrationResult& result, const std::string& header);

/// Console table: the index means before and after beside the reference, relative errors, cost.
[[nodiscard]] std::string formatCalibrationTable(const CalibrationResult& result);

}  // namespace ibis::calibration
