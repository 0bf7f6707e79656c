// Sensors that a fault silences for good are not simulated (FaultInjector::valuesReplacedForGood
// + SensorSuite::skipValuesFrom): which faults qualify, and that the delivered frames stay the
// same bit for bit while the skipped sensors' ideal values really stop being computed.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "fault_test_suite.h"
#include "ibis/faults/fault_injector.h"
#include "ibis/io/yaml.h"
#include "ibis/sensors/robot_file.h"
#include "ibis/sensors/sensor_suite.h"
#include "ibis/world/world.h"

namespace ibis::faults {
namespace {

std::vector<FaultSpec> parse(const std::string& yaml, const SensorSuiteSpec& s) {
  return parseFaults(io::Node::loadString(yaml, "faults.yaml"), s);
}

std::vector<FaultInjector::Replaced> replaced(const std::string& yaml) {
  const SensorSuiteSpec s = test::faultSuite();
  return FaultInjector(parse(yaml, s), s, GeodeticOrigin{}, Rng(1)).valuesReplacedForGood();
}

TEST(ValuesReplacedTest, PermanentCommErrorAndOffQualifyOthersDoNot) {
  const auto r = replaced(R"([
      {sensor: scanner, type: comm_error, onset_s: 2},
      {sensor: FR, type: comm_error, onset_s: 1, end_s: 3},
      {sensor: FC, type: noise, sigma_m: 0.1, onset_s: 0},
      {sensor: FC, type: off, onset_s: 0.7},
      {sensor: FC, type: comm_error, onset_s: 0.4},
      {sensor: radar_front, type: off, onset_s: 4},
      {sensor: bumper_front, type: stuck, onset_s: 1}])");
  // FR's failure ends (the ideal values matter again at t = 3); FC: the earlier of off and
  // comm_error, whatever the noise before them; a stuck bumper still needs its first sample.
  ASSERT_EQ(r.size(), 3U);
  EXPECT_EQ(r[0].sensor, (SensorId{SensorKind::Scanner, 0}));
  EXPECT_EQ(r[0].from_s, 2.0);
  EXPECT_EQ(r[1].sensor, (SensorId{SensorKind::Rangefinder, test::kFC}));
  EXPECT_EQ(r[1].from_s, 0.4);
  EXPECT_EQ(r[2].sensor, (SensorId{SensorKind::Radar, 0}));
  EXPECT_EQ(r[2].from_s, 4.0);
}

TEST(ValuesReplacedTest, ABeamRangeOrAValueFaultDoesNotQualify) {
  EXPECT_TRUE(replaced("[{sensor: scanner, beams_deg: [-50, 0], type: comm_error, onset_s: 0}]").empty());
  EXPECT_TRUE(replaced("[{sensor: scanner, type: max_range_glitch, probability: 1, onset_s: 0}]").empty());
  EXPECT_TRUE(replaced("[{sensor: FR, type: stuck, onset_s: 0}]").empty());
  EXPECT_TRUE(replaced("[{sensor: FR, type: delayed, delay_s: 0.5, onset_s: 0}]").empty());
  // Every beam named by a range is every beam.
  EXPECT_EQ(replaced("[{sensor: scanner, beams_deg: [-50, 50], type: comm_error, onset_s: 0}]").size(), 1U);
}

TEST(ValuesReplacedTest, SkippingIsRefusedForOtherSensorsAndUnknownIndices) {
  const sensors::RobotDescription robot =
      sensors::loadRobot(std::string(IBIS_SOURCE_DIR) + "/experiments/robots/ibis.yaml");
  const world::World w;
  sensors::SensorSuite suite(robot.sensors, w, Rng(1));
  EXPECT_THROW(suite.skipValuesFrom(SensorId{SensorKind::Gps, 0}, 1.0), std::logic_error);
  EXPECT_THROW(suite.skipValuesFrom(SensorId{SensorKind::Rangefinder, 7}, 1.0), std::logic_error);
  EXPECT_THROW(suite.skipValuesFrom(SensorId{SensorKind::Radar, -1}, 1.0), std::logic_error);
  EXPECT_NO_THROW(suite.skipValuesFrom(SensorId{SensorKind::Rangefinder, 6}, 1.0));
}

// A corridor of boxes the rays hit from every side, driven through along a curve.
world::World corridor() {
  world::World w;
  w.name = "replaced_corridor";
  w.bounds = {-5.0, 40.0, -10.0, 10.0};
  for (int i = 0; i < 12; ++i)
    for (const double y : {-2.2, 2.6}) {
      world::Box b;
      b.name = "b" + std::to_string(i) + (y < 0 ? "r" : "l");
      b.centre_m = Vec2(2.0 + 3.0 * i, y + 0.3 * std::sin(i));
      b.size_m = Vec2(1.5, 0.6);
      b.height_m = 1.0;
      w.boxes.push_back(b);
    }
  return w;
}

TEST(ValuesReplacedTest, SkippingTheSilencedSensorsChangesNoDeliveredFrame) {
  const sensors::RobotDescription robot =
      sensors::loadRobot(std::string(IBIS_SOURCE_DIR) + "/experiments/robots/ibis.yaml");
  const SensorSuiteSpec& spec = robot.sensors;
  const world::World w = corridor();
  const std::string yaml = R"([
      {sensor: scanner, type: comm_error, onset_s: 1.0},
      {sensor: FR, type: noise, sigma_m: 0.2, onset_s: 0.5},
      {sensor: FR, type: comm_error, onset_s: 1.5},
      {sensor: FL, type: off, onset_s: 2.0},
      {sensor: FC, type: noise, sigma_m: 0.05, onset_s: 0.0},
      {sensor: radar_front, type: off, onset_s: 0.3},
      {sensor: bumper_front, type: off, onset_s: 0.1}])";
  const Rng run_rng = Rng(11).child("world/replaced");
  sensors::SensorSuite plain(spec, w, run_rng), skipping(spec, w, run_rng);
  FaultInjector inj_plain(parse(yaml, spec), spec, w.origin, run_rng), inj_skip(parse(yaml, spec), spec, w.origin, run_rng);
  const auto silenced = inj_skip.valuesReplacedForGood();
  ASSERT_EQ(silenced.size(), 5U);  // scanner, FR, FL, radar_front, bumper_front; FC's noise does not silence it
  for (const auto& r : silenced) skipping.skipValuesFrom(r.sensor, r.from_s);

  SensorFrame ideal_plain = plain.makeFrame(), ideal_skip = skipping.makeFrame();
  SensorFrame out_plain, out_skip;
  robot::PlatformState truth;
  std::vector<double> frozen_scan;
  int scans_after_onset = 0, changed_plain_scans = 0;
  for (int k = 0; k <= 400; ++k) {  // 4 s at 100 Hz
    const double t = 0.01 * k;
    truth.t_s = t;
    truth.X_WB = Pose2{1.5 * t, 0.4 * std::sin(0.8 * t), 0.3 * std::cos(0.8 * t)};
    truth.X_OB_encoders = truth.X_WB;
    plain.sample(truth, t, ideal_plain);
    skipping.sample(truth, t, ideal_skip);
    inj_plain.apply(ideal_plain, t, out_plain);
    inj_skip.apply(ideal_skip, t, out_skip);
    ASSERT_EQ(out_skip.scan.range_m, out_plain.scan.range_m) << "t = " << t;
    ASSERT_EQ(out_skip.scan.valid, out_plain.scan.valid) << "t = " << t;
    ASSERT_EQ(out_skip.scan.t_s, out_plain.scan.t_s);
    ASSERT_EQ(out_skip.scan.fresh, out_plain.scan.fresh);
    for (std::size_t i = 0; i < spec.rangefinders.size(); ++i) {
      ASSERT_EQ(out_skip.ranges[i].range_m, out_plain.ranges[i].range_m) << spec.rangefinders[i].name << " t = " << t;
      ASSERT_EQ(out_skip.ranges[i].echo, out_plain.ranges[i].echo);
      ASSERT_EQ(out_skip.ranges[i].t_s, out_plain.ranges[i].t_s);
      ASSERT_EQ(out_skip.ranges[i].fresh, out_plain.ranges[i].fresh);
    }
    for (std::size_t i = 0; i < spec.radars.size(); ++i) {
      ASSERT_EQ(out_skip.radars[i].presence, out_plain.radars[i].presence);
      ASSERT_EQ(out_skip.radars[i].t_s, out_plain.radars[i].t_s);
      ASSERT_EQ(out_skip.radars[i].fresh, out_plain.radars[i].fresh);
    }
    for (std::size_t i = 0; i < spec.bumpers.size(); ++i) {
      ASSERT_EQ(out_skip.bumpers[i].contact, out_plain.bumpers[i].contact);
      ASSERT_EQ(out_skip.bumpers[i].t_s, out_plain.bumpers[i].t_s);
      ASSERT_EQ(out_skip.bumpers[i].fresh, out_plain.bumpers[i].fresh);
    }
    // The skipped scanner keeps its schedule but not its values: frozen after the onset, while
    // the simulated one keeps changing as the robot drives.
    if (t >= 1.0 && ideal_skip.scan.fresh) {
      ASSERT_EQ(ideal_skip.scan.t_s, t);
      if (frozen_scan.empty()) frozen_scan = ideal_skip.scan.range_m;
      EXPECT_EQ(ideal_skip.scan.range_m, frozen_scan);
      changed_plain_scans += ideal_plain.scan.range_m != frozen_scan ? 1 : 0;
      ++scans_after_onset;
    }
  }
  EXPECT_EQ(scans_after_onset, 61);  // 20 Hz from t = 1.0 to 4.0
  EXPECT_GT(changed_plain_scans, 55);
}

}  // namespace
}  // namespace ibis::faults
