#include "ibis/sweep/aggregate.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <map>
#include <sstream>

#include "ibis/core/format.h"
#include "ibis/core/stats.h"
#include "ibis/io/csv.h"

namespace ibis::sweep {
namespace {

/// A summary.csv cell: 9 significant digits, empty for NaN.
std::string num(double v) { return std::isnan(v) ? "" : format::general(v, 9); }

}  // namespace

std::string aggregateResults(const std::string& results_csv, const std::string& summary_csv) {
  std::ifstream in(results_csv);
  std::string line;
  if (!std::getline(in, line)) return "";
  const auto cols = io::splitCsvRecord(line);
  auto col = [&cols](const std::string& name) {
    return static_cast<std::size_t>(std::find(cols.begin(), cols.end(), name) - cols.begin());
  };
  const std::vector<std::string> factors = {"world", "failed_sensors", "n_failed", "fault", "onset_s"};
  const std::vector<std::string> metrics = {"E_m2s", "S_mps", "s_m", "T_s", "vmax_mps", "vmean_mps", "min_clearance_m",
                                           "handovers", "detected", "false_alarms"};
  // factor -> level -> (episodes, reached, collisions, metric accumulators); levels keep first-seen order
  struct Level {
    long episodes{0}, reached{0}, collisions{0};
    std::vector<stats::MeanCi> m;
  };
  std::map<std::string, std::vector<std::pair<std::string, Level>>> table;
  while (std::getline(in, line)) {
    const auto f = io::splitCsvRecord(line);
    if (f.size() != cols.size()) continue;
    for (const auto& factor : factors) {
      auto& levels = table[factor];
      const std::string& value = f[col(factor)];
      auto it = std::find_if(levels.begin(), levels.end(), [&](const auto& l) { return l.first == value; });
      if (it == levels.end()) {
        levels.push_back({value, Level{0, 0, 0, std::vector<stats::MeanCi>(metrics.size())}});
        it = levels.end() - 1;
      }
      Level& L = it->second;
      ++L.episodes;
      L.reached += f[col("reached")] == "1";
      L.collisions += std::stol(f[col("collisions")]) > 0;
      for (std::size_t k = 0; k < metrics.size(); ++k) {
        const std::string& v = f[col(metrics[k])];
        if (v.empty() || v == "inf") continue;  // s and T are infinite when the goal is missed
        L.m[k].add(std::stod(v));
      }
    }
  }
  std::ostringstream md;
  std::ofstream csv(summary_csv);
  csv << "factor,level,episodes,reached_fraction,collision_fraction";
  for (const auto& m : metrics) csv << ',' << m << "_mean," << m << "_ci95";
  csv << '\n';
  for (const auto& factor : factors) {
    const auto& levels = table[factor];
    if (levels.size() < 2 && factor != "failed_sensors") continue;  // a constant factor says nothing
    md << "\n### by " << factor << "\n\n| " << factor << " | episodes | reached | collided |";
    for (const auto& m : metrics) md << ' ' << m << " |";
    md << "\n|---|---:|---:|---:|";
    for (std::size_t k = 0; k < metrics.size(); ++k) md << "---:|";
    md << '\n';
    for (const auto& [value, L] : levels) {
      md << "| " << value << " | " << L.episodes << " | " << std::fixed << std::setprecision(3)
         << static_cast<double>(L.reached) / L.episodes << " | " << static_cast<double>(L.collisions) / L.episodes << " |";
      csv << factor << ",\"" << value << "\"," << L.episodes << ',' << num(static_cast<double>(L.reached) / L.episodes)
          << ',' << num(static_cast<double>(L.collisions) / L.episodes);
      for (const auto& acc : L.m) {
        const double ci = acc.ci95();
        if (acc.n() == 0)
          md << " inf";  // no finite value: s and T of runs that all missed the goal
        else
          md << ' ' << std::setprecision(3) << acc.mean();
        if (std::isfinite(ci)) md << " ± " << ci;
        md << " |";
        csv << ',' << num(acc.mean()) << ',' << num(ci);
      }
      md << '\n';
      csv << '\n';
    }
  }
  return md.str();
}

}  // namespace ibis::sweep
