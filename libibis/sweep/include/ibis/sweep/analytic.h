#pragma once
/// Analytic episode kinds: a sweep whose episodes evaluate a function with known sensitivity
/// indices instead of driving the robot, so the whole pipeline (design matrix, sweep engine,
/// shards, analysis) can be checked against exact values.
///
///   name: ishigami_check
///   analytic: ishigami          # y = sin x1 + 7 sin² x2 + 0.1 x3⁴ sin x1, x_i in [-π, π]
///   design: design.csv          # columns x1,x2,x3 (every row: one episode)
///
/// results.csv: episode, the inputs, y. Sobol indices of the Ishigami function (a = 7, b = 0.1):
/// S1 = 0.3139, 0.4424, 0; ST = 0.5576, 0.4424, 0.2437; S13 = 0.2437.
#include <string>
#include <vector>

#include "ibis/io/yaml.h"
#include "ibis/sweep/sweep.h"

namespace ibis::sweep {

/// The names of the analytic kinds ("ishigami").
[[nodiscard]] std::vector<std::string> analyticKinds();

/// The input names of a kind (x1, x2, x3 for ishigami).
[[nodiscard]] std::vector<std::string> analyticInputs(const std::string& kind);

/// The function's value at x (x has analyticInputs(kind).size() values).
[[nodiscard]] double evaluateAnalytic(const std::string& kind, const std::vector<double>& x);

/// Fills spec (analytic, design_file, episodes with their inputs) from the `analytic:` kind and the
/// design file; ConfigError at design.csv:line for anything wrong.
void expandAnalytic(const io::Node& kind, const io::Node& design, SweepSpec& spec);

/// The columns of an analytic sweep's results.csv: episode, the inputs, y.
[[nodiscard]] std::vector<std::string> analyticColumns(const std::string& kind);

/// An analytic episode's row.
[[nodiscard]] std::string analyticRow(const SweepSpec& spec, const Episode& e);

}  // namespace ibis::sweep
