// The fault vocabulary: parsing and every kind of bad input (file:line: key: message).
#include <gtest/gtest.h>

#include "fault_test_suite.h"
#include "ibis/faults/fault_spec.h"
#include "ibis/io/yaml.h"

namespace ibis::faults {
namespace {

std::vector<FaultSpec> parse(const std::string& yaml) {
  const io::Node root = io::Node::loadString(yaml, "exp.yaml");
  return parseFaults(root.at("faults"), test::faultSuite());
}

/// The ConfigError message of parsing `yaml`, or "" when it parses.
std::string errorOf(const std::string& yaml) {
  try {
    (void)parse(yaml);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(FaultSpecTest, ParsesTheDocumentedExamples) {
  const auto f = parse(
      "faults:\n"
      "  - {sensor: FR, type: comm_error, onset_s: 1.0}\n"
      "  - {sensor: scanner, beams_deg: [-50, -20], type: noise, sigma_m: 0.5, onset_s: 2, end_s: 10}\n"
      "  - {sensor: gps, type: jump, east_m: 11, north_m: 0, onset_s: 5}\n"
      "  - {sensor: compass, type: noise, sigma_deg: 2, onset_s: 0}\n");
  ASSERT_EQ(f.size(), 4u);
  EXPECT_EQ(f[0].sensor, "FR");
  EXPECT_EQ(f[0].id.kind, SensorKind::Rangefinder);
  EXPECT_EQ(f[0].id.index, test::kFR);
  EXPECT_EQ(f[0].type, FaultType::CommError);
  EXPECT_DOUBLE_EQ(f[0].onset_s, 1.0);
  EXPECT_FALSE(f[0].end_s);
  EXPECT_EQ(f[1].id.kind, SensorKind::Scanner);
  ASSERT_TRUE(f[1].beams_deg);
  EXPECT_DOUBLE_EQ(f[1].beams_deg->first, -50.0);
  EXPECT_DOUBLE_EQ(f[1].beams_deg->second, -20.0);
  EXPECT_DOUBLE_EQ(f[1].sigma_m, 0.5);
  ASSERT_TRUE(f[1].end_s);
  EXPECT_DOUBLE_EQ(*f[1].end_s, 10.0);
  EXPECT_EQ(f[2].type, FaultType::Jump);
  EXPECT_DOUBLE_EQ(f[2].east_m, 11.0);
  EXPECT_NEAR(f[3].sigma_rad, 2.0 * M_PI / 180.0, 1e-15);
  EXPECT_FALSE(f[1].activeAt(1.99));
  EXPECT_TRUE(f[1].activeAt(2.0));
  EXPECT_FALSE(f[1].activeAt(10.0));
  EXPECT_EQ(describe(f[0]), "FR comm_error from 1 s");
}

TEST(FaultSpecTest, ToYamlReadsBack) {
  const auto f = parse(
      "faults:\n"
      "  - {sensor: scanner, beams_deg: [-10, 10], type: spurious, probability: 0.25, onset_s: 1, end_s: 3}\n"
      "  - {sensor: gps, type: jam, jam_duration_s: 2, jam_sigma_m: 3, jam_flap_probability: 0.4, onset_s: 5}\n"
      "  - {sensor: FC, type: intermittent, period_s: 2, duty: 0.5, onset_s: 0}\n");
  const auto g = parse("faults:\n" + [&] {
    std::string y = toYaml(f), out;
    for (std::size_t p = 0, q; p < y.size(); p = q + 1) {
      q = y.find('\n', p);
      out += "  " + y.substr(p, q - p + 1);
    }
    return out;
  }());
  ASSERT_EQ(g.size(), 3u);
  EXPECT_DOUBLE_EQ(g[0].probability, 0.25);
  EXPECT_DOUBLE_EQ(g[0].beams_deg->first, -10.0);
  EXPECT_DOUBLE_EQ(*g[0].end_s, 3.0);
  EXPECT_DOUBLE_EQ(g[1].jam_flap_probability, 0.4);
  EXPECT_DOUBLE_EQ(g[2].duty, 0.5);
}

struct BadCase {
  const char* item;     // one list item on line 3 of the file
  const char* message;  // part of the expected message
};

TEST(FaultSpecTest, BadInputNamesFileLineAndKey) {
  const BadCase cases[] = {
      {"{sensor: XX, type: off, onset_s: 1}", "sensor: unknown sensor 'XX'; sensors that take faults: scanner, FR, FC"},
      {"{sensor: FR, type: explode, onset_s: 1}", "type: unknown fault type 'explode'; known types: comm_error, off"},
      {"{sensor: FR, type: no_fix, onset_s: 1}", "does not apply to rangefinder 'FR'"},
      {"{sensor: radar_front, type: comm_error, onset_s: 1}", "types for a radar: off, stuck, spurious"},
      {"{sensor: FR, type: off, onset_s: -1}", "onset_s: must be in [0, 1e+06], got -1"},
      {"{sensor: FR, type: off, onset_s: 2, end_s: 2}", "end_s: must be > onset_s (2)"},
      {"{sensor: FR, type: spurious, probability: 1.5, onset_s: 0}", "probability: must be in [0, 1]"},
      {"{sensor: FR, type: noise, sigma_m: -1, onset_s: 0}", "sigma_m: must be in (0, 1000], got -1"},
      {"{sensor: FR, type: noise, sigma_m: 0, onset_s: 0}", "sigma_m: must be in (0, 1000], got 0"},
      {"{sensor: FR, type: slow, rate_factor: 0.5, onset_s: 0}", "rate_factor: must be in [1, 1e+06]"},
      {"{sensor: FR, type: intermittent, period_s: 1, duty: 1.2, onset_s: 0}", "duty: must be in (0, 1], got 1.2"},
      {"{sensor: FR, type: noise, sigma_m: 1, bias_m: 2, onset_s: 0}", "bias_m: unknown key; allowed keys here"},
      {"{sensor: FR, type: bias, onset_s: 0}", "bias_m: required key is missing"},
      {"{sensor: FR, beams_deg: [0, 5], type: bias, bias_m: 1, onset_s: 0}", "beams_deg: unknown key"},
      {"{sensor: scanner, beams_deg: [-60, 0], type: bias, bias_m: 1, onset_s: 0}", "outside the scanner's field of view"},
      {"{sensor: scanner, beams_deg: [10, 0], type: bias, bias_m: 1, onset_s: 0}", "from_deg must be <= to_deg"},
      {"{sensor: scanner, beams_deg: [0.2, 0.4], type: bias, bias_m: 1, onset_s: 0}", "no scanner beam lies within"},
      {"{sensor: scanner, beams_deg: [0, 5], type: off, onset_s: 0}", "beams_deg: unknown key"},
      {"{sensor: gps, type: jump, onset_s: 0}", "a jump needs a non-zero east_m or north_m"},
      {"{sensor: compass, type: bias, bias_rad: 0.1, bias_deg: 5, onset_s: 0}", "give exactly one of bias_rad, bias_deg"},
      {"{sensor: FR, type: off}", "onset_s: required key is missing"},
  };
  for (const BadCase& c : cases) {
    const std::string msg = errorOf(std::string("name: x\nfaults:\n  - ") + c.item + "\n");
    EXPECT_NE(msg.find("exp.yaml:3:"), std::string::npos) << c.item << " -> " << msg;
    EXPECT_NE(msg.find(c.message), std::string::npos) << c.item << " -> " << msg;
  }
}

TEST(FaultSpecTest, AtMostOneDelayedPerSensorAndErrorsPointAtTheItem) {
  const std::string msg = errorOf(
      "faults:\n"
      "  - {sensor: FR, type: delayed, delay_s: 0.5, onset_s: 0}\n"
      "  - {sensor: FC, type: delayed, delay_s: 0.5, onset_s: 0}\n"
      "  - {sensor: FR, type: delayed, delay_s: 1.0, onset_s: 2}\n");
  EXPECT_NE(msg.find("exp.yaml:4: faults[2].type: sensor 'FR' already has a delayed fault (fault 0)"),
            std::string::npos)
      << msg;
  const std::string list = errorOf("faults: {sensor: FR}\n");
  EXPECT_NE(list.find("exp.yaml:1: faults"), std::string::npos) << list;
}

TEST(FaultSpecTest, ApplicabilityTable) {
  EXPECT_TRUE(applies(FaultType::CommError, SensorKind::Scanner));
  EXPECT_TRUE(applies(FaultType::Slow, SensorKind::Rangefinder));
  EXPECT_TRUE(applies(FaultType::Jam, SensorKind::Gps));
  EXPECT_FALSE(applies(FaultType::Jam, SensorKind::Rangefinder));
  EXPECT_TRUE(applies(FaultType::Spurious, SensorKind::Radar));
  EXPECT_FALSE(applies(FaultType::Noise, SensorKind::Bumper));
  EXPECT_TRUE(applies(FaultType::Stuck, SensorKind::Bumper));
  EXPECT_TRUE(applies(FaultType::Bias, SensorKind::Imu));
  EXPECT_FALSE(applies(FaultType::CommError, SensorKind::Compass));
  EXPECT_EQ(allFaultTypes().size(), 15u);
}

}  // namespace
}  // namespace ibis::faults
