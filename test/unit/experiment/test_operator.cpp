// The operator end to end: a run in teleoperation follows the time-stamped command file, and an
// operator abort at a scripted time stops a semiautonomous run.
#include <gtest/gtest.h>

#include <cmath>

#include "ibis/experiment/experiment_spec.h"
#include "ibis/experiment/runner.h"

namespace ibis::experiment {
namespace {

const std::string kData = std::string(IBIS_SOURCE_DIR) + "/test/data/experiments/";

TEST(Operator, TeleoperationFollowsTheCommandFile) {
  const ExperimentSpec spec = loadExperiment(kData + "teleop_drive.yaml");
  const RunResult r = runOne(spec, spec.runs[0], RunOutputs{});
  // The scripted drive (experiments/paper/teleop_drive.csv) weaves through the paper world and
  // stops 0.31 m short of the goal at (25.2, -0.1): the goal circle of 0.5 m is reached.
  EXPECT_TRUE(r.indices.reached);
  EXPECT_EQ(r.collisions, 0);
  EXPECT_GT(r.mode_time_s.at("teleoperation"), 0.9 * r.duration_s);
  EXPECT_EQ(r.mode_time_s.count("semiautonomy"), 0u) << "the controller never drives in this run";
  EXPECT_GT(r.indices.s_m, 25.0);
}

TEST(Operator, AbortStopsTheRunAtTheScriptedTime) {
  const ExperimentSpec spec = loadExperiment(kData + "operator_abort.yaml");
  ASSERT_TRUE(spec.controller.operator_abort_t_s.has_value());
  const RunResult r = runOne(spec, spec.runs[0], RunOutputs{});
  EXPECT_TRUE(r.aborted);
  EXPECT_FALSE(r.indices.reached);
  // Aborted from 10 s to Tmax (100 s): the robot brakes from at most 1.4 m/s (1.5 m/s² per
  // wheel), so it stands still well within a second and travels under 10 s x 1.4 m/s + 1 m.
  EXPECT_NEAR(r.mode_time_s.at("aborted"), 90.0, 0.2);
  EXPECT_LT(r.final_goal_distance_m, 25.5);
  EXPECT_GT(r.final_goal_distance_m, 25.5 - (10.0 * 1.4 + 1.0));
}

}  // namespace
}  // namespace ibis::experiment
