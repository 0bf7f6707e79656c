// Generated worlds: bit-identical from (kind, seed, difficulty), solvable for the footprint,
// read back by the normal loader, and metrics that match hand computation on simple worlds.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "ibis/planning/clearance.h"
#include "ibis/planning/visibility_graph.h"
#include "ibis/world/contact.h"
#include "ibis/worldgen/generator.h"
#include "support/temp_dir.h"

namespace ibis::worldgen {
namespace {

world::World open(const Vec2& goal) {
  world::World w;
  w.name = "hand";
  w.bounds = world::Bounds{-5, 15, -8, 12};
  w.start = Pose2{0, 0, 0};
  w.goal_m = goal;
  return w;
}

TEST(WorldGen, SameRecipeSameBytesOtherSeedOtherWorld) {
  for (const std::string& kind : kinds()) {
    const GenerateOptions a{kind, 7, 0.6};
    const std::string one = worldYaml(generate(a)), two = worldYaml(generate(a));
    EXPECT_EQ(one, two) << kind;
    const GenerateOptions b{kind, 8, 0.6};
    EXPECT_NE(one, worldYaml(generate(b))) << kind << ": seed 8 gave seed 7's world";
  }
}

TEST(WorldGen, EveryKindSolvableAndReadBackByTheLoader) {
  const Footprint fp{};
  const test::TempDir dir("worldgen");
  for (const std::string& kind : kinds()) {
    for (const double d : {0.0, 0.5, 1.0}) {
      for (std::uint64_t seed = 1; seed <= 3; ++seed) {
        const world::World w = generate(GenerateOptions{kind, seed, d});
        const std::string file = dir.file(w.name + ".yaml");
        std::ofstream(file) << worldYaml(w);
        const world::World back = world::loadWorld(file);  // throws on anything the loader refuses
        ASSERT_TRUE(back.generated.present);
        EXPECT_EQ(back.generated.kind, kind);
        EXPECT_EQ(back.obstacleCount(), w.obstacleCount());
        // Solvable for the footprint's disc, on the world as read back from the file.
        const auto path = planning::exactShortestPath(back, back.start.position(), back.goal_m,
                                                      planning::footprintRadius(fp), fp.height_m);
        ASSERT_TRUE(path.has_value()) << w.name;
        EXPECT_NEAR(path->length_m, back.generated.optimum_length_m, 1e-3) << w.name;
        // The body at the start touches nothing and stays inside the bounds.
        EXPECT_FALSE(world::ContactChecker(back).inContact(back.start, fp)) << w.name;
        EXPECT_GE(back.generated.path_ratio, 1.0 - 1e-9);
      }
    }
  }
}

TEST(WorldGen, DifficultyMakesItHarder) {
  // corridor: the width shrinks from 2.8 m to 1.6 m and the bends grow from 0 to 4.
  const world::World easy = generate(GenerateOptions{"corridor", 1, 0.0});
  const world::World hard = generate(GenerateOptions{"corridor", 1, 1.0});
  EXPECT_EQ(easy.generated.turns, 0);
  EXPECT_GE(hard.generated.turns, 4);  // four bends (a bend may read as two runs of heading change)
  EXPECT_LT(hard.generated.min_clearance_m, easy.generated.min_clearance_m);
  // field: 8 obstacles at D = 0, 40 at D = 1 (some candidates may be dropped when they do not fit)
  EXPECT_EQ(generate(GenerateOptions{"field", 1, 0.0}).obstacleCount(), 8u);
  EXPECT_GT(generate(GenerateOptions{"field", 1, 1.0}).obstacleCount(), 30u);
}

TEST(WorldGen, MetricsOfOneCylinderBesideTheLine) {
  world::World w = open(Vec2(10, 0));
  w.cylinders.push_back(world::Cylinder{"c", Vec2(5, 3), 0.5, 0.0, 1.0});
  world::GeneratedInfo info;
  ASSERT_TRUE(computeMetrics(w, Footprint{}, info));
  EXPECT_NEAR(info.optimum_length_m, 10.0, 1e-9);  // the straight line is free (3 - 0.5 > 0.777)
  EXPECT_NEAR(info.path_ratio, 1.0, 1e-9);
  EXPECT_EQ(info.turns, 0);
  EXPECT_NEAR(info.min_clearance_m, 2.5, 1e-6);  // at (5, 0): 3 - 0.5
  // Rays every 5 deg from (5, 0): the cylinder (seen under +-asin(0.5 / 3) = 9.6 deg) is crossed
  // by the rays at 85, 90 and 95 deg, each going in and out: 6 switches over 72 rays.
  EXPECT_NEAR(info.dispersion, 6.0 / 72.0, 1e-12);
}

TEST(WorldGen, MetricsAroundTheEndOfAWall) {
  // A 0.3 m wall at x = 5 from y = -3 up to the top bound: the way goes round its lower end.
  world::World w = open(Vec2(10, 0));
  w.boxes.push_back(world::Box{"wall", Vec2(5, 4.5), Vec2(0.3, 15), 0.0, 0.0, 1.0});
  world::GeneratedInfo info;
  ASSERT_TRUE(computeMetrics(w, Footprint{}, info));
  // By hand: disc r = half diagonal of 1.3 x 0.85; tangent from the start to the corner circle at
  // (4.85, -3), an arc to heading 0, 0.3 m along the bottom, and the mirror image to the goal.
  const double r = std::hypot(0.65, 0.425);
  const double d = std::hypot(4.85, 3.0);
  const double tangent = std::sqrt(d * d - r * r);
  const double heading = std::atan2(3.0, 4.85) + std::asin(r / d);  // below the horizontal
  const double expected = 2.0 * (tangent + r * heading) + 0.3;
  EXPECT_NEAR(info.optimum_length_m, expected, 1e-6);
  EXPECT_NEAR(info.path_ratio, expected / 10.0, 1e-6);
  EXPECT_EQ(info.turns, 1);  // the two corner arcs turn the same way 0.3 m apart: one bend
  EXPECT_NEAR(info.min_clearance_m, r, 1e-3);  // the path touches the inflated corner
}

TEST(WorldGen, RefusesUnknownKindAndBadDifficulty) {
  EXPECT_THROW((void)generate(GenerateOptions{"volcano", 1, 0.5}), std::invalid_argument);
  EXPECT_THROW((void)generate(GenerateOptions{"field", 1, 1.5}), std::invalid_argument);
  EXPECT_THROW((void)generate(GenerateOptions{"field", 1, std::nan("")}), std::invalid_argument);
}

}  // namespace
}  // namespace ibis::worldgen
