// MRPT scenes: the .3Dscene file reads back as a COpenGLScene with every primitive, and the
// traceable scene's ray casts match hand-computed distances (this fixes the ray-pose convention
// the cross-check relies on).
#include <gtest/gtest.h>

#include "support/temp_dir.h"
#include <mrpt/io/CFileGZInputStream.h>
#include <mrpt/opengl/CCylinder.h>
#include <mrpt/opengl/COpenGLScene.h>
#include <mrpt/opengl/CPolyhedron.h>
#include <mrpt/opengl/CSetOfLines.h>
#include <mrpt/opengl/CSphere.h>
#include <mrpt/opengl/CTexturedPlane.h>
#include <mrpt/serialization/CArchive.h>

#include <cmath>
#include <filesystem>

#include "ibis/interop/scene.h"
#include "ibis/world/world.h"

namespace ibis::interop {
namespace {

world::World handWorld() {
  world::World w;
  w.bounds = {-5, 20, -5, 5};
  world::Box b;  // 45 deg yawed 2 x 1 box at (10, 0), 1 m tall
  b.name = "b";
  b.centre_m = {10.0, 0.0};
  b.size_m = {2.0, 1.0};
  b.yaw_rad = deg2rad(45.0);
  b.height_m = 1.0;
  w.boxes.push_back(b);
  world::Box o;  // overhang: 2 x 2 slab at (0, 3), z in [1.5, 1.7]
  o.name = "o";
  o.centre_m = {0.0, 3.0};
  o.size_m = {2.0, 2.0};
  o.z_min_m = 1.5;
  o.height_m = 0.2;
  w.boxes.push_back(o);
  world::Cylinder c;
  c.name = "c";
  c.centre_m = {5.0, -3.0};
  c.radius_m = 0.5;
  c.height_m = 2.0;
  w.cylinders.push_back(c);
  world::Hole h;
  h.name = "h";
  h.centre_m = {15.0, 3.0};
  w.holes.push_back(h);
  w.goal_m = {18.0, 0.0};
  return w;
}

Ray3 ray(const Vec3& o, const Vec3& d) { return {o, d.normalized()}; }

TEST(MrptScene, TraceRayMatchesHandGeometry) {
  const auto w = handWorld();
  const MrptSceneRayCaster mr(w);
  // ground from 0.5 m, 10 deg down, heading west (nothing there): h / sin(10 deg)
  EXPECT_NEAR(mr.cast(ray({0, 0, 0.5}, {-std::cos(deg2rad(10.0)), 0, -std::sin(deg2rad(10.0))}), 80.0),
              0.5 / std::sin(deg2rad(10.0)), 1e-6);
  // horizontal ray along y = 0 at z = 0.5 into the 45 deg box: W point (x, 0) has box coords
  // (c*(x-10), -s*(x-10)), c = s = 1/sqrt2; |local y| <= 0.5 binds first (|x-10| <= 0.5*sqrt2,
  // while |local x| <= 1 allows sqrt2), so the hit is at x = 10 - 0.5*sqrt2.
  EXPECT_NEAR(mr.cast(ray({0, 0, 0.5}, {1, 0, 0}), 80.0), 10.0 - 0.5 * std::sqrt(2.0), 1e-6);
  // cylinder side: from (0, -3, 1) along +x hits x = 4.5
  EXPECT_NEAR(mr.cast(ray({0, -3, 1.0}, {1, 0, 0}), 80.0), 4.5, 1e-5);
  // above the cylinder top (2 m) the ray passes
  EXPECT_NEAR(mr.cast(ray({0, -3, 2.1}, {1, 0, 0}), 80.0), 80.0, 1e-9);
  // straight up under the overhang hits its bottom at 1.5 m
  EXPECT_NEAR(mr.cast(ray({0, 3, 0.2}, {0, 0, 1}), 80.0), 1.3, 1e-6);
  // 30 deg up from (-2.5, 3, 0.5) heading +x: z(t) = 0.5 + t/2 reaches 1.5 at t = 2, x = -0.77
  // (under the slab; at its edge x = -1, t = 1.73, the ray is still below it at z = 1.37)
  EXPECT_NEAR(mr.cast(ray({-2.5, 3, 0.5}, {std::cos(deg2rad(30.0)), 0, std::sin(deg2rad(30.0))}), 80.0), 2.0, 1e-6);
  // max range cut: the box at ~9.29 m is beyond 5 m
  EXPECT_DOUBLE_EQ(mr.cast(ray({0, 0, 0.5}, {1, 0, 0}), 5.0), 5.0);
  // the ground continues beyond the bounds (as world::RayCaster's): from x = 19 heading +x, 2 deg down
  EXPECT_NEAR(mr.cast(ray({19, 0, 0.5}, {std::cos(deg2rad(2.0)), 0, -std::sin(deg2rad(2.0))}), 80.0),
              0.5 / std::sin(deg2rad(2.0)), 1e-5);
}

TEST(MrptScene, SavedSceneReadsBackWithAllPrimitives) {
  const auto w = handWorld();
  const test::TempDir tmp;
  const auto path = tmp.file("scene.3Dscene");
  saveMrptScene(w, path);
  ASSERT_TRUE(std::filesystem::exists(path));
  ::mrpt::opengl::COpenGLScene scene;
  {
    ::mrpt::io::CFileGZInputStream in(path);
    auto arch = ::mrpt::serialization::archiveFrom(in);
    arch >> scene;
  }
  auto count = [&](auto tag) {
    using T = typename decltype(tag)::type;
    int n = 0;
    for (const auto& o : *scene.getViewport()) n += std::dynamic_pointer_cast<T>(o) ? 1 : 0;
    return n;
  };
  struct Poly { using type = ::mrpt::opengl::CPolyhedron; };
  struct Cyl { using type = ::mrpt::opengl::CCylinder; };
  struct Lines { using type = ::mrpt::opengl::CSetOfLines; };
  struct Plane { using type = ::mrpt::opengl::CTexturedPlane; };
  struct Sphere { using type = ::mrpt::opengl::CSphere; };
  EXPECT_EQ(count(Poly{}), 3);   // 2 boxes + 1 pit
  EXPECT_EQ(count(Cyl{}), 1);
  EXPECT_EQ(count(Lines{}), 1);  // hole outline
  EXPECT_EQ(count(Plane{}), 1);
  EXPECT_EQ(count(Sphere{}), 2);  // start, goal
  const auto pit = scene.getByName("h");
  ASSERT_TRUE(pit);
  EXPECT_NEAR(pit->getPoseZ(), -0.5, 1e-9);  // the pit goes down by depth_m
  const auto box = scene.getByName("b");
  ASSERT_TRUE(box);
  EXPECT_NEAR(box->getPose().yaw, deg2rad(45.0), 1e-6);  // serialized as float
  std::filesystem::remove(path);
}

TEST(MrptScene, UnwritablePathThrows) {
  EXPECT_THROW(saveMrptScene(handWorld(), "/nonexistent_dir_ibis/x.3Dscene"), std::runtime_error);
}

}  // namespace
}  // namespace ibis::interop
