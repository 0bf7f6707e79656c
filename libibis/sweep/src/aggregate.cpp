#include "ibis/sweep/aggregate.h"

#include <algorithm>
#include <filesystem>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <map>
#include <sstream>

#include "ibis/core/format.h"
#include "ibis/core/stats.h"
#include "ibis/io/csv.h"
#include "ibis/io/files.h"

namespace ibis::sweep {

double bimodalityCoefficient(const std::vector<double>& values) {
  const double n = static_cast<double>(values.size());
  if (values.size() < 4) return std::nan("");
  double mean = 0.0;
  for (const double v : values) mean += v / n;
  double m2 = 0.0, m3 = 0.0, m4 = 0.0;
  for (const double v : values) {
    const double d = v - mean;
    m2 += d * d / n;
    m3 += d * d * d / n;
    m4 += d * d * d * d / n;
  }
  if (m2 <= 0.0) return std::nan("");  // all equal: no shape
  // Sample skewness and excess kurtosis with the usual small-sample corrections (SAS, Sarle).
  const double g = std::sqrt(n * (n - 1.0)) / (n - 2.0) * m3 / std::pow(m2, 1.5);
  const double k = (n - 1.0) / ((n - 2.0) * (n - 3.0)) * ((n + 1.0) * (m4 / (m2 * m2) - 3.0) + 6.0);
  return (g * g + 1.0) / (k + 3.0 * (n - 1.0) * (n - 1.0) / ((n - 2.0) * (n - 3.0)));
}

namespace {

/// A summary.csv cell: 9 significant digits, empty for NaN.
std::string num(double v) { return std::isnan(v) ? "" : format::general(v, 9); }

/// Quantile (type 7) that keeps infinite values (a missed goal's T) instead of making NaN of them.
double quantileOf(std::vector<double> v, double q) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const double h = (static_cast<double>(v.size()) - 1.0) * q;
  const auto lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, v.size() - 1);
  if (v[lo] == v[hi] || h == static_cast<double>(lo)) return v[lo];
  if (std::isinf(v[hi])) return v[hi];
  return v[lo] + (h - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

const std::vector<std::string> kFactors = {"world", "failed_sensors", "n_failed", "fault", "onset_s"};
const std::vector<std::string> kMetrics = {"E_m2s", "S_mps", "s_m", "T_s", "vmax_mps", "vmean_mps", "min_clearance_m",
                                           "handovers", "detected", "false_alarms"};
constexpr std::size_t kT = 3;  ///< T_s in kMetrics

/// The episodes of one factor level (or one cell of a two-factor table).
struct Group {
  long episodes{0}, reached{0}, collisions{0};
  std::vector<std::vector<double>> values = std::vector<std::vector<double>>(kMetrics.size());  ///< inf kept, NaN dropped

  void add(const std::vector<std::string>& f, const std::vector<std::size_t>& metric_col, std::size_t reached_col,
           std::size_t collisions_col) {
    ++episodes;
    reached += f[reached_col] == "1";
    collisions += std::stol(f[collisions_col]) > 0;
    for (std::size_t k = 0; k < kMetrics.size(); ++k) {
      const std::string& v = f[metric_col[k]];
      if (!v.empty()) values[k].push_back(v == "inf" ? INFINITY : std::stod(v));
    }
  }
  [[nodiscard]] std::vector<double> finite(std::size_t k) const {
    std::vector<double> out;
    for (const double v : values[k])
      if (std::isfinite(v)) out.push_back(v);
    return out;
  }
  [[nodiscard]] bool bimodal(std::size_t k) const {
    const auto v = finite(k);
    return v.size() >= kMinBimodalN && bimodalityCoefficient(v) > kBimodalityThreshold;
  }
};

using Levels = std::vector<std::pair<std::string, Group>>;  // first-seen order

Group& levelOf(Levels& levels, const std::string& value) {
  auto it = std::find_if(levels.begin(), levels.end(), [&](const auto& l) { return l.first == value; });
  if (it != levels.end()) return it->second;
  levels.emplace_back(value, Group{});
  return levels.back().second;
}

std::string fixed(double v, int decimals) {
  if (std::isinf(v)) return "inf";
  std::ostringstream os;
  os << std::fixed << std::setprecision(decimals) << v;
  return os.str();
}

/// One factor's Markdown table and summary.csv rows.
void writeFactor(const std::string& factor, const Levels& levels, std::ostringstream& md, std::ostream& csv) {
  md << "\n### by " << factor << "\n\n| " << factor << " | episodes | reached | collided |";
  for (const auto& m : kMetrics) md << ' ' << m << " |";
  md << " T_s median [q1, q3] | bimodal |\n|---|---:|---:|---:|";
  for (std::size_t k = 0; k < kMetrics.size(); ++k) md << "---:|";
  md << "---:|---|\n";
  for (const auto& [value, g] : levels) {
    const double e = static_cast<double>(g.episodes);
    md << "| " << value << " | " << g.episodes << " | " << fixed(g.reached / e, 3) << " | " << fixed(g.collisions / e, 3)
       << " |";
    csv << factor << ",\"" << value << "\"," << g.episodes << ',' << num(g.reached / e) << ',' << num(g.collisions / e);
    std::string flagged;
    for (std::size_t k = 0; k < kMetrics.size(); ++k) {
      stats::MeanCi acc;
      for (const double v : g.finite(k)) acc.add(v);
      const double ci = acc.ci95();
      md << ' ' << (acc.n() == 0 ? "inf" : fixed(acc.mean(), 3));  // no finite value: every run missed the goal
      if (std::isfinite(ci)) md << " ± " << fixed(ci, 3);
      md << " |";
      const bool bi = g.bimodal(k);
      if (bi) flagged += (flagged.empty() ? "" : ", ") + kMetrics[k];
      csv << ',' << num(acc.mean()) << ',' << num(ci) << ',' << num(quantileOf(g.values[k], 0.5)) << ','
          << num(quantileOf(g.values[k], 0.25)) << ',' << num(quantileOf(g.values[k], 0.75)) << ',' << (bi ? 1 : 0);
    }
    md << ' ' << fixed(quantileOf(g.values[kT], 0.5), 1) << " [" << fixed(quantileOf(g.values[kT], 0.25), 1) << ", "
       << fixed(quantileOf(g.values[kT], 0.75), 1) << "] | " << flagged << " |\n";
    csv << '\n';
  }
}

/// The failure set × onset table (when both vary): success rate and median T per cell.
void writeTwoFactor(const Levels& sets, const Levels& onsets, const std::map<std::pair<std::string, std::string>, Group>& cells,
                    std::ostringstream& md, const std::string& csv_file) {
  md << "\n### failed_sensors × onset_s: reached share · median T_s [s] (‡: bimodal T_s)\n\n| failed_sensors |";
  for (const auto& o : onsets) md << ' ' << o.first << " |";
  md << "\n|---|";
  for (std::size_t i = 0; i < onsets.size(); ++i) md << "---:|";
  md << '\n';
  io::AtomicFile csv(csv_file);
  csv.stream() << "failed_sensors,onset_s,episodes,reached_fraction,collision_fraction,T_s_mean,T_s_ci95,T_s_median,"
                  "T_s_q1,T_s_q3,T_s_bimodal\n";
  for (const auto& s : sets) {
    md << "| " << s.first << " |";
    for (const auto& o : onsets) {
      const auto it = cells.find({s.first, o.first});
      if (it == cells.end()) {
        md << " – |";
        continue;
      }
      const Group& g = it->second;
      const double e = static_cast<double>(g.episodes);
      stats::MeanCi acc;
      for (const double v : g.finite(kT)) acc.add(v);
      const double med = quantileOf(g.values[kT], 0.5);
      md << ' ' << fixed(g.reached / e, 2) << " · " << fixed(med, 1) << (g.bimodal(kT) ? " ‡" : "") << " |";
      csv.stream() << '"' << s.first << "\"," << o.first << ',' << g.episodes << ',' << num(g.reached / e) << ','
                   << num(g.collisions / e) << ',' << num(acc.mean()) << ',' << num(acc.ci95()) << ',' << num(med) << ','
                   << num(quantileOf(g.values[kT], 0.25)) << ',' << num(quantileOf(g.values[kT], 0.75)) << ','
                   << (g.bimodal(kT) ? 1 : 0) << '\n';
    }
    md << '\n';
  }
  csv.commit();
}

}  // namespace

std::string aggregateResults(const std::string& results_csv, const std::string& summary_csv) {
  std::ifstream in(results_csv);
  std::string line;
  if (!std::getline(in, line)) return "";
  const auto cols = io::splitCsvRecord(line);
  auto col = [&cols](const std::string& name) {
    return static_cast<std::size_t>(std::find(cols.begin(), cols.end(), name) - cols.begin());
  };
  std::vector<std::size_t> metric_col;
  for (const auto& m : kMetrics) metric_col.push_back(col(m));
  std::map<std::string, Levels> table;
  std::map<std::pair<std::string, std::string>, Group> cells;  // (failed_sensors, onset_s)
  while (std::getline(in, line)) {
    const auto f = io::splitCsvRecord(line);
    if (f.size() != cols.size()) continue;
    for (const auto& factor : kFactors)
      levelOf(table[factor], f[col(factor)]).add(f, metric_col, col("reached"), col("collisions"));
    cells[{f[col("failed_sensors")], f[col("onset_s")]}].add(f, metric_col, col("reached"), col("collisions"));
  }
  std::ostringstream md;
  io::AtomicFile csv(summary_csv);
  csv.stream() << "factor,level,episodes,reached_fraction,collision_fraction";
  for (const auto& m : kMetrics)
    csv.stream() << ',' << m << "_mean," << m << "_ci95," << m << "_median," << m << "_q1," << m << "_q3," << m << "_bimodal";
  csv.stream() << '\n';
  for (const auto& factor : kFactors) {
    const auto& levels = table[factor];
    if (levels.size() < 2 && factor != "failed_sensors") continue;  // a constant factor says nothing
    writeFactor(factor, levels, md, csv.stream());
  }
  csv.commit();
  const std::string two = (std::filesystem::path(summary_csv).parent_path() / "summary_two_factor.csv").string();
  if (table["failed_sensors"].size() >= 2 && table["onset_s"].size() >= 2)
    writeTwoFactor(table["failed_sensors"], table["onset_s"], cells, md, two);
  return md.str();
}

}  // namespace ibis::sweep
