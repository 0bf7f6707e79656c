// Golden closed-loop runs of the shipped experiments (experiments/world_runs/*.yaml and the study's
// Simulation 1): the full loop simulator -> sensors -> IBIS controller (through the MRPT navigator
// adapter) -> platform, with the default controller. These are regression guards on qualitative
// results, not on tuned numbers:
//  - every shipped world: the goal is reached (e <= 0.5 m) with no collision and the body never
//    comes closer than 0.2 m to an obstacle; the same seed gives the same summary, byte for byte;
//  - U-trap: the goal lies behind the closed end of a pocket facing the start, so going to the
//    goal alone stalls; the WaterTank has to switch to a follow-obstacle behaviour to get out;
//  - Simulation 1 stays in the study's range (docs/study.md#5-the-studys-simulations-and-their-reproduction: T = 38.8 s, vmax = 1.34 m/s under the
//    1.4 m/s semiautonomy cap) and slows near obstacles ("the closer the obstacles, the more it slows").
#include <gtest/gtest.h>

#include "support/temp_dir.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "ibis/experiment/experiment_spec.h"
#include "ibis/experiment/runner.h"

namespace {

using namespace ibis;
using namespace ibis::experiment;

std::string sourcePath(const std::string& rel) { return std::string(IBIS_SOURCE_DIR) + "/" + rel; }

struct Golden {
  ExperimentSpec spec;
  RunResult result;
  std::string summary;
};

RunResult runFirst(const ExperimentSpec& spec, const std::string& dir = "") {
  RunOutputs out;
  out.dir = dir;
  return runOne(spec, spec.runs.at(0), out);
}

/// (t, speed) columns of a run's timeseries.csv.
std::vector<std::pair<double, double>> speedSeries(const std::string& csv_path) {
  std::ifstream f(csv_path);
  std::string line;
  std::getline(f, line);
  std::vector<std::string> head;
  {
    std::stringstream ss(line);
    std::string c;
    while (std::getline(ss, c, ',')) head.push_back(c);
  }
  const auto col = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(head.begin(), head.end(), name) - head.begin());
  };
  const std::size_t it = col("t_s"), iv = col("speed_mps");
  EXPECT_LT(it, head.size());
  EXPECT_LT(iv, head.size());
  std::vector<std::pair<double, double>> s;
  while (std::getline(f, line)) {
    std::vector<std::string> v;
    std::stringstream ss(line);
    std::string c;
    while (std::getline(ss, c, ',')) v.push_back(c);
    if (v.size() > std::max(it, iv)) s.emplace_back(std::stod(v[it]), std::stod(v[iv]));
  }
  return s;
}

class ShippedWorld : public ::testing::TestWithParam<std::string> {};

TEST_P(ShippedWorld, ReachesTheGoalWithoutContactDeterministically) {
  const ExperimentSpec spec = loadExperiment(sourcePath("experiments/world_runs/" + GetParam() + ".yaml"));
  ASSERT_FALSE(spec.runs.empty());
  const RunResult a = runFirst(spec);
  EXPECT_TRUE(a.indices.reached) << GetParam() << ": final goal distance " << a.final_goal_distance_m << " m";
  EXPECT_LE(a.final_goal_distance_m, 0.5 + 1e-9);
  EXPECT_EQ(a.collisions, 0);
  EXPECT_FALSE(a.emergency_stop);
  EXPECT_GT(a.min_clearance_m, 0.2);
  EXPECT_LT(a.indices.T_s, spec.t_max_s);
  // Determinism: everything random comes from the run's seed.
  const RunResult b = runFirst(spec);
  EXPECT_EQ(summaryJson(a), summaryJson(b));
}

INSTANTIATE_TEST_SUITE_P(Experiments, ShippedWorld,
                         ::testing::Values("paper", "cluttered", "u_trap", "ditch_overhang"),
                         [](const ::testing::TestParamInfo<std::string>& i) { return i.param; });

TEST(ClosedLoop, UTrapEscapesThroughAFollowObstacleBehaviour) {
  const ExperimentSpec spec = loadExperiment(sourcePath("experiments/world_runs/u_trap.yaml"));
  const RunResult r = runFirst(spec);
  EXPECT_TRUE(r.indices.reached);
  EXPECT_EQ(r.collisions, 0);
  EXPECT_GE(r.behaviour_switches, 1);
  double follow_s = 0.0;
  for (const auto& [name, t] : r.behaviour_time_s)
    if (name.rfind("follow_obstacle", 0) == 0) follow_s += t;
  EXPECT_GT(follow_s, 0.0);
  // The straight line ends at the back wall: the detour around an arm is several metres longer
  // than the 15.5 m to cover (16 m minus the 0.5 m goal radius).
  EXPECT_GT(r.indices.s_m, 15.5 + 4.0);
}

TEST(ClosedLoop, Simulation1StaysInTheStudysRange) {
  const ExperimentSpec spec = loadExperiment(sourcePath("experiments/paper/sim1.yaml"));
  const test::TempDir tmp;
  const std::string dir = tmp.str();
  const RunResult r = runFirst(spec, dir);
  ASSERT_TRUE(r.indices.reached);
  EXPECT_EQ(r.collisions, 0);
  const double cap = spec.controller.semiautonomy_speed_max_mps;
  // The study: T = 38.8 s; a reimplementation without its sub-behaviour laws within [25, 60] s.
  EXPECT_GE(r.indices.T_s, 25.0);
  EXPECT_LE(r.indices.T_s, 60.0);
  EXPECT_LT(r.indices.vmean_mps, cap);
  EXPECT_LE(r.indices.vmax_mps, 1.4 + 0.02);  // cap plus the platform's tracking overshoot
  // Path: at least the straight 25 m, at most a moderate detour (the study: 28.2 m).
  EXPECT_GE(r.indices.s_m, 25.0);
  EXPECT_LE(r.indices.s_m, 35.0);
  // Slows near obstacles: away from the start and the goal ramp, the speed drops well below its peak.
  const auto series = speedSeries(dir + "/timeseries.csv");
  ASSERT_FALSE(series.empty());
  double v_min_mid = 1e9;
  for (const auto& [t, v] : series)
    if (t >= 3.0 && t <= r.indices.T_s - 3.0) v_min_mid = std::min(v_min_mid, v);
  EXPECT_LT(v_min_mid, 0.8 * r.indices.vmax_mps);
  std::filesystem::remove_all(dir);
}

}  // namespace
