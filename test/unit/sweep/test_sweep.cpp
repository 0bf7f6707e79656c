// Sweeps: expansion of the factors, byte-identical results whatever the number of workers,
// resumption without losing or repeating an episode, aggregate tables, and bad input.
#include <gtest/gtest.h>

#include "support/temp_dir.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "ibis/sweep/aggregate.h"
#include "ibis/sweep/run.h"

namespace ibis::sweep {
using namespace ibis::experiment;
namespace {

const std::string kData = std::string(IBIS_SOURCE_DIR) + "/test/data/sweeps/";

std::string slurp(const std::string& f) {
  std::ifstream in(f);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string tempDir(const std::string& name) {
  static const test::TempDir dir("ibis_sweep");  // one per test process, removed at its exit
  const auto d = dir.path() / name;
  std::filesystem::remove_all(d);
  return d.string();
}

TEST(Sweep, ExpandsFactorsInAFixedOrder) {
  const SweepSpec s = loadSweep(kData + "tiny.yaml");
  ASSERT_EQ(s.episodes.size(), 6u);  // 3 failure sets x 1 fault x 1 onset x 2 seeds
  EXPECT_TRUE(s.episodes[0].failed_sensors.empty());
  EXPECT_EQ(s.episodes[0].run.seed, 1u);
  EXPECT_EQ(s.episodes[1].run.seed, 2u);
  ASSERT_EQ(s.episodes[2].failed_sensors.size(), 1u);
  EXPECT_EQ(s.episodes[2].failed_sensors[0], "FR");
  ASSERT_EQ(s.episodes[2].run.faults.size(), 1u);
  EXPECT_EQ(s.episodes[2].run.faults[0].sensor, "FR");
  EXPECT_DOUBLE_EQ(s.episodes[2].run.faults[0].onset_s, 1.0);
  EXPECT_EQ(s.episodes[5].failed_sensors[0], "scanner");
  EXPECT_TRUE(s.episodes[0].run.faults.empty());
}

TEST(Sweep, ShippedStudiesExpandToTheirDocumentedSizes) {
  const std::string paper = std::string(IBIS_SOURCE_DIR) + "/experiments/paper/";
  EXPECT_EQ(loadSweep(paper + "multi_failures.yaml").episodes.size(), 256u * 10u * 4u);
  EXPECT_EQ(loadSweep(paper + "single_failures.yaml").episodes.size(), (1u + 11u) * 4u);
}

TEST(Sweep, ResultsAreByteIdenticalForOneAndTwoWorkers) {
  const SweepSpec s = loadSweep(kData + "tiny.yaml");
  const std::string d1 = tempDir("j1"), d2 = tempDir("j2");
  runSweep(s, SweepOptions{d1, 1, false, false});
  const SweepReport r2 = runSweep(s, SweepOptions{d2, 2, false, false});
  EXPECT_EQ(r2.episodes_run, 6u);
  const std::string a = slurp(d1 + "/results.csv"), b = slurp(d2 + "/results.csv");
  EXPECT_EQ(std::count(a.begin(), a.end(), '\n'), 7);  // header + 6 episodes
  EXPECT_EQ(a, b);
  EXPECT_EQ(slurp(d1 + "/summary.csv"), slurp(d2 + "/summary.csv"));
  // The nominal episode reaches the goal; the FR episode detects its failure.
  std::istringstream rows(a);
  std::string header, nominal, fr;
  std::getline(rows, header);
  std::getline(rows, nominal);
  std::getline(rows, nominal);
  std::getline(rows, fr);
  EXPECT_NE(nominal.find(",none,0,"), std::string::npos) << nominal;
  EXPECT_NE(fr.find(",FR,1,"), std::string::npos) << fr;
}

TEST(Sweep, ResumeCompletesAnInterruptedSweepWithoutRepeats) {
  const SweepSpec s = loadSweep(kData + "tiny.yaml");
  const std::string full = tempDir("full"), cut = tempDir("cut");
  runSweep(s, SweepOptions{full, 2, false, false});
  const std::string complete = slurp(full + "/results.csv");
  // Simulate an interruption: the header, two episodes and half of the third row.
  std::filesystem::create_directories(cut);
  std::size_t pos = 0;
  for (int i = 0; i < 3; ++i) pos = complete.find('\n', pos) + 1;
  std::ofstream(cut + "/results.csv") << complete.substr(0, pos) << complete.substr(pos, 10);
  std::filesystem::copy_file(full + "/sweep_id.txt", cut + "/sweep_id.txt");  // written before any episode runs
  const SweepReport r = runSweep(s, SweepOptions{cut, 2, true, false});
  EXPECT_EQ(r.episodes_skipped, 2u);
  EXPECT_EQ(r.episodes_run, 4u);
  EXPECT_EQ(slurp(cut + "/results.csv"), complete);
}

TEST(Sweep, AggregatesPerFactorLevel) {
  const SweepSpec s = loadSweep(kData + "tiny.yaml");
  const std::string d = tempDir("agg");
  runSweep(s, SweepOptions{d, 2, false, false});
  const std::string csv = slurp(d + "/summary.csv");
  EXPECT_NE(csv.find("failed_sensors,\"none\",2,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("failed_sensors,\"FR\",2,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("failed_sensors,\"scanner\",2,"), std::string::npos) << csv;
  const std::string md = slurp(d + "/summary.md");
  EXPECT_NE(md.find("### by failed_sensors"), std::string::npos);
}

struct BadSweep {
  const char* file;
  const char* expect;
};

class BadSweepFiles : public ::testing::TestWithParam<BadSweep> {};

TEST_P(BadSweepFiles, FailBeforeAnyEpisodeWithFileLineAndKey) {
  const BadSweep b = GetParam();
  try {
    (void)loadSweep(kData + b.file);
    FAIL() << "expected a ConfigError for " << b.file;
  } catch (const ConfigError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(std::string(b.file) + ":"), std::string::npos) << msg;
    EXPECT_NE(msg.find(b.expect), std::string::npos) << msg;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Sweep, BadSweepFiles,
    ::testing::Values(BadSweep{"bad_unknown_sensor.yaml", "unknown sensor 'XX'"},
                      BadSweep{"bad_empty_sets.yaml", "expand to nothing"},
                      BadSweep{"bad_negative_onset.yaml", "onset must be in [0, t_max_s]"},
                      BadSweep{"bad_reversed_seeds.yaml", "'to' must be >= 'from'"},
                      BadSweep{"bad_fault_type.yaml", "melt"}));

}  // namespace
}  // namespace ibis::sweep
