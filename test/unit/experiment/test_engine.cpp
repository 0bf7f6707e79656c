// The closed-loop engine and its registries: a controller is added by registering it, an observer
// sees every control step the result counts, a sub-behaviour variant is chosen by name in the
// controller file, and bad names are errors that name what is known.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "ibis/control/sub_behaviour.h"
#include "ibis/experiment/closed_loop.h"
#include "ibis/experiment/controllers.h"
#include "ibis/experiment/experiment_spec.h"
#include "ibis/experiment/observers.h"
#include "ibis/experiment/runner.h"
#include "ibis/io/yaml.h"
#include "ibis/sim/simulation.h"

namespace ibis::experiment {
namespace {

std::string sourcePath(const std::string& rel) { return std::string(IBIS_SOURCE_DIR) + "/" + rel; }

ExperimentSpec sim1() {
  ExperimentSpec s = loadExperiment(sourcePath("experiments/paper/sim1.yaml"));
  s.t_max_s = 5.0;  // short runs: the engine, not the algorithm, is under test
  return s;
}

/// A controller that never moves: registered once, selected by name like the built-in ones.
class StandStill final : public Driver {
 public:
  void start(const Vec2&, double) override {}
  const control::ControllerOutput* step() override {
    ++steps;
    return &out_;
  }
  int steps{0};

 private:
  control::ControllerOutput out_;
};

TEST(ControllerRegistry, ARegisteredControllerDrivesTheLoop) {
  auto& reg = ControllerRegistry::instance();
  if (!reg.has("test_stand_still"))
    reg.add("test_stand_still", "a test controller that never moves",
            [](const DriverContext&) { return std::make_unique<StandStill>(); });
  ExperimentSpec spec = sim1();
  spec.baseline.type = "test_stand_still";
  RunResult result;
  ClosedLoop loop(spec, spec.runs.at(0), result);
  loop.run();
  // 5 s at 20 Hz = 100 control steps; the robot never moved, so it never reached the goal.
  EXPECT_EQ(result.control_steps, 100);
  EXPECT_EQ(loop.end().why, LoopEnd::TimeUp);
  EXPECT_NEAR(loop.simulation().truth().X_WB.x_m, spec.start.x_m, 1e-12);
  EXPECT_EQ(dynamic_cast<StandStill&>(loop.driver()).steps, 100);
}

TEST(ControllerRegistry, UnknownControllerNamesTheKnownOnes) {
  ExperimentSpec spec = sim1();
  spec.baseline.type = "no_such_controller";
  RunResult result;
  try {
    ClosedLoop loop(spec, spec.runs.at(0), result);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("baseline.type"), std::string::npos) << m;
    EXPECT_NE(m.find("ibis"), std::string::npos) << m;
    EXPECT_NE(m.find("mrpt_reactive"), std::string::npos) << m;
  }
}

/// Counts what the observer hooks see.
class Counter final : public LoopObserver {
 public:
  void onControl(const LoopView& v, const control::ControllerOutput&, double t_s, double period_s) override {
    ++controls;
    EXPECT_NEAR(v.time_s(), t_s, 1e-9);
    period = period_s;
  }
  void onSample(const LoopView&, double) override { ++samples; }
  void onAdvance(const LoopView&) override { ++advances; }
  void onEnd(const LoopView&, const LoopEndInfo& end, RunResult&) override {
    ++ends;
    steps = end.steps;
  }
  long controls{0}, samples{0}, advances{0}, ends{0}, steps{0};
  double period{0.0};
};

TEST(ClosedLoop, ObserversSeeEveryStepOnce) {
  ExperimentSpec spec = sim1();
  RunResult result;
  ClosedLoop loop(spec, spec.runs.at(0), result);
  Counter c;
  loop.addObserver(c);
  loop.run();
  EXPECT_EQ(c.ends, 1);
  EXPECT_EQ(c.samples, 500);  // 5 s / 0.01 s
  EXPECT_EQ(c.advances, 500);
  EXPECT_EQ(c.steps, 500);
  EXPECT_EQ(c.controls, result.control_steps);
  EXPECT_EQ(c.controls, 100);
  EXPECT_DOUBLE_EQ(c.period, 0.05);
}

TEST(ClosedLoop, RunOneIsTheLoopWithTheStandardObservers) {
  const ExperimentSpec spec = sim1();
  const RunResult a = runOne(spec, spec.runs.at(0), RunOutputs{});
  RunResult b;
  {
    ClosedLoop loop(spec, spec.runs.at(0), b);
    IndexObserver idx(spec.dt_s, 0.0, spec.controller.goal_reach_tolerance_m, spec.t_max_s,
                      spec.robot.platform.footprint());
    ModeObserver modes;
    loop.addObserver(idx);
    loop.addObserver(modes);
    loop.run();
  }
  EXPECT_EQ(a.indices.E_m2s, b.indices.E_m2s);
  EXPECT_EQ(a.indices.vmax_mps, b.indices.vmax_mps);
  EXPECT_EQ(a.min_clearance_m, b.min_clearance_m);
  EXPECT_EQ(a.mode_time_s, b.mode_time_s);
  EXPECT_GT(a.indices.vmax_mps, 0.5);  // it did drive
}

/// A speed variant that never drives: with it the robot only turns in place.
class NoSpeed final : public control::SubBehaviour {
 public:
  void prepare(control::StepContext& ctx) override { ctx.speed_mps = 0.0; }
  WheelSpeeds wheels(const control::StepContext&, control::ControllerOutput&) override { return {}; }
};

TEST(SubBehaviourRegistry, AVariantIsChosenByNameInTheControllerFile) {
  using control::Slot;
  auto& reg = control::SubBehaviourRegistry::instance();
  if (!reg.has(Slot::Speed, "test_zero"))
    reg.add(Slot::Speed, "test_zero", "never drives",
            [](const control::SubBehaviourResources&) { return std::make_unique<NoSpeed>(); });
  ExperimentSpec spec = sim1();
  spec.controller = control::parseControllerParams(
      io::Node::loadString("sub_behaviours: {speed: test_zero}\n", "controller.yaml"));
  EXPECT_EQ(spec.controller.sub_behaviours[static_cast<std::size_t>(Slot::Speed)], "test_zero");
  EXPECT_EQ(spec.controller.sub_behaviours[static_cast<std::size_t>(Slot::Vfh)], "study");
  const RunResult r = runOne(spec, spec.runs.at(0), RunOutputs{});
  EXPECT_LT(r.indices.vmax_mps, 0.05);  // V = 0: nothing moves the robot forward
  EXPECT_FALSE(r.indices.reached);
}

TEST(SubBehaviourRegistry, UnknownVariantIsAnErrorAtItsLine) {
  try {
    (void)control::parseControllerParams(
        io::Node::loadString("control_rate_hz: 20\nsub_behaviours:\n  vfh: fancy\n", "c.yaml"));
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("c.yaml:3"), std::string::npos) << m;
    EXPECT_NE(m.find("sub_behaviours.vfh"), std::string::npos) << m;
    EXPECT_NE(m.find("study"), std::string::npos) << m;  // the registered ones are listed
  }
}

}  // namespace
}  // namespace ibis::experiment

namespace ibis::experiment {
namespace {

/// Path length of the true positions in a run's time series (x_m, y_m columns).
double truePathLength(const std::string& csv) {
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);
  double len = 0.0, px = 0.0, py = 0.0;
  bool first = true;
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::string t, x, y;
    std::getline(ss, t, ',');
    std::getline(ss, x, ',');
    std::getline(ss, y, ',');
    const double X = std::stod(x), Y = std::stod(y);
    if (!first) len += std::hypot(X - px, Y - py);
    px = X, py = Y, first = false;
  }
  return len;
}

TEST(IndexSource, TruthIndicesFollowTheRealRobotAndTheEstimateCarriesTheEncoderBias) {
  ExperimentSpec spec = loadExperiment(sourcePath("experiments/paper/sim1.yaml"));
  char dir_template[] = "/tmp/ibis_index_source_XXXXXX";
  ASSERT_NE(::mkdtemp(dir_template), nullptr);
  const std::string dir = dir_template;
  RunOutputs out;
  out.dir = dir + "/truth";
  spec.index_source = IndexSource::Truth;
  const RunResult truth = runOne(spec, spec.runs.at(0), out);
  spec.index_source = IndexSource::Estimate;
  const RunResult est = runOne(spec, spec.runs.at(0), RunOutputs{});
  ASSERT_TRUE(truth.indices.reached);
  ASSERT_TRUE(est.indices.reached);
  // s is the integral of the speed: from ground truth it is the distance really driven (the time
  // series samples the true pose every control step, 5 cm apart at most: within 0.5 %) ...
  const double driven = truePathLength(out.dir + "/timeseries.csv");
  EXPECT_NEAR(truth.indices.s_m / driven, 1.0, 0.005);
  // ... while the estimate's speed comes through the encoders, which over-read by their 1 % scale
  // error (experiments/robots/ibis.yaml: encoder_scale_error 0.01) until the EKF has learnt it.
  EXPECT_GT(est.indices.s_m, truth.indices.s_m);
  EXPECT_LT(est.indices.s_m / truth.indices.s_m, 1.02);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace ibis::experiment
