// Common random numbers: an episode's random streams depend on (world, seed, stream name) only,
// so a factor that cannot act changes nothing, a sweep row is the base experiment run with its
// seed, and `ibis sweep --episode K` reproduces row K.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

#include "ibis/experiment/experiment_spec.h"
#include "ibis/faults/fault_spec.h"
#include "ibis/io/yaml.h"
#include "ibis/sweep/run.h"
#include "support/temp_dir.h"

namespace ibis::sweep {
namespace {

const std::string kData = std::string(IBIS_SOURCE_DIR) + "/test/data/sweeps/";

std::vector<std::string> lines(const std::string& file) {
  std::ifstream in(file);
  std::vector<std::string> v;
  for (std::string l; std::getline(in, l);) v.push_back(l);
  return v;
}

std::vector<faults::FaultSpec> faultsFrom(const std::string& yaml, const experiment::ExperimentSpec& base) {
  const io::Node n(YAML::Load(yaml), std::make_shared<const std::string>("test"), "faults");
  return faults::parseFaults(n, base.robot.sensors);
}

TEST(CommonRandomNumbers, AFaultThatCannotActChangesNothing) {
  // tiny.yaml's episode 2 is FR failing at 1 s, seed 1; the goal is reached near 45 s. A second
  // run adds FL failing at 90 s, placed first in the list (shifting FR's index), under another
  // run name: with streams keyed by (world, seed, sensor) the two rows must be identical.
  const SweepSpec s = loadSweep(kData + "tiny.yaml");
  const Episode& fr = s.episodes.at(2);
  ASSERT_EQ(failureSetName(fr.failed_sensors), "FR");
  const auto& base = s.bases.at(fr.base);
  experiment::RunSpec a = fr.run;
  a.name = "only_fr";
  experiment::RunSpec b = fr.run;
  b.name = "fr_and_late_fl";
  b.faults = faultsFrom("[{sensor: FL, type: comm_error, onset_s: 90}, {sensor: FR, type: comm_error, onset_s: 1}]", base);
  const auto ra = experiment::runOne(base, a, experiment::RunOutputs{});
  const auto rb = experiment::runOne(base, b, experiment::RunOutputs{});
  ASSERT_TRUE(ra.indices.reached);
  ASSERT_LT(ra.indices.T_s, 90.0);  // the late fault really comes after the goal
  EXPECT_EQ(episodeRow(s, fr, ra), episodeRow(s, fr, rb));
  EXPECT_EQ(ra.indices.E_m2s, rb.indices.E_m2s);  // bit for bit, not within a tolerance
  EXPECT_EQ(ra.min_clearance_m, rb.min_clearance_m);

  // A different seed does draw other numbers (the test above is not vacuous).
  experiment::RunSpec c = a;
  c.seed = 7;
  EXPECT_NE(experiment::runOne(base, c, experiment::RunOutputs{}).indices.E_m2s, ra.indices.E_m2s);
}

TEST(CommonRandomNumbers, SweepRowsAreTheBaseExperimentRunWithTheirSeed) {
  const test::TempDir dir("ibis_crn");
  const SweepSpec s = loadSweep(kData + "tiny.yaml");
  runSweep(s, SweepOptions{dir.file("sweep"), 2, false, false});
  const auto rows = lines(dir.file("sweep/results.csv"));
  ASSERT_EQ(rows.size(), s.episodes.size() + 1);
  // Episode 1 is the nominal run with seed 2: `ibis run sim1.yaml --seed 2` (run name "sim1").
  const experiment::ExperimentSpec sim1 =
      experiment::loadExperiment(std::string(IBIS_SOURCE_DIR) + "/experiments/paper/sim1.yaml");
  experiment::RunSpec run = sim1.runs.at(0);
  run.seed = 2;
  ASSERT_TRUE(s.episodes.at(1).failed_sensors.empty());
  EXPECT_EQ(rows.at(2), episodeRow(s, s.episodes.at(1), experiment::runOne(sim1, run, experiment::RunOutputs{})));

  // `ibis sweep --episode 4`: the same row, with its full time series.
  const std::string again = runEpisode(s, 4, dir.file("episode"), "test");
  EXPECT_EQ(again, rows.at(5));
  EXPECT_EQ(lines(dir.file("episode/results.csv")), (std::vector<std::string>{rows.at(0), rows.at(5)}));
  const std::string ts = dir.file("episode/" + s.episodes.at(4).run.name + "/timeseries.csv");
  EXPECT_GT(lines(ts).size(), 1000u);  // 0.01 s steps over a run of tens of seconds
  EXPECT_TRUE(std::filesystem::exists(dir.file("episode/" + s.episodes.at(4).run.name + "/summary.json")));
  EXPECT_THROW(runEpisode(s, s.episodes.size(), dir.file("bad"), "test"), ConfigError);
}

}  // namespace
}  // namespace ibis::sweep
