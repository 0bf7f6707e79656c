// The robust controller options in closed loop (the simulated robot, sensors and platform) on
// hand-built worlds: what the study's controller does there, and what the option changes.
#include <gtest/gtest.h>

#include <fstream>

#include "ibis/experiment/experiment_spec.h"
#include "ibis/experiment/runner.h"
#include "support/temp_dir.h"

namespace ibis::experiment {
namespace {

const std::string kSrc = IBIS_SOURCE_DIR;

/// World (start at the origin facing +x) + experiment with the given controller file.
ExperimentSpec make(const test::TempDir& dir, const std::string& obstacles, const std::string& goal, double t_max_s,
                    const std::string& controller_file,
                    const std::string& bounds = "{x_min_m: -15, x_max_m: 25, y_min_m: -15, y_max_m: 15}") {
  std::ofstream(dir.file("w.yaml")) << "name: w\nbounds: " << bounds << "\n"
                                       "origin: {latitude_deg: 52.2297, longitude_deg: 21.0122, height_m: 100}\n"
                                       "start: {x_m: 0, y_m: 0, yaw_deg: 0}\ngoal: "
                                    << goal << "\nobstacles: " << obstacles << "\n";
  std::ofstream(dir.file("e.yaml")) << "name: e\nworld: w.yaml\nrobot: " << kSrc << "/experiments/robots/ibis.yaml\n"
                                    << "controller: " << kSrc << "/experiments/controllers/" << controller_file << "\n"
                                    << "t_max_s: " << t_max_s << "\ndt_s: 0.01\nindices: {source: truth}\n"
                                    << "runs: [{name: r, seed: 1}]\n";
  return loadExperiment(dir.file("e.yaml"));
}

// A box beside the rear half of the right side (5 mm gap), the goal behind on the left: the
// robust file's heading-aware speed turns on the spot, which swings the rear half of the right
// side into the box's corner. The contact is on the side, between the bumper strips of the front
// and rear faces: without robust.contact_stop the robot pushes on, blocked, until Tmax; with it
// the stalled drive is a bumper event and the robot stops within a second.
TEST(RobustRuns, SideContactIsABumperEventWithContactStop) {
  const test::TempDir dir("robust");
  const char* box = "[{type: box, name: b, x_m: -0.25, y_m: -0.62, length_m: 0.5, width_m: 0.36, yaw_deg: 0, height_m: 1}]";
  ExperimentSpec spec = make(dir, box, "{x_m: -8, y_m: 6}", 8.0, "robust.yaml");
  spec.controller.robust.contact_stop = false;
  const RunResult pushing = runOne(spec, spec.runs[0], RunOutputs{});
  EXPECT_GE(pushing.collisions, 1) << "the turn sweeps the side into the box";
  EXPECT_FALSE(pushing.emergency_stop) << "no bumper feels a side contact";
  spec.controller.robust.contact_stop = true;
  const RunResult stopped = runOne(spec, spec.runs[0], RunOutputs{});
  EXPECT_GE(stopped.collisions, 1);
  ASSERT_TRUE(stopped.emergency_stop) << "the stalled drive stops the pushing";
  EXPECT_LT(stopped.stopped_at_s, 1.5);
}

// A straight dead-end corridor 2.8 m wide, the goal 1.2 m before its end wall. The study's laws
// see the end wall behind the goal: the VFH puts it into the goal direction, the speed law slows
// for it, the Braitenberg map brakes on the side walls with a fixed turn speed; with the
// heading-aware variants the robot crawls to a standstill short of the goal. The goal-aware
// variants ignore what lies beyond the goal and arrive, without touching a wall.
TEST(RobustRuns, GoalAwareVariantsReachAGoalBeforeADeadEnd) {
  const test::TempDir dir("robust");
  const char* corridor =
      "[{type: box, name: l, x_m: 2.3, y_m: 1.55, length_m: 7.6, width_m: 0.3, height_m: 1.2},"
      " {type: box, name: r, x_m: 2.3, y_m: -1.55, length_m: 7.6, width_m: 0.3, height_m: 1.2},"
      " {type: box, name: back, x_m: -1.35, y_m: 0, length_m: 0.3, width_m: 3.4, height_m: 1.2},"
      " {type: box, name: end, x_m: 5.94, y_m: 0, length_m: 0.3, width_m: 3.4, height_m: 1.2}]";
  ExperimentSpec spec = make(dir, corridor, "{x_m: 4.59, y_m: 0}", 40.0, "robust.yaml");
  spec.controller.sub_behaviours = {"study", "heading_aware", "heading_aware", "heading_aware"};
  const RunResult heading_aware = runOne(spec, spec.runs[0], RunOutputs{});
  EXPECT_FALSE(heading_aware.indices.reached);
  EXPECT_GT(heading_aware.final_goal_distance_m, 1.0) << "stalled well short of the goal";
  spec.controller.sub_behaviours = {"study", "goal_aware", "goal_aware", "goal_aware"};
  const RunResult goal_aware = runOne(spec, spec.runs[0], RunOutputs{});
  EXPECT_TRUE(goal_aware.indices.reached);
  EXPECT_EQ(goal_aware.collisions, 0);
  EXPECT_FALSE(goal_aware.emergency_stop);
}

// A sparse field (a generated field world, difficulty 0: eight obstacles, the optimum 0.6 %
// longer than the straight line), in its bounds: the robust file (route guidance and footprint
// guard on) crosses it to the goal without a collision or an emergency stop.
TEST(RobustRuns, TheRobustFileCrossesAFieldOnItsRoute) {
  const test::TempDir dir("robust");
  const char* field =
      "[{type: box, name: box1, x_m: 11.61, y_m: -3.11, length_m: 0.33, width_m: 0.93, yaw_deg: 167.8, height_m: 1.00},"
      " {type: box, name: box3, x_m: 5.09, y_m: 3.21, length_m: 0.96, width_m: 0.30, yaw_deg: 76.8, height_m: 1.00},"
      " {type: cylinder, name: cylinder2, x_m: 11.51, y_m: 5.41, radius_m: 0.23, height_m: 1.00},"
      " {type: cylinder, name: cylinder4, x_m: 2.70, y_m: 4.52, radius_m: 0.54, height_m: 1.00},"
      " {type: cylinder, name: cylinder5, x_m: 3.85, y_m: 0.72, radius_m: 0.26, height_m: 1.00},"
      " {type: cylinder, name: cylinder6, x_m: 12.59, y_m: -3.35, radius_m: 0.25, height_m: 1.00},"
      " {type: cylinder, name: cylinder7, x_m: 7.72, y_m: -3.81, radius_m: 0.48, height_m: 1.00},"
      " {type: cylinder, name: cylinder8, x_m: 11.66, y_m: 0.63, radius_m: 0.51, height_m: 1.00}]";
  ExperimentSpec spec = make(dir, field, "{x_m: 15, y_m: 0}", 70.0, "robust.yaml",
                             "{x_min_m: -3, x_max_m: 18, y_min_m: -7, y_max_m: 7}");
  ASSERT_TRUE(spec.controller.robust.route_guidance) << "the robust file routes";
  const RunResult routed = runOne(spec, spec.runs[0], RunOutputs{});
  EXPECT_LT(routed.final_goal_distance_m, 0.6) << "at the goal (the controller stops on its estimate)";
  EXPECT_EQ(routed.collisions, 0);
  EXPECT_FALSE(routed.emergency_stop);
}

// The robust file is refitted to Simulation 1 (experiments/controllers/robust.yaml from
// robust_base.yaml): the mean of the calibration's three seeds stays within 5 % of the study's
// Table 1 on every index (the target; the fit reports at most 4.2 %, the path length),
// without a collision.
TEST(RobustRuns, TheRefittedRobustFileStillReproducesTable1) {
  const ExperimentSpec spec = loadExperiment(kSrc + "/experiments/suite/sim1_robust.yaml");
  metrics::QualityIndices mean;
  constexpr int kSeeds = 3;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    RunSpec run = spec.runs[0];
    run.seed = static_cast<std::uint64_t>(seed);
    const RunResult r = runOne(spec, run, RunOutputs{});
    ASSERT_TRUE(r.indices.reached) << "seed " << seed;
    EXPECT_EQ(r.collisions, 0) << "seed " << seed;
    mean.E_m2s += r.indices.E_m2s / kSeeds;
    mean.S_mps += r.indices.S_mps / kSeeds;
    mean.s_m += r.indices.s_m / kSeeds;
    mean.T_s += r.indices.T_s / kSeeds;
    mean.vmax_mps += r.indices.vmax_mps / kSeeds;
    mean.vmean_mps += r.indices.vmean_mps / kSeeds;
  }
  // Table 1 of the study (Simulation 1, every sensor healthy).
  EXPECT_NEAR(mean.E_m2s / 8533.0, 1.0, 0.05);
  EXPECT_NEAR(mean.S_mps / 0.284, 1.0, 0.05);
  EXPECT_NEAR(mean.s_m / 28.2, 1.0, 0.05);
  EXPECT_NEAR(mean.T_s / 38.8, 1.0, 0.05);
  EXPECT_NEAR(mean.vmax_mps / 1.34, 1.0, 0.05);
  EXPECT_NEAR(mean.vmean_mps / 0.726, 1.0, 0.05);
}

}  // namespace
}  // namespace ibis::experiment
