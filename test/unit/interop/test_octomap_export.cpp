// OctoMap export: the .bt file reads back through octomap's own reader and octomap-tools, with
// voxels occupied exactly where a primitive contains the voxel centre.
#include <gtest/gtest.h>

#include "support/temp_dir.h"
#include <octomap/OcTree.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <memory>

#include "ibis/interop/octomap_export.h"
#include "ibis/world/world.h"

namespace ibis::interop {
namespace {

world::World handWorld() {
  world::World w;
  w.bounds = {-4, 4, -4, 4};
  world::Box b;  // 2 x 0.6 box yawed 30 deg at (1, 1), 1 m tall
  b.centre_m = {1.0, 1.0};
  b.size_m = {2.0, 0.6};
  b.yaw_rad = deg2rad(30.0);
  b.height_m = 1.0;
  w.boxes.push_back(b);
  world::Box o;  // overhang over (-2, -2): z in [1.2, 1.5]
  o.centre_m = {-2.0, -2.0};
  o.size_m = {1.0, 1.0};
  o.z_min_m = 1.2;
  o.height_m = 0.3;
  w.boxes.push_back(o);
  world::Cylinder c;
  c.centre_m = {-2.0, 2.0};
  c.radius_m = 0.5;
  c.height_m = 0.8;
  w.cylinders.push_back(c);
  world::Hole h;
  h.centre_m = {2.5, -2.5};
  h.size_m = {1.0, 1.0};
  h.depth_m = 0.4;
  w.holes.push_back(h);
  return w;
}


// 1 = occupied, 0 = known free, -1 = unknown (no node)
int state(octomap::OcTree& t, double x, double y, double z) {
  const auto* n = t.search(x, y, z);
  if (!n) return -1;
  return t.isNodeOccupied(n) ? 1 : 0;
}

TEST(OctomapExport, ObstaclesOnlyReadsBack) {
  const test::TempDir tmp;
  const auto path = tmp.file("ibis_test_world.bt");
  const auto stats = exportOctomap(handWorld(), path, 0.1, false);
  EXPECT_GT(stats.occupied_voxels, 0u);
  auto tree = std::make_unique<octomap::OcTree>(path);  // readBinary
  ASSERT_NEAR(tree->getResolution(), 0.1, 1e-12);
  // box: its centre, and a point 0.9 m along its own x axis (inside: half length 1.0)
  EXPECT_EQ(state(*tree, 1.0, 1.0, 0.5), 1);
  EXPECT_EQ(state(*tree, 1.0 + 0.9 * std::cos(deg2rad(30.0)), 1.0 + 0.9 * std::sin(deg2rad(30.0)), 0.5), 1);
  // inside the box's axis-aligned bounding box but outside the rotated box: 0.9 m along its y axis
  EXPECT_NE(state(*tree, 1.0 - 0.9 * std::sin(deg2rad(30.0)), 1.0 + 0.9 * std::cos(deg2rad(30.0)), 0.5), 1);
  // above the box top
  EXPECT_NE(state(*tree, 1.0, 1.0, 1.25), 1);
  // overhang: occupied in its slab, free below it (the robot passes under)
  EXPECT_EQ(state(*tree, -2.0, -2.0, 1.35), 1);
  EXPECT_NE(state(*tree, -2.0, -2.0, 0.6), 1);
  // cylinder: inside the radius, not at 0.6 m from the axis
  EXPECT_EQ(state(*tree, -2.0 + 0.35, 2.0, 0.4), 1);
  EXPECT_NE(state(*tree, -2.0 + 0.6, 2.0, 0.4), 1);
  // free space and the ground are not occupied without include_ground
  EXPECT_NE(state(*tree, 0.0, -3.0, 0.5), 1);
  EXPECT_NE(state(*tree, 0.0, -3.0, -0.05), 1);
  // every occupied leaf's centre lies inside a primitive (no spill from drift)
  for (auto it = tree->begin_leafs(); it != tree->end_leafs(); ++it) {
    if (!tree->isNodeOccupied(*it) || it.getSize() > 0.1 + 1e-9) continue;
    const double x = it.getX(), y = it.getY(), z = it.getZ();
    const bool in_cyl = std::hypot(x + 2.0, y - 2.0) <= 0.5 && z <= 0.8 && z >= 0.0;
    const bool in_ovh = std::abs(x + 2.0) <= 0.5 && std::abs(y + 2.0) <= 0.5 && z >= 1.2 && z <= 1.5;
    const double c = std::cos(deg2rad(30.0)), s = std::sin(deg2rad(30.0));
    const double lx = c * (x - 1.0) + s * (y - 1.0), ly = -s * (x - 1.0) + c * (y - 1.0);
    const bool in_box = std::abs(lx) <= 1.0 && std::abs(ly) <= 0.3 && z >= 0.0 && z <= 1.0;
    EXPECT_TRUE(in_cyl || in_ovh || in_box) << x << " " << y << " " << z;
  }
  std::filesystem::remove(path);
}

TEST(OctomapExport, GroundLayerHasTheHolesCutOut) {
  const test::TempDir tmp;
  const auto path = tmp.file("ibis_test_world_ground.bt");
  (void)exportOctomap(handWorld(), path, 0.1, true);
  octomap::OcTree tree(path);
  EXPECT_EQ(state(tree, 0.0, -3.0, -0.05), 1);   // ground voxel just below z = 0
  EXPECT_EQ(state(tree, 3.95, 3.95, -0.05), 1);  // at the bounds' corner
  EXPECT_NE(state(tree, 2.5, -2.5, -0.05), 1);   // over the hole: no ground
  EXPECT_NE(state(tree, 2.05, -2.05, -0.05), 1); // inside the hole near its corner
  EXPECT_EQ(state(tree, 2.5, -2.5, -0.45), 1);   // the pit floor, just below -depth
  EXPECT_EQ(state(tree, 1.95, -2.5, -0.05), 1);  // just outside the hole
  EXPECT_NE(state(tree, 0.0, -3.0, 0.05), 1);    // nothing above the ground
  std::filesystem::remove(path);
}

TEST(OctomapExport, OctomapToolsOpenTheFile) {
  const test::TempDir tmp;
  const char* tool = "/usr/bin/convert_octree";
  if (!std::filesystem::exists(tool)) GTEST_SKIP() << "octomap-tools not installed";
  const auto bt = tmp.file("ibis_test_tools.bt"), ot = tmp.file("ibis_test_tools.ot");
  (void)exportOctomap(handWorld(), bt, 0.1, true);
  const std::string cmd = std::string(tool) + " " + bt + " " + ot + " > /dev/null 2>&1";
  EXPECT_EQ(std::system(cmd.c_str()), 0);
  EXPECT_TRUE(std::filesystem::exists(ot));
  EXPECT_GT(std::filesystem::file_size(ot), 0u);
  std::filesystem::remove(bt);
  std::filesystem::remove(ot);
}

TEST(OctomapExport, BadResolutionAndPathThrow) {
  const test::TempDir tmp;
  EXPECT_THROW((void)exportOctomap(handWorld(), tmp.file("x.bt"), 0.0), std::invalid_argument);
  EXPECT_THROW((void)exportOctomap(handWorld(), "/nonexistent_dir_ibis/x.bt", 0.1), std::runtime_error);
}

}  // namespace
}  // namespace ibis::interop
