// loadWorld: the shipped worlds load and have the properties their comments promise; every bad
// fixture fails with a ConfigError naming file:line and the key path.
#include <gtest/gtest.h>

#include "support/temp_dir.h"

#include <filesystem>
#include <fstream>
#include <queue>

#include "ibis/core/error.h"
#include "ibis/world/contact.h"
#include "ibis/world/world.h"

namespace ibis::world {
namespace {

namespace fs = std::filesystem;
const std::string kMaps = std::string(IBIS_SOURCE_DIR) + "/maps/";
const std::string kData = std::string(IBIS_SOURCE_DIR) + "/test/data/worlds/";
const Footprint kBody{};

/// Is the straight segment start -> goal blocked for the robot driving along it?
bool straightLineBlocked(const World& w) {
  const ContactChecker cc(w);
  const Vec2 d = w.goal_m - w.start.position();
  const double yaw = std::atan2(d.y(), d.x());
  for (int i = 0; i <= 1000; ++i) {
    const Vec2 p = w.start.position() + d * (i / 1000.0);
    if (cc.inContact({p.x(), p.y(), yaw}, kBody)) return true;
  }
  return false;
}

/// Conservative feasibility: breadth-first search on a 0.2 m lattice for the robot's circumscribed
/// disc (radius 0.77 m, so any heading fits), using the contact checker's clearance of a point.
bool reachable(const World& w) {
  const ContactChecker cc(w);
  Footprint point;
  point.length_m = point.width_m = 1e-6;
  const double r = std::hypot(0.65, 0.425), h = 0.2;
  const int nx = static_cast<int>((w.bounds.x_max_m - w.bounds.x_min_m) / h) + 1;
  const int ny = static_cast<int>((w.bounds.y_max_m - w.bounds.y_min_m) / h) + 1;
  auto pos = [&](int ix, int iy) { return Vec2(w.bounds.x_min_m + ix * h, w.bounds.y_min_m + iy * h); };
  auto free = [&](const Vec2& p) { return cc.clearance({p.x(), p.y(), 0}, point, 2.0) > r; };
  auto cellOf = [&](const Vec2& p) {
    return std::pair<int, int>{static_cast<int>(std::lround((p.x() - w.bounds.x_min_m) / h)),
                               static_cast<int>(std::lround((p.y() - w.bounds.y_min_m) / h))};
  };
  const auto [sx, sy] = cellOf(w.start.position());
  const auto [gx, gy] = cellOf(w.goal_m);
  std::vector<char> seen(static_cast<std::size_t>(nx) * ny, 0);
  std::queue<std::pair<int, int>> q;
  if (!free(pos(sx, sy))) return false;
  q.push({sx, sy});
  seen[sy * nx + sx] = 1;
  while (!q.empty()) {
    const auto [x, y] = q.front();
    q.pop();
    if (x == gx && y == gy) return true;
    const int dx[4] = {1, -1, 0, 0}, dy[4] = {0, 0, 1, -1};
    for (int k = 0; k < 4; ++k) {
      const int ax = x + dx[k], ay = y + dy[k];
      if (ax < 0 || ay < 0 || ax >= nx || ay >= ny || seen[ay * nx + ax]) continue;
      seen[ay * nx + ax] = 1;
      if (free(pos(ax, ay))) q.push({ax, ay});
    }
  }
  return false;
}

TEST(WorldIo, EveryShippedMapLoadsAndIsSolvable) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(kMaps)) {
    if (e.path().extension() != ".yaml") continue;
    SCOPED_TRACE(e.path().string());
    const World w = loadWorld(e.path().string());
    EXPECT_EQ(w.name, e.path().stem().string());
    EXPECT_EQ(w.source_file, e.path().string());
    EXPECT_TRUE(w.bounds.contains(w.start.position()));
    EXPECT_TRUE(w.bounds.contains(w.goal_m));
    EXPECT_GT(w.obstacleCount(), 0u);
    EXPECT_TRUE(straightLineBlocked(w)) << "the straight line should need a detour";
    EXPECT_TRUE(reachable(w)) << "no collision-free route for the robot";
    ++n;
  }
  EXPECT_GE(n, 4);
}

TEST(WorldIo, PaperScenario) {
  const World w = loadWorld(kMaps + "paper.yaml");
  EXPECT_DOUBLE_EQ(w.start.x_m, 0.0);
  EXPECT_DOUBLE_EQ(w.start.y_m, 0.0);
  EXPECT_DOUBLE_EQ(w.start.yaw_rad, 0.0);
  EXPECT_DOUBLE_EQ(w.goal_m.x(), 25.5);
  EXPECT_DOUBLE_EQ(w.goal_m.y(), 0.0);
  ASSERT_EQ(w.boxes.size(), 2u);
  ASSERT_EQ(w.cylinders.size(), 2u);
  EXPECT_TRUE(w.holes.empty());
  EXPECT_NEAR(w.origin.latitude_deg, 52.2297, 1e-12);
  for (const Box& b : w.boxes) {
    EXPECT_GE(std::min(b.size_m.x(), b.size_m.y()), 0.9);
    EXPECT_LE(std::max(b.size_m.x(), b.size_m.y()), 2.0);
    EXPECT_NEAR(b.height_m, 1.0, 0.3);
    EXPECT_DOUBLE_EQ(b.z_min_m, 0.0);
  }
  for (const Cylinder& c : w.cylinders) {
    EXPECT_GE(2 * c.radius_m, 0.5);
    EXPECT_LE(2 * c.radius_m, 1.0);
  }
  // Each obstacle on its own blocks the straight line (offset +-0.5..1.5 m but reaching across y = 0
  // by more than half the robot width).
  for (std::size_t i = 0; i < w.boxes.size(); ++i) {
    const Box& b = w.boxes[i];
    EXPECT_GE(std::abs(b.centre_m.y()), 0.5);
    EXPECT_LE(std::abs(b.centre_m.y()), 1.5);
    EXPECT_LT(std::abs(b.centre_m.y()) - 0.5 * b.size_m.y(), 0.425) << b.name;
  }
  for (const Cylinder& c : w.cylinders) {
    EXPECT_GE(std::abs(c.centre_m.y()), 0.5);
    EXPECT_LE(std::abs(c.centre_m.y()), 1.5);
    EXPECT_LT(std::abs(c.centre_m.y()) - c.radius_m, 0.425) << c.name;
  }
  // Gap between the 2nd (cylinder c1) and 3rd (box b2) obstacles: 2-2.5 m (hand geometry: from
  // c1's centre to b2's nearest corner minus the radius).
  const Cylinder& c1 = w.cylinders[0];
  const Box& b2 = w.boxes[1];
  const Vec2 corner(b2.centre_m.x() - 0.5 * b2.size_m.x(), b2.centre_m.y() - 0.5 * b2.size_m.y());
  const double gap = (corner - c1.centre_m).norm() - c1.radius_m;
  EXPECT_GE(gap, 2.0);
  EXPECT_LE(gap, 2.5);
}

TEST(WorldIo, UTrapHasAFourMetrePocketFacingTheStart) {
  const World w = loadWorld(kMaps + "u_trap.yaml");
  ASSERT_EQ(w.boxes.size(), 3u);
  const ContactChecker cc(w);
  // Inside the pocket the robot is free, 1.5 m from each arm; straight ahead it meets the back wall.
  EXPECT_FALSE(cc.inContact({10, 0, 0}, kBody));
  EXPECT_NEAR(cc.clearance({10, 0, kPi / 2}, kBody), 2.0 - 0.65, 1e-9);
  EXPECT_NEAR(cc.clearance({10, 0, 0}, kBody), 12.0 - 10.65, 1e-9);
  // The goal is behind the closed end.
  EXPECT_GT(w.goal_m.x(), 12.5);
  // From the start, the opening (x = 7.75) is the only thing ahead: the straight line into the pocket is free.
  EXPECT_FALSE(cc.inContact({7.0, 0, 0}, kBody));
}

TEST(WorldIo, DitchAndOverhang) {
  const World w = loadWorld(kMaps + "ditch_overhang.yaml");
  ASSERT_EQ(w.holes.size(), 1u);
  ASSERT_EQ(w.boxes.size(), 1u);
  EXPECT_EQ(w.holes[0].name, "ditch");
  EXPECT_NEAR(w.holes[0].depth_m, 0.8, 1e-12);
  EXPECT_NEAR(w.boxes[0].z_min_m, 0.6, 1e-12);  // the overhang is a floating box
  EXPECT_LT(w.boxes[0].z_min_m, kBody.height_m);
  const ContactChecker cc(w);
  EXPECT_TRUE(cc.inContact({7, 0, 0}, kBody));   // centre over the ditch
  EXPECT_TRUE(cc.inContact({13, 0, 0}, kBody));  // body under the bar
}

TEST(WorldIo, ClutteredFieldHasWideGaps) {
  const World w = loadWorld(kMaps + "cluttered.yaml");
  EXPECT_GE(w.obstacleCount(), 25u);
  EXPECT_NEAR((w.goal_m - w.start.position()).norm(), 30.0, 1.0);
  // Bounding circles: any two obstacles are at least 2 m apart.
  std::vector<std::pair<Vec2, double>> circles;
  for (const Box& b : w.boxes) circles.push_back({b.centre_m, 0.5 * b.size_m.norm()});
  for (const Cylinder& c : w.cylinders) circles.push_back({c.centre_m, c.radius_m});
  for (std::size_t i = 0; i < circles.size(); ++i)
    for (std::size_t j = i + 1; j < circles.size(); ++j)
      EXPECT_GE((circles[i].first - circles[j].first).norm() - circles[i].second - circles[j].second, 2.0);
}

TEST(WorldIo, Field1000) {
  const World w = loadWorld(kData + "field1000.yaml");
  EXPECT_EQ(w.obstacleCount(), 1000u);
  EXPECT_FALSE(pointInsideObstacle(w, w.start.position(), 0.43));
  const ContactChecker cc(w);
  EXPECT_FALSE(cc.inContact(w.start, kBody));
}

// ---- Parsing details through small files written by the test ----------------------------------

std::string writeTemp(const std::string& name, const std::string& text) {
  static const test::TempDir dir("ibis_world_io");  // one per test process, removed at its exit
  const std::string path = dir.file(name + ".yaml");
  std::ofstream(path) << text;
  return path;
}

const char* kHeader =
    "name: t\n"
    "bounds: {x_min_m: -10, x_max_m: 10, y_min_m: -10, y_max_m: 10}\n"
    "origin: {latitude_deg: -33.9, longitude_deg: 151.2, height_m: 20}\n"
    "start: {x_m: 0, y_m: 0, yaw_deg: 90}\n"
    "goal: {x_m: 8, y_m: 1}\n";

TEST(WorldIo, DefaultsNamesUnitsAndOverhangs) {
  const World w = loadWorld(writeTemp("ok", std::string(kHeader) +
                                                "ground_z_m: 0.25\n"
                                                "obstacles:\n"
                                                "  - {type: box, x_m: 3, y_m: 2, length_m: 1, width_m: 2, yaw_deg: 30, height_m: 1}\n"
                                                "  - {type: cylinder, x_m: -3, y_m: 2, radius_m: 0.5, height_m: 2, z_min_m: 0.1}\n"
                                                "  - {type: hole, x_m: 3, y_m: -4, length_m: 2, width_m: 1, depth_m: 0.5}\n"
                                                "  - {type: overhang, name: bar, x_m: -3, y_m: -4, length_m: 1, width_m: 3, z_min_m: 0.7, height_m: 0.3}\n"));
  EXPECT_NEAR(w.start.yaw_rad, kPi / 2, 1e-12);
  EXPECT_DOUBLE_EQ(w.ground_z_m, 0.25);
  EXPECT_DOUBLE_EQ(w.origin.latitude_deg, -33.9);
  EXPECT_DOUBLE_EQ(w.origin.longitude_deg, 151.2);
  EXPECT_DOUBLE_EQ(w.origin.height_m, 20.0);
  ASSERT_EQ(w.boxes.size(), 2u);
  EXPECT_EQ(w.boxes[0].name, "box0");
  EXPECT_NEAR(w.boxes[0].yaw_rad, kPi / 6, 1e-12);
  EXPECT_DOUBLE_EQ(w.boxes[0].z_min_m, 0.0);
  EXPECT_DOUBLE_EQ(w.boxes[0].size_m.x(), 1.0);
  EXPECT_DOUBLE_EQ(w.boxes[0].size_m.y(), 2.0);
  EXPECT_EQ(w.boxes[1].name, "bar");
  EXPECT_DOUBLE_EQ(w.boxes[1].z_min_m, 0.7);
  EXPECT_DOUBLE_EQ(w.boxes[1].height_m, 0.3);
  ASSERT_EQ(w.cylinders.size(), 1u);
  EXPECT_EQ(w.cylinders[0].name, "cylinder1");
  EXPECT_DOUBLE_EQ(w.cylinders[0].z_min_m, 0.1);
  ASSERT_EQ(w.holes.size(), 1u);
  EXPECT_EQ(w.holes[0].name, "hole2");
  EXPECT_DOUBLE_EQ(w.holes[0].depth_m, 0.5);
}

TEST(WorldIo, NoObstaclesIsAllowedAnObstacleMapIsNot) {
  EXPECT_EQ(loadWorld(writeTemp("empty", kHeader)).obstacleCount(), 0u);
  try {
    (void)loadWorld(writeTemp("map", std::string(kHeader) + "obstacles: {a: 1}\n"));
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("obstacles: expected a list"), std::string::npos) << e.what();
  }
  try {
    (void)loadWorld(writeTemp("missing", "name: t\nbounds: {x_min_m: -10, x_max_m: 10, y_min_m: -10, y_max_m: 10}\n"));
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("origin: required key is missing"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)loadWorld(kData + "does_not_exist.yaml"), ConfigError);
}

// ---- Bad fixtures ------------------------------------------------------------------------------

struct BadCase {
  const char* file;
  int line;
  const char* key_path;
  const char* message;  ///< a fragment of the message
};

class BadWorld : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadWorld, FailsWithFileLineAndKey) {
  const BadCase& c = GetParam();
  const std::string path = kData + c.file;
  ASSERT_TRUE(fs::exists(path)) << path;
  try {
    (void)loadWorld(path);
    FAIL() << "expected a ConfigError from " << c.file;
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    const std::string prefix = path + ":" + std::to_string(c.line) + ": " + c.key_path + ": ";
    EXPECT_EQ(what.rfind(prefix, 0), 0u) << what << "\n  expected prefix: " << prefix;
    EXPECT_NE(what.find(c.message), std::string::npos) << what;
    EXPECT_EQ(e.where().line, c.line);
    EXPECT_EQ(e.where().key_path, c.key_path);
  }
}

INSTANTIATE_TEST_SUITE_P(
    Fixtures, BadWorld,
    ::testing::Values(BadCase{"bad_unknown_key.yaml", 15, "obstacles[0].colour", "unknown key"},
                      BadCase{"bad_negative_size.yaml", 13, "obstacles[0].width_m", "must be in (0, 2000], got -1"},
                      BadCase{"bad_nan.yaml", 9, "obstacles[1].radius_m", "finite"},
                      BadCase{"bad_start_inside.yaml", 5, "start", "obstacle 'b1'"},
                      BadCase{"bad_goal_inside.yaml", 6, "goal", "inside obstacle 'c1'"},
                      BadCase{"bad_goal_outside.yaml", 6, "goal", "outside the bounds"},
                      BadCase{"bad_unknown_type.yaml", 9, "obstacles[1].type", "box, cylinder, hole, overhang"},
                      BadCase{"bad_duplicate_names.yaml", 9, "obstacles[1].name", "duplicate obstacle name 'b1'"},
                      BadCase{"bad_reversed_bounds.yaml", 5, "bounds.x_max_m", "must be > x_min_m"},
                      BadCase{"bad_string_number.yaml", 8, "obstacles[0].height_m", "expected a number, got 'tall'"},
                      BadCase{"bad_overhang_zmin.yaml", 9, "obstacles[1].z_min_m", "must be > 0"},
                      BadCase{"bad_box_zmin.yaml", 8, "obstacles[0].z_min_m", "must be in [0, 2000], got -"},
                      BadCase{"bad_latitude.yaml", 4, "origin.latitude_deg", "must be in [-90, 90]"},
                      BadCase{"bad_top_key.yaml", 7, "robot", "unknown key"},
                      BadCase{"bad_hole_depth.yaml", 8, "obstacles[0].depth_m", "must be in (0, 2000], got 0"},
                      BadCase{"bad_duplicate_key.yaml", 9, "obstacles[1].radius_m", "duplicate key"},
                      BadCase{"bad_hex_float.yaml", 9, "obstacles[1].radius_m", "must be a decimal number"},
                      BadCase{"bad_octal.yaml", 9, "obstacles[1].y_m", "must be a decimal number"},
                      BadCase{"bad_unclosed_quote.yaml", 2, "name", "quoted string is never closed"},
                      BadCase{"bad_tag.yaml", 9, "obstacles[1].x_m", "explicit YAML tags (!!float)"},
                      BadCase{"bad_huge_bounds.yaml", 3, "bounds.x_max_m", "world width (x_max_m - x_min_m) of 10005 m"},
                      BadCase{"bad_origin_height.yaml", 4, "origin.height_m", "must be in [-1000, 10000], got"},
                      BadCase{"bad_huge_obstacle.yaml", 8, "obstacles[0].length_m", "must be in (0, 2000], got 1e+12"}),
    [](const ::testing::TestParamInfo<BadCase>& info) {
      std::string n = info.param.file;
      n = n.substr(4, n.size() - 9);  // strip "bad_" and ".yaml"
      return n;
    });

TEST(BadWorldFixtures, EveryFixtureIsCovered) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(kData))
    if (e.path().filename().string().rfind("bad_", 0) == 0) ++n;
  EXPECT_EQ(n, 23);
}

}  // namespace
}  // namespace ibis::world
