#include <gtest/gtest.h>

#include "ibis/control/params.h"
#include "ibis/control/params_table.h"
#include "ibis/io/files.h"
#include "ibis/io/yaml.h"

#include <cmath>

using namespace ibis;
using namespace ibis::control;

namespace {
ControllerParams parse(const std::string& text) {
  return parseControllerParams(io::Node::loadString(text, "ctrl.yaml"));
}
std::string errorOf(const std::string& text) {
  try {
    (void)parse(text);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "<no error>";
}
}  // namespace

TEST(ControllerParamsTest, DefaultFileEqualsInClassDefaults) {
  const ControllerParams file = loadControllerParams(std::string(IBIS_SOURCE_DIR) + "/experiments/controllers/ibis_default.yaml");
  EXPECT_EQ(toYaml(file), toYaml(ControllerParams{}));
  EXPECT_DOUBLE_EQ(file.semiautonomy_speed_max_mps, 1.4);
  EXPECT_DOUBLE_EQ(file.control_rate_hz, 20.0);
  EXPECT_DOUBLE_EQ(file.vfh.robot_radius_m + file.vfh.safety_distance_m, 0.8);  // documented r_rs
  EXPECT_EQ(file.alpha.kind, AlphaLaw::Kind::Power);
  EXPECT_FALSE(file.operator_abort_t_s.has_value());
}

TEST(ControllerParamsTest, EmptyMapGivesDefaults) {
  EXPECT_EQ(toYaml(parse("{}")), toYaml(ControllerParams{}));
}

TEST(ControllerParamsTest, ParsesValuesAndUnits) {
  const ControllerParams p = parse(
      "semiautonomy_speed_max_mps: 1.2\n"
      "operator_abort_t_s: 42\n"
      "vfh: {sector_width_deg: 2, span_deg: 60, mu1: 6}\n"
      "alpha: {law: table, table: [1, 0.9, 0.8, 0.7, 0.6, 0.5, 0.4, 0.3]}\n"
      "braitenberg: {sensors: {FR: {slow: 0.5, left: 0.7}}}\n");
  EXPECT_DOUBLE_EQ(p.semiautonomy_speed_max_mps, 1.2);
  ASSERT_TRUE(p.operator_abort_t_s.has_value());
  EXPECT_DOUBLE_EQ(*p.operator_abort_t_s, 42.0);
  EXPECT_NEAR(p.vfh.sector_width_rad, 2.0 * kPi / 180.0, 1e-15);
  EXPECT_NEAR(p.vfh.span_rad, kPi / 3.0, 1e-15);
  EXPECT_EQ(p.alpha.kind, AlphaLaw::Kind::Table);
  EXPECT_DOUBLE_EQ(p.alpha.table[7], 0.3);
  ASSERT_EQ(p.braitenberg.sensors.size(), 1u);
  EXPECT_EQ(p.braitenberg.sensors[0].name, "FR");
  EXPECT_DOUBLE_EQ(p.braitenberg.sensors[0].left, 0.7);
  EXPECT_DOUBLE_EQ(p.braitenberg.sensors[0].right, 0.0);
  EXPECT_EQ(p.braitenberg.sensors[0].where.line, 5);
}

TEST(ControllerParamsTest, ToYamlRoundTrips) {
  ControllerParams p;
  p.semiautonomy_speed_max_mps = 1.1;
  p.operator_abort_t_s = 77.5;
  p.vfh.wide_valley_rad = deg2rad(30.0);
  p.vfh.b = 0.02;
  p.alpha.kind = AlphaLaw::Kind::Table;
  p.alpha.table = {1, 0.8, 0.6, 0.4, 0.3, 0.2, 0.1, 0.0};
  p.water_tank.enabled = false;
  p.follow.weights.c2 = 0.55;
  p.braitenberg.sensors.push_back({"FC", 1.0, 0.3, 0.0, {}});
  const ControllerParams q = parse(toYaml(p));
  EXPECT_DOUBLE_EQ(q.semiautonomy_speed_max_mps, 1.1);
  EXPECT_DOUBLE_EQ(*q.operator_abort_t_s, 77.5);
  EXPECT_NEAR(q.vfh.wide_valley_rad, p.vfh.wide_valley_rad, 1e-15);
  EXPECT_DOUBLE_EQ(q.vfh.b, 0.02);
  EXPECT_EQ(q.alpha.kind, AlphaLaw::Kind::Table);
  EXPECT_DOUBLE_EQ(q.alpha.table[1], 0.8);
  EXPECT_FALSE(q.water_tank.enabled);
  EXPECT_DOUBLE_EQ(q.follow.weights.c2, 0.55);
  ASSERT_EQ(q.braitenberg.sensors.size(), 1u);
  EXPECT_DOUBLE_EQ(q.braitenberg.sensors[0].left, 0.3);
  EXPECT_EQ(toYaml(parse(toYaml(q))), toYaml(q));
}

TEST(ControllerParamsTest, ErrorsNameFileLineAndKey) {
  EXPECT_NE(errorOf("control_rate_hz: 20\nspeed_cap: 3\n").find("ctrl.yaml:2: speed_cap: unknown key"), std::string::npos);
  EXPECT_NE(errorOf("vfh:\n  sector_width_deg: 5\n  foo: 1\n").find("ctrl.yaml:3: vfh.foo: unknown key"),
            std::string::npos);
  const std::string law = errorOf("alpha:\n  law: cubic\n");
  EXPECT_NE(law.find("ctrl.yaml:2: alpha.law"), std::string::npos) << law;
  EXPECT_NE(law.find("power, linear, power_n, table"), std::string::npos) << law;
  EXPECT_NE(errorOf("alpha: {law: table, table: [1, 0.9]}").find("exactly 8 values"), std::string::npos);
  EXPECT_NE(errorOf("alpha: {law: table}").find("alpha.table"), std::string::npos);
  EXPECT_NE(errorOf("alpha: {law: table, table: [1, 1.2, 1, 1, 1, 1, 1, 1]}").find("[0, 1]"), std::string::npos);
  EXPECT_NE(errorOf("alpha: {law: power, table: [1, 1, 1, 1, 1, 1, 1, 1]}").find("only used with law: table"),
            std::string::npos);
  EXPECT_NE(errorOf("vfh: {mu1: 3}").find("mu1 > mu2 + mu3"), std::string::npos);
  EXPECT_NE(errorOf("vfh: {threshold_low: 3}").find("threshold_high must be >= threshold_low"), std::string::npos);
  EXPECT_NE(errorOf("vfh: {sector_width_deg: 7}").find("whole multiple"), std::string::npos);
  EXPECT_NE(errorOf("semiautonomy_speed_max_mps: -1").find("semiautonomy_speed_max_mps: must be in (0, 10], got -1"),
            std::string::npos);
  EXPECT_NE(errorOf("speed: {avoid_speed_share: 1.5}").find("speed.avoid_speed_share"), std::string::npos);
  EXPECT_NE(errorOf("speed: {obstacle_slowdown_distance_m: 1.0}").find("must be > obstacle_stop_distance_m"),
            std::string::npos);
  EXPECT_NE(errorOf("weights: {c3: abc}").find("expected a number"), std::string::npos);
  EXPECT_NE(errorOf("follow: {weights: {c5: 1}}").find("follow.weights.c5: unknown key"), std::string::npos);
  EXPECT_NE(errorOf("braitenberg: {sensors: {FR: {up: 1}}}").find("braitenberg.sensors.FR.up"), std::string::npos);
}

// The controller's field table: every number has a finite documented range that holds its
// default; calibration bounds lie inside the range; the shipped default file is the table's output.
TEST(ControllerParamsTest, TableRangesHoldTheDefaults) {
  const ControllerParams def;
  int numeric = 0, calibratable = 0;
  for (const auto& f : controllerTable().rows()) {
    if (f.type != io::FieldType::Real && f.type != io::FieldType::Angle && f.type != io::FieldType::Int &&
        f.type != io::FieldType::OptionalReal)
      continue;
    ++numeric;
    EXPECT_TRUE(std::isfinite(f.range.lo) && std::isfinite(f.range.hi)) << f.key;
    EXPECT_FALSE(f.doc.empty()) << f.key;
    if (f.type != io::FieldType::OptionalReal) EXPECT_TRUE(f.range.contains(f.get(def))) << f.key << " = " << f.get(def);
    if (f.calibratable) {
      ++calibratable;
      EXPECT_TRUE(f.range.contains(f.calibration.lo) && f.range.contains(f.calibration.hi)) << f.key;
      EXPECT_TRUE(f.calibration.contains(f.get(def))) << f.key;
    }
  }
  EXPECT_EQ(numeric, 105);  // counted in params.h: top 5, heading 2, speed 10, vfh 18, braitenberg 13, weights 4,
                           // water_tank 9, follow 8 + 4 weights, detection 8, readings 2, robust 17, robust.route 5
  EXPECT_EQ(calibratable, 11);  // the calibration catalogue of calibration.h
}

TEST(ControllerParamsTest, ShippedDefaultFileIsWhatTheTableWrites) {
  const std::string shipped = io::readTextFile(std::string(IBIS_SOURCE_DIR) + "/experiments/controllers/ibis_default.yaml");
  EXPECT_EQ(toYaml(ControllerParams{}, true), shipped);
  // With doc comments or without, the text reads back to the same parameters.
  EXPECT_EQ(toYaml(parse(toYaml(ControllerParams{}, true))), toYaml(ControllerParams{}));
}
