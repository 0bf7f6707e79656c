// Design-matrix sweeps: one episode per row of design.csv, the same rows as factor sweeps for
// the same faults and seeds, and every bad cell refused at design.csv:line before anything runs.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "ibis/io/csv.h"
#include "ibis/sweep/run.h"
#include "support/temp_dir.h"

namespace ibis::sweep {
namespace {

const std::string kData = std::string(IBIS_SOURCE_DIR) + "/test/data/sweeps/";

void write(const std::string& f, const std::string& text) { std::ofstream(f, std::ios::binary) << text; }

std::string sweepWithDesign(const test::TempDir& dir, const std::string& csv) {
  write(dir.file("design.csv"), csv);
  const std::string f = dir.file("design_sweep.yaml");
  write(f, "name: designed\nexperiment: " + std::string(IBIS_SOURCE_DIR) + "/experiments/paper/sim1.yaml\ndesign: design.csv\n");
  return f;
}

/// The columns from `reached` on: the outcome, without the factor labels.
std::vector<std::string> outcome(const std::string& row) {
  const std::vector<std::string> f = io::splitCsvRecord(row);
  return std::vector<std::string>(f.begin() + 7, f.end());
}

TEST(DesignSweep, RowsAreEpisodesWithPerSensorOnsets) {
  const test::TempDir dir("ibis_design");
  const SweepSpec s = loadSweep(sweepWithDesign(dir,
                                                "seed,FR.onset_s,FL.onset_s,FL.type\n"
                                                "1,none,,\n"
                                                "1,1.0,none,stuck\n"
                                                "1,1,90,comm_error\n"));
  ASSERT_EQ(s.episodes.size(), 3u);
  EXPECT_TRUE(s.episodes[0].failed_sensors.empty());
  EXPECT_EQ(s.episodes[2].failed_sensors, (std::vector<std::string>{"FR", "FL"}));
  EXPECT_EQ(s.episodes[2].onset_s, 1.0);  // the earliest onset
  ASSERT_EQ(s.episodes[2].run.faults.size(), 2u);
  EXPECT_EQ(s.episodes[2].run.faults[1].onset_s, 90.0);
  runSweep(s, SweepOptions{dir.file("out"), 2, false, false});
  std::ifstream in(dir.file("out/results.csv"));
  std::vector<std::string> rows;
  for (std::string l; std::getline(in, l);) rows.push_back(l);
  ASSERT_EQ(rows.size(), 4u);
  // The factor sweep's nominal and FR-at-1-s episodes of seed 1 (tiny.yaml 0 and 2) give the same outcome.
  const SweepSpec tiny = loadSweep(kData + "tiny.yaml");
  for (const auto& [design_row, tiny_episode] : {std::pair<int, int>{1, 0}, std::pair<int, int>{2, 2}}) {
    const Episode& e = tiny.episodes[static_cast<std::size_t>(tiny_episode)];
    const std::string expect = episodeRow(tiny, e, experiment::runOne(tiny.bases[0], e.run, experiment::RunOutputs{}));
    EXPECT_EQ(outcome(rows[static_cast<std::size_t>(design_row)]), outcome(expect)) << design_row;
  }
  EXPECT_EQ(outcome(rows[3]), outcome(rows[2]));  // FL failing after the goal changes nothing
  EXPECT_NE(outcome(rows[2]), outcome(rows[1]));
}

struct BadDesign {
  const char* csv;
  int line;
  const char* what;
};

class BadDesigns : public ::testing::TestWithParam<BadDesign> {};

TEST_P(BadDesigns, AreRefusedAtTheirLine) {
  const test::TempDir dir("ibis_bad_design");
  const std::string f = sweepWithDesign(dir, GetParam().csv);
  try {
    (void)loadSweep(f);
    ADD_FAILURE() << "accepted: " << GetParam().csv;
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.where().file, dir.file("design.csv")) << e.what();
    EXPECT_EQ(e.where().line, GetParam().line) << e.what();
    EXPECT_NE(std::string(e.what()).find(GetParam().what), std::string::npos) << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(
    Sweep, BadDesigns,
    ::testing::Values(BadDesign{"seed,FR.onset_s,XX.onset_s\n1,2,3\n", 1, "unknown column 'XX.onset_s'"},
                      BadDesign{"FR.onset_s\n2\n", 1, "no 'seed' column"},
                      BadDesign{"seed,FR.onset_s\n1,2\n2,abc\n", 3, "'abc'"},
                      BadDesign{"seed,FR.onset_s\n1,2\n2,0x1p3\n", 3, "0x1p3"},
                      BadDesign{"seed,FR.onset_s\n1,200\n", 2, "t_max_s"},
                      BadDesign{"seed,FR.onset_s\n-1,2\n", 2, ">= 0"},
                      BadDesign{"seed,FR.onset_s\n1,2,3\n", 2, "3 fields"},
                      BadDesign{"seed,FR.onset_s,FR.type\n1,2,comm_error\n1,2,no_fix\n", 3, "no_fix"},
                      BadDesign{"seed,FR.onset_s,FR.wobble\n1,2,3\n", 2, "wobble"},
                      BadDesign{"seed,FR.type\n1,off\n", 1, "no FR.onset_s"},
                      BadDesign{"seed,seed\n1,1\n", 1, "given twice"}));

}  // namespace
}  // namespace ibis::sweep
