// The study's three reported simulations and the GPS handover, closed loop: the failure is
// injected between the sensors and the controller, detected by the controller, and the weights
// and modes respond as the study prescribes.
#include <gtest/gtest.h>

#include <cmath>

#include "ibis/experiment/experiment_spec.h"
#include "ibis/experiment/runner.h"
#include "ibis/io/yaml.h"

namespace ibis::experiment {
namespace {

const std::string kPaper = std::string(IBIS_SOURCE_DIR) + "/experiments/paper/paper.yaml";

const RunSpec& runNamed(const ExperimentSpec& s, const std::string& name) {
  for (const auto& r : s.runs)
    if (r.name == name) return r;
  throw std::logic_error("no run " + name);
}

TEST(PaperSimulations, Simulation1IsNominal) {
  const ExperimentSpec spec = loadExperiment(kPaper);
  const RunResult r = runOne(spec, runNamed(spec, "sim1"), RunOutputs{});
  EXPECT_TRUE(r.indices.reached);
  EXPECT_EQ(r.collisions, 0);
  EXPECT_EQ(r.detection.faults_injected, 0);
  EXPECT_EQ(r.detection.false_alarms, 0) << "no sensor may be flagged in the nominal run";
  EXPECT_LT(r.loc_rmse_m, 0.3) << "the controller drives on the GPS/INS estimate";
}

TEST(PaperSimulations, Simulation2DetectsTheFrontRightRangefinderAtOnce) {
  const ExperimentSpec spec = loadExperiment(kPaper);
  const RunSpec& run = runNamed(spec, "sim2");
  ASSERT_EQ(run.faults.size(), 1u);
  EXPECT_EQ(run.faults[0].sensor, "FR");
  const RunResult r = runOne(spec, run, RunOutputs{});
  EXPECT_EQ(r.detection.faults_injected, 1);
  EXPECT_EQ(r.detection.detected, 1);
  EXPECT_EQ(r.detection.missed, 0);
  EXPECT_EQ(r.detection.false_alarms, 0);
  EXPECT_NEAR(r.detection.latency_mean_s, 0.0, 0.051) << "the 0.01 m sentinel is caught at the next control step";
  EXPECT_TRUE(r.indices.reached) << "one failed rangefinder must not stop the robot";
  EXPECT_EQ(r.collisions, 0);
  // vmax is taken over [t0, T] with t0 = the failure time (1 s): it cannot exceed the cap.
  EXPECT_LE(r.indices.vmax_mps, spec.controller.semiautonomy_speed_max_mps + 0.05);
}

TEST(PaperSimulations, Simulation3DetectsTheScannerAndDrivesOnRangefinders) {
  const ExperimentSpec spec = loadExperiment(kPaper);
  const RunResult r = runOne(spec, runNamed(spec, "sim3"), RunOutputs{});
  EXPECT_EQ(r.detection.detected, 1);
  EXPECT_NEAR(r.detection.latency_mean_s, 0.0, 0.051);
  EXPECT_EQ(r.collisions, 0) << "with c3 = 0 the rangefinders and bumpers must still keep the body clear";
  EXPECT_FALSE(r.emergency_stop) << "no bumper contact either";
  EXPECT_TRUE(r.indices.reached) << "the study's robot reaches the goal on its rangefinders alone";
  // c3 + c4 = 0.4 after the failure: the robot is slower than the nominal cap.
  EXPECT_LT(r.indices.vmax_mps, 0.8 * spec.controller.semiautonomy_speed_max_mps);
}

/// sim1 with one GPS fault at 5 s.
RunResult runWithGpsFault(const std::string& fault_yaml) {
  ExperimentSpec spec = loadExperiment(kPaper);
  RunSpec run = runNamed(spec, "sim1");
  const io::Node n = io::Node::loadString(fault_yaml, "test_gps_fault.yaml");
  run.faults = faults::parseFaults(n, spec.robot.sensors);
  return runOne(spec, run, RunOutputs{});
}

TEST(GpsHandover, AnElevenMetreJumpHandsOverWithinOneControlPeriod) {
  const RunResult r = runWithGpsFault("[{sensor: gps, type: jump, east_m: 11, north_m: 0, onset_s: 5.0}]");
  EXPECT_EQ(r.handovers, 1);
  EXPECT_EQ(r.handover_reason, "position_jump") << r.handover_reason;
  // The next fix after the onset (GPS at 5 Hz) is seen at the next control step (20 Hz).
  EXPECT_GE(r.handover_latency_s, 0.0);
  EXPECT_LE(r.handover_latency_s, 0.2 + 0.05 + 1e-9);
  EXPECT_FALSE(r.indices.reached) << "the default operator stops and waits";
  EXPECT_EQ(r.collisions, 0);
}

TEST(GpsHandover, ANineMetreJumpDoesNotHandOver) {
  const RunResult r = runWithGpsFault("[{sensor: gps, type: jump, east_m: 9, north_m: 0, onset_s: 5.0}]");
  EXPECT_EQ(r.handovers, 0);
  EXPECT_TRUE(std::isnan(r.handover_t_s));
}

TEST(GpsHandover, LosingTheFixHandsOver) {
  const RunResult r = runWithGpsFault("[{sensor: gps, type: no_fix, onset_s: 5.0}]");
  EXPECT_EQ(r.handovers, 1);
  EXPECT_LE(r.handover_latency_s, 0.2 + 0.05 + 1e-9);
  EXPECT_GT(r.teleop_time_s, 0.0);
}

}  // namespace
}  // namespace ibis::experiment
