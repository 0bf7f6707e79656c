// A run that ends at a latched bumper emergency stop is not simulated past the stop: the robot
// stands still until Tmax, and the indices count that time as the study defines them.
#include <gtest/gtest.h>

#include <cmath>

#include "ibis/experiment/runner.h"
#include "ibis/sweep/sweep.h"

namespace ibis::experiment {
namespace {
using namespace ibis::sweep;

TEST(EmergencyStopRun, CountsTheStandstillUntilTmax) {
  // An episode of the multi-failure study in which FL and the scanner fail at 1 s and the robot ends
  // against an obstacle's bumper contact (found by running the study).
  const SweepSpec sweep = loadSweep(std::string(IBIS_SOURCE_DIR) + "/experiments/paper/multi_failures.yaml");
  const Episode* ep = nullptr;
  for (const Episode& e : sweep.episodes)
    if (e.failed_sensors == std::vector<std::string>{"FL", "scanner"} && e.onset_s == 1.0 && e.run.seed == 1) ep = &e;
  ASSERT_NE(ep, nullptr);
  const ExperimentSpec& spec = sweep.bases[ep->base];
  const RunResult r = runOne(spec, ep->run, RunOutputs{});
  ASSERT_TRUE(r.emergency_stop);
  ASSERT_TRUE(std::isfinite(r.stopped_at_s));
  EXPECT_LT(r.stopped_at_s, spec.t_max_s);
  EXPECT_FALSE(r.indices.reached);
  EXPECT_TRUE(std::isinf(r.indices.T_s));
  EXPECT_TRUE(std::isinf(r.indices.s_m));
  EXPECT_NEAR(r.duration_s, spec.t_max_s, 1e-6);
  double mode_total = 0.0;
  for (const auto& [mode, t] : r.mode_time_s) mode_total += t;
  EXPECT_NEAR(mode_total, spec.t_max_s, 0.06);
  // The standstill alone contributes e_final^2 (Tmax - t_stop) to E, and zero speed to v-mean.
  const double standstill_E = r.final_goal_distance_m * r.final_goal_distance_m * (spec.t_max_s - r.stopped_at_s);
  EXPECT_GT(r.indices.E_m2s, standstill_E);
  EXPECT_LT(r.indices.vmean_mps, 30.0 / spec.t_max_s) << "at most the ~30 m driven, averaged over Tmax";
}

}  // namespace
}  // namespace ibis::experiment
