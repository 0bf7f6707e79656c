// The generic field table: strict reading (ranges, unknown keys, required keys, sections), the
// YAML writer with doc comments, the Markdown reference. Expected texts are written by hand.
#include <gtest/gtest.h>

#include "ibis/io/field_table.h"

using namespace ibis;
using io::Range;

namespace {

struct Inner {
  double gain{1.5};
  bool on{true};
};
struct Sample {
  double rate_hz{20.0};
  double angle_rad{0.25 * 3.14159265358979323846};  // 45 deg
  int count{3};
  std::string law{"power"};
  std::optional<double> abort_s;
  Inner inner;
};

const io::FieldTable<Sample>& table() {
  using S = Sample;
  static const io::FieldTable<S> t({
      io::real<S>(IBIS_FIELD(S, rate_hz), "Hz", Range::above(0, 100), "steps per second").req().calib(10, 30),
      io::angle<S>("angle_deg", IBIS_MEMBER(S, angle_rad), Range::closed(0, 90), "an angle"),
      io::integer<S>(IBIS_FIELD(S, count), "", Range::closed(0, 10), "a count"),
      io::text<S>(IBIS_FIELD(S, law), "the law", {"power", "linear"}),
      io::optionalReal<S>(IBIS_FIELD(S, abort_s), "s", Range::above(0, 1000), "abort time"),
      io::section<S>("inner", "a nested map"),
      io::real<S>(IBIS_FIELD(S, inner.gain), "1/s", Range::closed(0, 2), "a gain"),
      io::boolean<S>(IBIS_FIELD(S, inner.on), "a switch"),
  });
  return t;
}

Sample read(const std::string& text) {
  Sample s;
  table().read(io::Node::loadString(text, "t.yaml"), s);
  return s;
}

std::string errorOf(const std::string& text) {
  try {
    (void)read(text);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "<no error>";
}

}  // namespace

TEST(FieldTable, ReadsEveryTypeAndKeepsDefaultsOfAbsentKeys) {
  const Sample s = read("rate_hz: 50\nangle_deg: 90\ncount: 7\nlaw: linear\nabort_s: 12.5\ninner: {gain: 0.5}\n");
  EXPECT_EQ(s.rate_hz, 50.0);
  EXPECT_EQ(s.angle_rad, 90.0 * 3.14159265358979323846 / 180.0);
  EXPECT_EQ(s.count, 7);
  EXPECT_EQ(s.law, "linear");
  ASSERT_TRUE(s.abort_s.has_value());
  EXPECT_EQ(*s.abort_s, 12.5);
  EXPECT_EQ(s.inner.gain, 0.5);
  EXPECT_TRUE(s.inner.on);  // absent: default kept
}

TEST(FieldTable, ErrorsNameFileLineKeyAndRange) {
  EXPECT_NE(errorOf("rate_hz: 0\n").find("t.yaml:1: rate_hz: must be in (0, 100], got 0"), std::string::npos);
  EXPECT_NE(errorOf("rate_hz: 100.5\n").find("t.yaml:1: rate_hz: must be in (0, 100], got 100.5"), std::string::npos);
  EXPECT_EQ(errorOf("rate_hz: 100\n"), "<no error>");  // the closed upper end is allowed
  EXPECT_NE(errorOf("rate_hz: 5\ncount: 11\n").find("t.yaml:2: count: must be in [0, 10], got 11"), std::string::npos);
  EXPECT_NE(errorOf("rate_hz: 5\ncount: 1.5\n").find("t.yaml:2: count: "), std::string::npos);
  EXPECT_NE(errorOf("rate_hz: 5\nlaw: cubic\n").find("law: unknown value 'cubic'; expected one of: power, linear"),
            std::string::npos);
  EXPECT_NE(errorOf("rate_hz: 5\nrate: 3\n").find("t.yaml:2: rate: unknown key; allowed keys here: rate_hz, angle_deg"),
            std::string::npos);
  EXPECT_NE(errorOf("rate_hz: 5\ninner:\n  gain: 1\n  gian: 2\n").find("t.yaml:4: inner.gian: unknown key"),
            std::string::npos);
  EXPECT_NE(errorOf("rate_hz: 5\ninner: 3\n").find("inner: expected a map"), std::string::npos);
  EXPECT_NE(errorOf("count: 2\n").find("rate_hz: required key is missing"), std::string::npos);
  EXPECT_NE(errorOf("rate_hz: 5\ninner: {on: maybe}\n").find("inner.on: expected true or false"), std::string::npos);
}

TEST(FieldTable, WritesDocCommentsAndReadsBackBitForBit) {
  Sample s;
  s.rate_hz = 0.1 + 0.2;  // 0.30000000000000004: the shortest exact decimal is written
  s.abort_s = 7.0;
  const std::string y = table().toYaml(s, {"header"}, true);
  EXPECT_EQ(y,
            "# header\n\n"
            "rate_hz: 0.30000000000000004  # steps per second; Hz in (0, 100]\n"
            "angle_deg: 45  # an angle; deg in [0, 90]\n"
            "count: 3  # a count; in [0, 10]\n"
            "law: power  # the law; one of: power, linear\n"
            "abort_s: 7  # abort time; s in (0, 1000]\n"
            "inner:  # a nested map\n"
            "  gain: 1.5  # a gain; 1/s in [0, 2]\n"
            "  on: true  # a switch\n");
  const Sample b = read(y);
  EXPECT_EQ(b.rate_hz, s.rate_hz);
  EXPECT_EQ(b.angle_rad, s.angle_rad);
  EXPECT_EQ(*b.abort_s, 7.0);
  Sample unset;
  EXPECT_EQ(table().toYaml(unset, {}, false).find("abort_s"), std::string::npos);  // optional, unset: not written
}

TEST(FieldTable, MarkdownRowsAndCalibrationAccess) {
  const std::string md = table().markdown(Sample{});
  EXPECT_NE(md.find("| `rate_hz` | Hz | required | (0, 100] | [10, 30] | steps per second |"), std::string::npos) << md;
  EXPECT_NE(md.find("| `inner.gain` | 1/s | `1.5` | [0, 2] |  | a gain |"), std::string::npos) << md;
  EXPECT_NE(md.find("| `law` |  | `power` | power, linear |"), std::string::npos) << md;
  const io::Field<Sample>* a = table().find("angle_deg");
  ASSERT_NE(a, nullptr);
  Sample s;
  EXPECT_NEAR(a->get(s), 45.0, 1e-12);  // file units
  a->set(s, 30.0);
  EXPECT_NEAR(s.angle_rad, 3.14159265358979323846 / 6.0, 1e-15);
  EXPECT_EQ(table().find("nope"), nullptr);
}
