// Calibration of the controller gains (ibis calibrate, experiment/calibration.h):
//  - the parameter mapping: normalised <-> physical is the affine map of the documented bounds
//    (round trip, clamping), the heading gain carries the VFH gain K_psi / c3 with it, and
//    toYaml/parseControllerParams keeps the fitted values bit for bit;
//  - bad parameter names are ConfigErrors, an unreached goal gives finite, capped residuals;
//  - synthetic truth: the reference indices come from Simulation 1 run with the speed cap at a
//    known value theta* = 1.25 m/s; started from the default 1.4 m/s, the one-parameter fit must
//    land within 0.03 m/s of theta* and cut the cost by at least 20x;
//  - the committed experiments/controllers/ibis_calibrated.yaml loads, its fitted values lie in
//    the bounds, experiments/paper/paper_study.yaml uses it and paper.yaml the chosen reading.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include "ibis/core/error.h"
#include "ibis/calibration/calibration.h"
#include "ibis/experiment/experiment_spec.h"
#include "ibis/experiment/runner.h"
#include "ibis/io/yaml.h"

namespace {

using namespace ibis;
using namespace ibis::experiment;
using namespace ibis::calibration;

std::string sourcePath(const std::string& rel) { return std::string(IBIS_SOURCE_DIR) + "/" + rel; }

TEST(CalibrationParams, NormalisedPhysicalRoundTripWithinBounds) {
  for (const CalibParam& c : calibrationCatalogue()) {
    ASSERT_LT(c.lo, c.hi) << c.name;
    EXPECT_DOUBLE_EQ(c.toPhysical(0.0), c.lo) << c.name;
    EXPECT_DOUBLE_EQ(c.toPhysical(1.0), c.hi) << c.name;
    EXPECT_NEAR(c.toPhysical(0.25), c.lo + 0.25 * (c.hi - c.lo), 1e-12) << c.name;
    EXPECT_DOUBLE_EQ(c.toPhysical(-0.5), c.lo) << c.name;  // clamped
    EXPECT_DOUBLE_EQ(c.toPhysical(1.7), c.hi) << c.name;
    for (double u : {0.0, 0.1, 0.37, 0.5, 0.93, 1.0}) EXPECT_NEAR(c.toNormalised(c.toPhysical(u)), u, 1e-12) << c.name;
  }
  // The default controller lies inside every documented bound (start 0 is not clamped).
  const control::ControllerParams def;
  for (const CalibParam& c : calibrationCatalogue()) {
    EXPECT_GE(c.get(def), c.lo) << c.name;
    EXPECT_LE(c.get(def), c.hi) << c.name;
  }
}

TEST(CalibrationParams, ApplyWritesTheNamedFieldsAndToYamlKeepsThem) {
  const std::vector<std::string> names = {"semiautonomy_speed_max_mps", "speed.proximity_speed_min",
                                          "heading.gain_per_s", "vfh.wide_valley_deg", "water_tank.capacity_m"};
  const auto set = selectCalibrationParams(names);
  control::ControllerParams p;
  const std::vector<double> u = {0.5, 0.0, 0.5, 0.75, 1.0};
  applyNormalised(set, u, p);
  EXPECT_DOUBLE_EQ(p.semiautonomy_speed_max_mps, 1.3);  // 1.0 + 0.5 * 0.6
  EXPECT_DOUBLE_EQ(p.speed.proximity_speed_min, 0.1);
  EXPECT_DOUBLE_EQ(p.heading.gain_per_s, 1.2);           // 0.4 + 0.5 * 1.6
  EXPECT_NEAR(p.vfh.heading_gain_per_s, 1.2 / 0.6, 1e-12);  // K3 = K_psi / c3
  EXPECT_NEAR(p.vfh.wide_valley_rad, deg2rad(32.0), 1e-12);  // 8 + 0.75 * 32 deg
  EXPECT_DOUBLE_EQ(p.water_tank.capacity_m, 8.0);
  // Untouched fields keep their defaults.
  const control::ControllerParams def;
  EXPECT_EQ(p.speed.proximity_slowdown_m, def.speed.proximity_slowdown_m);
  EXPECT_EQ(p.vfh.safety_distance_m, def.vfh.safety_distance_m);

  const std::vector<double> back = normalisedFrom(set, p);
  ASSERT_EQ(back.size(), u.size());
  for (std::size_t i = 0; i < u.size(); ++i) EXPECT_NEAR(back[i], u[i], 1e-12) << names[i];

  // Odd values survive the YAML round trip.
  const std::vector<double> odd = {0.123456789, 0.987654321, 0.314159, 0.271828, 0.5772156649};
  applyNormalised(set, odd, p);
  const control::ControllerParams q = control::parseControllerParams(io::Node::loadString(control::toYaml(p), "mem"));
  for (const CalibParam& c : set) EXPECT_NEAR(c.get(q), c.get(p), 1e-12 * std::fabs(c.get(p))) << c.name;
  EXPECT_EQ(q.semiautonomy_speed_max_mps, p.semiautonomy_speed_max_mps);
  EXPECT_EQ(q.vfh.heading_gain_per_s, p.vfh.heading_gain_per_s);
}

TEST(CalibrationParams, UnknownOrRepeatedNamesAreConfigErrors) {
  EXPECT_THROW((void)selectCalibrationParams({"speed.no_such_gain"}), ConfigError);
  EXPECT_THROW((void)selectCalibrationParams({"heading.gain_per_s", "heading.gain_per_s"}), ConfigError);
  EXPECT_THROW((void)selectCalibrationParams({}), ConfigError);
  EXPECT_THROW((void)selectCalibrationParams({"weights.c3"}), ConfigError);  // fixed by the study
  EXPECT_EQ(selectCalibrationParams(defaultCalibrationParams()).size(), defaultCalibrationParams().size());
}

ExperimentSpec sim1Spec() { return loadExperiment(sourcePath("experiments/paper/sim1.yaml")); }

ReferenceIndices referenceFrom(const metrics::QualityIndices& q) {
  ReferenceIndices r;
  r.source = "synthetic";
  r.values = {{"E_m2s", q.E_m2s}, {"S_mps", q.S_mps}, {"s_m", q.s_m},
              {"T_s", q.T_s},     {"vmax_mps", q.vmax_mps}, {"vmean_mps", q.vmean_mps}};
  return r;
}

TEST(CalibrationObjective, UnreachedGoalGivesFiniteCappedResiduals) {
  ExperimentSpec spec = sim1Spec();
  spec.t_max_s = 8.0;  // 25 m cannot be driven in 8 s under a 1.6 m/s cap
  RunSpec run = spec.runs.at(0);
  CalibrationObjective obj(spec, run, selectCalibrationParams({"semiautonomy_speed_max_mps"}), {1},
                           calibrationReference(spec, run));
  const CalibEvaluation& ev = obj.evaluate({0.5});
  EXPECT_EQ(ev.reached, 0);
  for (double r : ev.residual) {
    EXPECT_TRUE(std::isfinite(r));
    EXPECT_LE(std::fabs(r), kResidualCap);
  }
  // T substitute: Tmax scaled up by the share of the distance left, so > Tmax; s substitute:
  // driven + remaining >= the start-goal distance (triangle inequality).
  EXPECT_GT(ev.index[3], spec.t_max_s);
  EXPECT_GE(ev.index[2], (spec.goal_m - spec.start.position()).norm() - 0.1);
}

TEST(Calibration, RecoversAKnownSpeedCapFromSyntheticIndices) {
  ExperimentSpec spec = sim1Spec();
  RunSpec run = spec.runs.at(0);
  run.seed = 1;
  constexpr double kThetaStar = 1.25;

  // Synthetic truth: the reference is Simulation 1 driven with the cap at theta*.
  ExperimentSpec truth = spec;
  truth.controller.semiautonomy_speed_max_mps = kThetaStar;
  const RunResult ref_run = runOne(truth, run, RunOutputs{});
  ASSERT_TRUE(ref_run.indices.reached);
  run.reference = referenceFrom(ref_run.indices);

  ASSERT_DOUBLE_EQ(spec.controller.semiautonomy_speed_max_mps, 1.4);  // start away from theta*
  CalibrationOptions o;
  o.params = {"semiautonomy_speed_max_mps"};
  o.seeds = {1};
  o.starts = 1;
  o.max_iterations = 8;
  const CalibrationResult r = calibrate(spec, run, o);

  ASSERT_EQ(r.fitted.size(), 1u);
  EXPECT_DOUBLE_EQ(r.initial[0], 1.4);
  EXPECT_NEAR(r.fitted[0], kThetaStar, 0.03);
  EXPECT_GT(r.before.cost, 1e-3);  // the start is visibly wrong ...
  EXPECT_LT(r.after.cost, r.before.cost / 20.0);  // ... and the fit is far better
  EXPECT_EQ(r.after.reached, 1);
  EXPECT_DOUBLE_EQ(r.controller.semiautonomy_speed_max_mps, r.fitted[0]);
  EXPECT_GT(r.simulations, 2);

  // The objective at theta* itself reproduces the reference exactly (deterministic runs).
  CalibrationObjective obj(spec, run, r.params, {1}, *run.reference);
  const CalibEvaluation& at_truth = obj.evaluate({r.params[0].toNormalised(kThetaStar)});
  EXPECT_NEAR(at_truth.cost, 0.0, 1e-20);

  // The written controller file parses back to the fitted controller, header and all.
  const std::string yaml = calibratedControllerYaml(r, "test header\nsecond line");
  EXPECT_EQ(yaml.rfind("# test header\n# second line\n", 0), 0u);
  const control::ControllerParams back = control::parseControllerParams(io::Node::loadString(yaml, "mem"));
  EXPECT_EQ(back.semiautonomy_speed_max_mps, r.fitted[0]);
  EXPECT_EQ(back.speed.proximity_slowdown_m, spec.controller.speed.proximity_slowdown_m);
}

TEST(Calibration, CommittedCalibratedControllerLoadsAndIsUsedByThePaperExperiment) {
  const std::string file = sourcePath("experiments/controllers/ibis_calibrated.yaml");
  const control::ControllerParams p = control::loadControllerParams(file);
  for (const CalibParam& c : selectCalibrationParams(defaultCalibrationParams())) {
    EXPECT_GE(c.get(p), c.lo) << c.name;
    EXPECT_LE(c.get(p), c.hi) << c.name;
  }
  // The study fixes the weights: the calibration must not have touched them.
  EXPECT_EQ(p.weights.c1, 1.0);
  EXPECT_EQ(p.weights.c2, 1.0);
  EXPECT_EQ(p.weights.c3, 0.6);
  EXPECT_EQ(p.weights.c4, 0.4);
  std::ifstream f(file);
  std::stringstream ss;
  ss << f.rdbuf();
  EXPECT_NE(ss.str().find("# Generated by: ibis calibrate"), std::string::npos);

  // The study reading (paper_study.yaml, the sweeps' base) uses it.
  const ExperimentSpec study = loadExperiment(sourcePath("experiments/paper/paper_study.yaml"));
  EXPECT_NE(study.controller_file.find("ibis_calibrated.yaml"), std::string::npos) << study.controller_file;
  EXPECT_EQ(study.controller.semiautonomy_speed_max_mps, p.semiautonomy_speed_max_mps);
  // paper.yaml uses the reading ibis reconstruct chose (docs/readings.md): the same Simulation 1 fit
  // (a failure-only reading leaves it where it was) with the speed variant failure_cap_rf.
  const ExperimentSpec paper = loadExperiment(sourcePath("experiments/paper/paper.yaml"));
  EXPECT_NE(paper.controller_file.find("ibis_reading.yaml"), std::string::npos) << paper.controller_file;
  EXPECT_EQ(paper.controller.sub_behaviours[1], "failure_cap_rf");
  EXPECT_EQ(paper.controller.semiautonomy_speed_max_mps, p.semiautonomy_speed_max_mps);
}

}  // namespace
