// Sweep summaries: medians and quartiles beside mean ± CI, the bimodality flag, and the failure
// set × onset table, on a results.csv written by hand (expected values computed by hand).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <fstream>
#include <sstream>

#include "ibis/io/csv.h"
#include "ibis/sweep/aggregate.h"
#include "ibis/sweep/run.h"
#include "support/temp_dir.h"

namespace ibis::sweep {
namespace {

std::string slurp(const std::string& f) {
  std::ifstream in(f);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// A row with the given factor levels and T (inf: missed); every other index a fixed value.
std::string row(int episode, const std::string& set, double onset, double T) {
  const bool reached = std::isfinite(T);
  std::ostringstream os;
  os << episode << ",paper," << set << ',' << (set == "none" ? 0 : 1) << ",\"comm_error\"," << onset << ",1,"
     << (reached ? 1 : 0) << ",100,0.1,20," << (reached ? std::to_string(T) : "inf") << ",1,0.5,0,0.4,50,0.2,0,0,0,1,1,1,0,0,0.1";
  return os.str();
}

std::map<std::string, std::vector<std::string>> summaryRows(const std::string& csv) {
  std::map<std::string, std::vector<std::string>> m;
  std::istringstream in(slurp(csv));
  std::string line;
  std::getline(in, line);
  const auto cols = io::splitCsvRecord(line);
  m["header"] = cols;
  while (std::getline(in, line)) {
    const auto f = io::splitCsvRecord(line);
    m[f[0] + "=" + f[1]] = f;
  }
  return m;
}

std::string cell(const std::map<std::string, std::vector<std::string>>& m, const std::string& key, const std::string& col) {
  const auto& h = m.at("header");
  return m.at(key).at(static_cast<std::size_t>(std::find(h.begin(), h.end(), col) - h.begin()));
}

TEST(SweepSummary, MediansQuartilesBimodalityAndTheTwoFactorTable) {
  const test::TempDir dir("ibis_summary");
  std::ostringstream csv;
  for (std::size_t i = 0; i < resultColumns().size(); ++i) csv << (i ? "," : "") << resultColumns()[i];
  csv << '\n';
  int e = 0;
  // FR at onset 1: a fast and a slow route, 6 episodes each at T = 40 and 60: bimodal.
  for (int k = 0; k < 6; ++k) csv << row(e++, "FR", 1, 40) << '\n' << row(e++, "FR", 1, 60) << '\n';
  // FR at onset 5: T = 41..52, one value each (uniform-ish spread, not bimodal).
  for (int k = 0; k < 12; ++k) csv << row(e++, "FR", 5, 41 + k) << '\n';
  // none at onset 1: 3 reached at 37, 38, 39, one missed.
  for (const double T : {37.0, 38.0, 39.0, static_cast<double>(INFINITY)}) csv << row(e++, "none", 1, T) << '\n';
  std::ofstream(dir.file("results.csv")) << csv.str();
  const std::string md = aggregateResults(dir.file("results.csv"), dir.file("summary.csv"));
  const auto m = summaryRows(dir.file("summary.csv"));

  // onset 1 has FR (40 x6, 60 x6) and none (37, 38, 39, inf): 16 values; sorted, the median is
  // between the 8th and 9th (40, 40) = 40; q1 at h = 3.75: 40; q3 at h = 11.25: 60.
  EXPECT_EQ(cell(m, "failed_sensors=FR", "episodes"), "24");
  EXPECT_EQ(cell(m, "onset_s=1", "T_s_median"), "40");
  EXPECT_EQ(cell(m, "onset_s=1", "T_s_q3"), "60");
  // none: 37, 38, 39, inf: median at h = 1.5 -> 38.5; q3 at h = 2.25 -> between 39 and inf: inf.
  EXPECT_EQ(cell(m, "failed_sensors=none", "T_s_median"), "38.5");
  EXPECT_EQ(cell(m, "failed_sensors=none", "T_s_q3"), "inf");
  EXPECT_EQ(cell(m, "failed_sensors=none", "T_s_mean"), "38");  // the finite ones
  EXPECT_EQ(cell(m, "failed_sensors=none", "reached_fraction"), "0.75");

  // The two-factor table: FR x onset 1 is bimodal, FR x onset 5 is not.
  const auto two = summaryRows(dir.file("summary_two_factor.csv"));
  EXPECT_EQ(cell(two, "FR=1", "T_s_bimodal"), "1");
  EXPECT_EQ(cell(two, "FR=5", "T_s_bimodal"), "0");
  EXPECT_EQ(cell(two, "FR=5", "T_s_median"), "46.5");  // 41..52
  EXPECT_EQ(cell(two, "FR=5", "T_s_q1"), "43.75");     // h = 2.75
  EXPECT_EQ(cell(two, "none=1", "reached_fraction"), "0.75");
  EXPECT_NE(md.find("### failed_sensors × onset_s"), std::string::npos) << md;
  EXPECT_NE(md.find("| FR | 1.00 · 50.0 ‡ | 1.00 · 46.5 |"), std::string::npos) << md;
}

TEST(SweepSummary, BimodalityCoefficientByHand) {
  // Two equal clusters (n = 10): g = 0; excess kurtosis k = (9/56) (11 (1 - 3) + 6) = -2.571;
  // BC = 1 / (-2.571 + 3 * 81 / 56) = 1 / 1.768 = 0.566 > 5/9.
  EXPECT_NEAR(bimodalityCoefficient({0, 0, 0, 0, 0, 1, 1, 1, 1, 1}), 1.0 / (-18.0 / 7.0 + 243.0 / 56.0), 1e-12);
  EXPECT_TRUE(std::isnan(bimodalityCoefficient({3, 3, 3, 3, 3})));
  EXPECT_TRUE(std::isnan(bimodalityCoefficient({1, 2, 3})));
}

}  // namespace
}  // namespace ibis::sweep
