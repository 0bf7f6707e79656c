// ContactChecker::holeFraction: the share of the footprint over pits, against areas by hand.
#include <gtest/gtest.h>

#include <cmath>

#include "ibis/world/contact.h"

namespace ibis::world {
namespace {

World withHole(const Vec2& centre, const Vec2& size, double yaw_rad = 0.0) {
  World w;
  w.bounds = Bounds{-20, 20, -20, 20};
  w.holes.push_back(Hole{"pit", centre, size, yaw_rad, 1.0});
  return w;
}

TEST(HoleFraction, NoneHalfAllOfTheBody) {
  const Footprint fp{};  // 1.3 x 0.85
  EXPECT_EQ(ContactChecker(withHole(Vec2(10, 10), Vec2(2, 2))).holeFraction(Pose2{0, 0, 0}, fp), 0.0);
  // The pit covers x >= 0: the front half of the body (13 of 26 sample columns).
  EXPECT_DOUBLE_EQ(ContactChecker(withHole(Vec2(5, 0), Vec2(10, 10))).holeFraction(Pose2{0, 0, 0}, fp), 0.5);
  EXPECT_DOUBLE_EQ(ContactChecker(withHole(Vec2(0, 0), Vec2(4, 4))).holeFraction(Pose2{0, 0, 0}, fp), 1.0);
}

TEST(HoleFraction, AQuarterOfTheBodyOverAnEdgeIsNotAContact) {
  const Footprint fp{};
  // Pit from x = 3 on; body centre at x = 3 - 0.65 + 0.325: the front 0.325 m (a quarter of 1.3 m) over it.
  const World w = withHole(Vec2(8, 0), Vec2(10, 10));
  const ContactChecker c(w);
  const Pose2 X{3.0 - 0.325 - 1e-6, 0.0, 0.0};
  EXPECT_NEAR(c.holeFraction(X, fp), 0.25, 1.0 / 26.0);
  EXPECT_FALSE(c.inContact(X, fp)) << "a hole is a contact only under the body's centre";
  // Turned by 90 deg the body's 0.85 m width lies along x, spanning [2.25, 3.1]: 0.1 / 0.85 of it
  // is over the pit.
  const Pose2 turned{3.0 - 0.325, 0.0, M_PI / 2};
  EXPECT_NEAR(c.holeFraction(turned, fp), (2.675 + 0.425 - 3.0) / 0.85, 1.0 / 17.0);
}

TEST(HoleFraction, OverlappingPitsCountOnce) {
  World w = withHole(Vec2(0, 0), Vec2(4, 4));
  w.holes.push_back(Hole{"pit2", Vec2(0.5, 0), Vec2(4, 4), 0.3, 1.0});
  EXPECT_DOUBLE_EQ(ContactChecker(w).holeFraction(Pose2{0, 0, 0}, Footprint{}), 1.0);
}

}  // namespace
}  // namespace ibis::world
