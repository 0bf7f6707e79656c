#include "ibis/core/format.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <limits>

#include "ibis/core/geometry.h"

namespace ibis::format {
namespace {

double toDeg(double r) { return rad2deg(r); }
double toRad(double d) { return deg2rad(d); }

TEST(Format, GeneralIsPrintfG) {
  EXPECT_EQ(general(0.1 + 0.2), "0.3");
  EXPECT_EQ(general(123456789.0), "1.23457e+08");
  EXPECT_EQ(general(1.0 / 3.0, 9), "0.333333333");
  EXPECT_EQ(general(std::nan("")), "nan");
  EXPECT_EQ(general(std::numeric_limits<double>::infinity()), "inf");
  EXPECT_EQ(general(-std::numeric_limits<double>::infinity()), "-inf");
}

TEST(Format, FixedAndPercent) {
  EXPECT_EQ(fixed(2.0 / 3.0, 3), "0.667");
  EXPECT_EQ(fixed(0.5, 2, true), "+0.50");
  EXPECT_EQ(fixed(-0.5, 1, true), "-0.5");
  EXPECT_EQ(percent(0.015), "+1.5%");
  EXPECT_EQ(percent(-0.2954, 1), "-29.5%");
}

TEST(Format, RoundTripIsShortestExact) {
  EXPECT_EQ(roundTrip(0.6), "0.6");  // %.17g would say 0.59999999999999998
  EXPECT_EQ(exact(0.6), "0.59999999999999998");
  EXPECT_EQ(roundTrip(1.0 / 36.0), "0.027777777777777776");
  EXPECT_EQ(roundTrip(1e300), "1e+300");
  for (double v : {0.1, 1.0 / 0.6, 2.78, 1e-12, 12345.678, -0.425})
    EXPECT_EQ(std::strtod(roundTrip(v).c_str(), nullptr), v) << v;
}

TEST(Format, RoundTripViaADisplayUnit) {
  // Angles are kept in radians and written in degrees: 5 deg must be written "5" and read back
  // to the very same radians, although rad2deg(deg2rad(5)) need not be exactly 5.
  const double r = deg2rad(5.0);
  const std::string s = roundTripVia(r, toDeg, toRad);
  EXPECT_EQ(s, "5");
  EXPECT_EQ(deg2rad(std::strtod(s.c_str(), nullptr)), r);
  const double odd = 0.123456789;
  EXPECT_EQ(deg2rad(std::strtod(roundTripVia(odd, toDeg, toRad).c_str(), nullptr)), odd);
}

}  // namespace
}  // namespace ibis::format
