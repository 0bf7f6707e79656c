#pragma once
/// Sweep summaries: per-factor tables of an existing results.csv.
#include <string>

namespace ibis::sweep {

/// The aggregate tables of an existing results.csv (Markdown); also writes summary.csv beside it.
std::string aggregateResults(const std::string& results_csv, const std::string& summary_csv);

}  // namespace ibis::sweep
