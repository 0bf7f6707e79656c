// RunChecks on hand-built worlds, the robot driven by a teleoperation script straight ahead:
// a quarter of the footprint over a ditch is a fall, a corner out of the bounds ends the run,
// standing still ends it as stuck; without `checks:` none of them applies (the old behaviour).
#include <gtest/gtest.h>

#include <fstream>

#include "ibis/experiment/experiment_spec.h"
#include "ibis/experiment/runner.h"
#include "support/temp_dir.h"

namespace ibis::experiment {
namespace {

const std::string kSrc = IBIS_SOURCE_DIR;

/// Writes world + script + experiment into dir and loads the experiment.
ExperimentSpec make(const test::TempDir& dir, const std::string& obstacles, const std::string& bounds,
                    const std::string& goal, double speed_mps, const std::string& checks) {
  std::ofstream(dir.file("w.yaml")) << "name: w\nbounds: " << bounds
                                    << "\norigin: {latitude_deg: 52.2297, longitude_deg: 21.0122, height_m: 100}\n"
                                       "start: {x_m: 0, y_m: 0, yaw_deg: 0}\ngoal: "
                                    << goal << "\nobstacles: " << obstacles << "\n";
  std::ofstream(dir.file("drive.csv")) << "t_s,left_mps,right_mps\n0.00," << speed_mps << ',' << speed_mps << "\n100.00,"
                                       << speed_mps << ',' << speed_mps << "\n";
  std::ofstream(dir.file("e.yaml")) << "name: e\nworld: w.yaml\nrobot: " << kSrc << "/experiments/robots/ibis.yaml\n"
                                    << "controller: " << kSrc << "/experiments/controllers/ibis_calibrated.yaml\n"
                                    << "t_max_s: 30\nindices: {source: truth}\n"
                                    << "operator: {start_mode: teleoperation, model: script, teleop_file: drive.csv}\n"
                                    << checks << "runs: [{name: r, seed: 1}]\n";
  return loadExperiment(dir.file("e.yaml"));
}

const char* kDitch = "[{type: hole, name: ditch, x_m: 4, y_m: 0, length_m: 2, width_m: 6, depth_m: 1}]";
const char* kBounds = "{x_min_m: -5, x_max_m: 20, y_min_m: -5, y_max_m: 5}";

TEST(RunChecks, AQuarterOfTheBodyOverADitchIsAFall) {
  const test::TempDir dir("checks");
  const ExperimentSpec spec = make(dir, kDitch, kBounds, "{x_m: 15, y_m: 0}", 0.5, "checks: {fall_fraction: 0.25}\n");
  const RunResult r = runOne(spec, spec.runs[0], RunOutputs{});
  EXPECT_TRUE(r.fell);
  EXPECT_EQ(r.end, "fell");
  EXPECT_FALSE(r.indices.reached);
  EXPECT_EQ(r.collisions, 0) << "the centre never reached the pit";
  // The pit begins at x = 3; a quarter of the 1.3 m body is over it with the centre at 2.675 m.
  EXPECT_NEAR(15.0 - r.final_goal_distance_m, 2.675, 0.03);
  EXPECT_NE(summaryJson(r).find("\"fell\": true"), std::string::npos);
}

TEST(RunChecks, WithoutChecksTheDitchIsOnlyAContactAndNoKeysAreWritten) {
  const test::TempDir dir("checks");
  const ExperimentSpec spec = make(dir, kDitch, kBounds, "{x_m: 15, y_m: 0}", 0.5, "");
  const RunResult r = runOne(spec, spec.runs[0], RunOutputs{});
  EXPECT_FALSE(r.fell);
  EXPECT_GE(r.collisions, 1) << "the body's centre over the pit blocks it";
  EXPECT_NEAR(15.0 - r.final_goal_distance_m, 3.0, 0.03);
  EXPECT_EQ(summaryJson(r).find("\"fell\""), std::string::npos);
}

TEST(RunChecks, LeavingTheBoundsEndsTheRun) {
  const test::TempDir dir("checks");
  const ExperimentSpec spec =
      make(dir, "[]", "{x_min_m: -5, x_max_m: 4, y_min_m: -5, y_max_m: 5}", "{x_m: 0, y_m: 4}", 0.5, "checks: {}\n");
  const RunResult r = runOne(spec, spec.runs[0], RunOutputs{});
  EXPECT_TRUE(r.out_of_bounds);
  EXPECT_EQ(r.end, "out_of_bounds");
  // The front corners (0.65 m ahead of the centre) cross x = 4 when the centre is at 3.35 m.
  EXPECT_NEAR(r.duration_s, 3.35 / 0.5, 0.5);  // plus the wheels' acceleration from rest
  EXPECT_NE(summaryJson(r).find("\"out_of_bounds\": true"), std::string::npos);
}

TEST(RunChecks, StandingStillIsStuckAfterTheSetTime) {
  const test::TempDir dir("checks");
  const ExperimentSpec spec =
      make(dir, "[]", kBounds, "{x_m: 15, y_m: 0}", 0.0, "checks: {stuck_time_s: 3, stuck_progress_m: 0.25}\n");
  const RunResult r = runOne(spec, spec.runs[0], RunOutputs{});
  EXPECT_TRUE(r.stuck);
  EXPECT_EQ(r.end, "stuck");
  EXPECT_NEAR(r.duration_s, 3.0, 0.011);
}

TEST(RunChecks, BadValuesAreRefusedWithTheirKey) {
  const test::TempDir dir("checks");
  EXPECT_THROW((void)make(dir, "[]", kBounds, "{x_m: 15, y_m: 0}", 0.5, "checks: {fall_fraction: 0}\n"), ConfigError);
  EXPECT_THROW((void)make(dir, "[]", kBounds, "{x_m: 15, y_m: 0}", 0.5, "checks: {stuck_time_s: -1}\n"), ConfigError);
  EXPECT_THROW((void)make(dir, "[]", kBounds, "{x_m: 15, y_m: 0}", 0.5, "checks: {falls: 1}\n"), ConfigError);
}

}  // namespace
}  // namespace ibis::experiment
