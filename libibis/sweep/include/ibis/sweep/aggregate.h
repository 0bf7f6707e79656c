#pragma once
/// Sweep summaries: per-factor tables of an existing results.csv, and the failure set × onset
/// table when both vary.
///
/// Per group (a factor level, or a cell of the two-factor table): episodes, the share that reached
/// the goal, the share with a collision, and per index the mean with its 95 % confidence
/// half-width (finite values: a missed goal's infinite s and T are left out of the means), the
/// median and quartiles (a missed goal's T counts as +inf there, so a median can read inf), and a
/// bimodality flag: Sarle's bimodality coefficient of the finite values above 5/9 (the value of
/// a uniform distribution) with at least 10 values. A mean ± CI of a bimodal group (a fast and a
/// slow route) describes no episode: read the median and quartiles, or split the group.
#include <cstddef>
#include <string>
#include <vector>

namespace ibis::sweep {

constexpr double kBimodalityThreshold = 5.0 / 9.0;
constexpr std::size_t kMinBimodalN = 10;

/// Sarle's bimodality coefficient (g² + 1) / (k + 3 (n−1)² / ((n−2)(n−3))) with the sample
/// skewness g and excess kurtosis k; NaN for fewer than 4 values or no spread.
[[nodiscard]] double bimodalityCoefficient(const std::vector<double>& values);

/// The aggregate tables of an existing results.csv (Markdown); also writes summary.csv beside it
/// and, when the failure set and the onset both vary, summary_two_factor.csv.
std::string aggregateResults(const std::string& results_csv, const std::string& summary_csv);

}  // namespace ibis::sweep
