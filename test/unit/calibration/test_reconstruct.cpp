// ibis reconstruct (calibration/reconstruct.h): the ordering count against hand-counted cases and
// the readings file's validation (file:line: key.path).
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "ibis/calibration/reconstruct.h"
#include "ibis/core/error.h"
#include "ibis/experiment/experiment_spec.h"
#include "support/temp_dir.h"

namespace {

using namespace ibis;
using namespace ibis::calibration;

std::string sourcePath(const std::string& rel) { return std::string(IBIS_SOURCE_DIR) + "/" + rel; }

TEST(ReconstructOrderings, HandCountedCases) {
  // The study's Tables 1-3 against themselves: all 18 match.
  const std::vector<std::array<double, 6>> ref = {{8533, 0.284, 28.2, 38.8, 1.34, 0.726},
                                                  {11016, 0.116, 27.7, 50.0, 0.68, 0.555},
                                                  {10564, 0.177, 28.9, 47.2, 0.85, 0.613}};
  int pairs = 0;
  EXPECT_EQ(countOrderings(ref, ref, &pairs), 18);
  EXPECT_EQ(pairs, 18);
  // ibis today (README, seed 1):
  const std::vector<std::array<double, 6>> ours = {{8590, 0.288, 26.5, 37.5, 1.32, 0.707},
                                                   {10397, 0.329, 26.9, 44.8, 1.27, 0.600},
                                                   {14510, 0.226, 27.9, 64.5, 0.85, 0.432}};
  // Per index, pairs (1,2), (1,3), (2,3):
  //  E: < < <  vs study < < >  -> 2;  S: < > >  vs > > <  -> 1;  s: < < <  vs > < <  -> 2;
  //  T: < < <  vs < < >  -> 2;  vmax: > > >  vs > > <  -> 2;  vmean: > > >  vs > > <  -> 2.  Total 11.
  EXPECT_EQ(countOrderings(ours, ref), 11);
  // Ties count as an order of their own: equal ours against different references never match.
  const std::vector<std::array<double, 6>> flat(3, {1, 1, 1, 1, 1, 1});
  EXPECT_EQ(countOrderings(flat, ref), 0);
}

class ReadingsFile : public ::testing::Test {
 protected:
  test::TempDir dir{"reconstruct"};
  experiment::ExperimentSpec spec = experiment::loadExperiment(sourcePath("experiments/paper/paper.yaml"));
  std::string write(const std::string& text) {
    const std::string p = dir.str() + "/r.yaml";
    std::ofstream(p) << text;
    return p;
  }
  std::string error(const std::string& text) {
    try {
      (void)loadReadings(write(text), spec);
    } catch (const ConfigError& e) {
      return e.what();
    }
    return "no error";
  }
};

TEST_F(ReadingsFile, LoadsOverridesOnTheBase) {
  const ReadingsSpec rs = loadReadings(write("calibrate_on: sim1\nbudget: {seeds: 2, starts: 1}\nreadings:\n"
                                            "  - name: a\n    rests_on: \"x\"\n"
                                            "  - name: b\n    rests_on: \"y\"\n    controller: {alpha: {law: linear}, "
                                            "sub_behaviours: {speed: failure_cap}}\n    params: [semiautonomy_speed_max_mps]\n"),
                                       spec);
  ASSERT_EQ(rs.readings.size(), 2u);
  EXPECT_EQ(rs.seeds, 2);
  EXPECT_EQ(rs.starts, 1);
  EXPECT_EQ(rs.max_iterations, 16);
  EXPECT_EQ(rs.readings[0].controller.alpha.kind, spec.controller.alpha.kind);
  EXPECT_DOUBLE_EQ(rs.readings[1].controller.semiautonomy_speed_max_mps, spec.controller.semiautonomy_speed_max_mps);
  EXPECT_EQ(rs.readings[1].controller.alpha.kind, control::AlphaLaw::Kind::Linear);
  EXPECT_EQ(rs.readings[1].controller.sub_behaviours[1], "failure_cap");
  EXPECT_EQ(rs.readings[1].params.size(), 1u);
}

TEST_F(ReadingsFile, ErrorsNameTheLineAndKey) {
  const std::string head = "readings:\n  - name: a\n    rests_on: \"x\"\n";
  std::string m = error(head + "  - name: a\n    rests_on: \"y\"\n");
  EXPECT_NE(m.find("r.yaml:4"), std::string::npos) << m;
  EXPECT_NE(m.find("named twice"), std::string::npos) << m;
  m = error(head + "  - name: b\n    rests_on: \"y\"\n    controller: {sub_behaviours: {speed: nope}}\n");
  EXPECT_NE(m.find("r.yaml:6"), std::string::npos) << m;
  EXPECT_NE(m.find("sub_behaviours.speed"), std::string::npos) << m;
  m = error(head + "  - name: b\n    rests_on: \"y\"\n    params: [no_such_gain]\n");
  EXPECT_NE(m.find("r.yaml:6"), std::string::npos) << m;
  EXPECT_NE(m.find("no_such_gain"), std::string::npos) << m;
  m = error("calibrate_on: sim9\n" + head);
  EXPECT_NE(m.find("r.yaml:1"), std::string::npos) << m;
  m = error(head + "  - name: \"b c\"\n    rests_on: \"y\"\n");
  EXPECT_NE(m.find("r.yaml:4"), std::string::npos) << m;
  m = error(head + "  - name: b\n");
  EXPECT_NE(m.find("rests_on"), std::string::npos) << m;
  m = error("budget: {seeds: 0}\n" + head);
  EXPECT_NE(m.find("budget.seeds"), std::string::npos) << m;
  m = error("readings: []\n");
  EXPECT_NE(m.find("at least one"), std::string::npos) << m;
  m = error(head + "colour: red\n");
  EXPECT_NE(m.find("colour"), std::string::npos) << m;
}

}  // namespace
