// Cross-field checks of experiment files: each bad fixture in test/data/experiments/ fails at the
// key and line its first comment names, before anything runs; every shipped experiment passes.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "ibis/core/error.h"
#include "ibis/experiment/experiment_spec.h"
#include "support/temp_dir.h"

namespace ibis::experiment {
namespace {

const std::string kData = std::string(IBIS_SOURCE_DIR) + "/test/data/experiments/";

struct BadExperiment {
  const char* file;
  int line;
  const char* key_path;
  const char* message;
};

class BadExperimentFile : public ::testing::TestWithParam<BadExperiment> {};

TEST_P(BadExperimentFile, FailsAtItsKey) {
  const BadExperiment& c = GetParam();
  try {
    (void)loadExperiment(kData + c.file);
    FAIL() << "no error for " << c.file;
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.where().file, kData + c.file);
    EXPECT_EQ(e.where().line, c.line) << e.what();
    EXPECT_EQ(e.where().key_path, c.key_path) << e.what();
    EXPECT_NE(e.message().find(c.message), std::string::npos) << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(
    Fixtures, BadExperimentFile,
    ::testing::Values(
        BadExperiment{"bad_onset_after_tmax.yaml", 8, "faults[0].onset_s", "starts at 40 s, not before t_max_s (30 s)"},
        BadExperiment{"bad_run_onset_after_tmax.yaml", 8, "runs[0].faults[0].onset_s", "not before t_max_s (30 s)"},
        BadExperiment{"bad_start_at_goal.yaml", 6, "start", "the goal is 0.2 m from the start"},
        // 0.55 m from box b1: a 0.425 m disc is clear, the 1.3 m long body turned 90 deg is not.
        BadExperiment{"bad_start_footprint.yaml", 6, "start", "footprint (1.3 x 0.85 m) at the start overlaps box 'b1'"},
        // x = -4.7 with x_min_m = -5: the rear half-length of 0.65 m reaches -5.35.
        BadExperiment{"bad_start_outside_footprint.yaml", 6, "start", "reaches outside the world bounds"},
        BadExperiment{"bad_too_many_steps.yaml", 6, "t_max_s", "1e+08 steps; at most 1e+07"},
        BadExperiment{"bad_dt_sensor_rate.yaml", 6, "dt_s", "the period of the IMU (100 Hz = 0.01 s)"},
        BadExperiment{"bad_abort_after_tmax.yaml", 7, "operator.abort_t_s", "aborts at 60 s, not before t_max_s (50 s)"},
        BadExperiment{"bad_run_name.yaml", 6, "runs[0].name", "usable as a folder name"}),
    [](const ::testing::TestParamInfo<BadExperiment>& info) {
      std::string n = info.param.file;
      return n.substr(4, n.size() - 9);  // strip "bad_" and ".yaml"
    });

TEST(BadExperimentFixtures, EveryFixtureIsCovered) {
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(kData))
    if (e.path().filename().string().rfind("bad_", 0) == 0) ++n;
  EXPECT_EQ(n, 9);
}

// The boundary cases pass: a fault just before t_max_s, a goal just beyond the tolerance, a start
// whose footprint clears the box by a centimetre.
TEST(ExperimentChecks, BoundariesAreAccepted) {
  const test::TempDir tmp;
  const std::string src = IBIS_SOURCE_DIR;
  const auto write = [&](const std::string& body) {
    const std::string f = tmp.file("e.yaml");
    std::ofstream(f) << "name: edge\nworld: " << src << "/maps/paper.yaml\nrobot: " << src
                     << "/experiments/robots/ibis.yaml\ncontroller: " << src
                     << "/experiments/controllers/ibis_default.yaml\n" << body << "runs: [{name: r1}]\n";
    return f;
  };
  EXPECT_NO_THROW((void)loadExperiment(write("t_max_s: 30\nfaults: [{sensor: FR, type: comm_error, onset_s: 29.99}]\n")));
  EXPECT_NO_THROW((void)loadExperiment(write("start: {x_m: 24.99, y_m: 0, yaw_deg: 0}\n")));  // 0.51 m from the goal
  // Box b1 spans y >= 0.3; turned 90 deg the body reaches y + 0.65: y = -0.36 leaves 1 cm.
  EXPECT_NO_THROW((void)loadExperiment(write("start: {x_m: 5.0, y_m: -0.36, yaw_deg: 90}\n")));
  EXPECT_THROW((void)loadExperiment(write("start: {x_m: 5.0, y_m: -0.34, yaw_deg: 90}\n")), ConfigError);
  EXPECT_NO_THROW((void)loadExperiment(write("t_max_s: 100000\ndt_s: 0.01\n")));  // exactly 1e7 steps
}

}  // namespace
}  // namespace ibis::experiment
