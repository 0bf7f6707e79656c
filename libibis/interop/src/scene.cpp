// MRPT opengl scenes of an ibis world: visual (.3Dscene) and traceable (ray-casting oracle).
#include "ibis/interop/scene.h"

#include <mrpt/io/CFileGZOutputStream.h>
#include <mrpt/opengl/CCylinder.h>
#include <mrpt/opengl/CGridPlaneXY.h>
#include <mrpt/opengl/COpenGLScene.h>
#include <mrpt/opengl/CPolyhedron.h>
#include <mrpt/opengl/CSetOfLines.h>
#include <mrpt/opengl/CSphere.h>
#include <mrpt/opengl/CTexturedPlane.h>
#include <mrpt/poses/CPose3D.h>
#include <mrpt/serialization/CArchive.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include "ibis/io/files.h"
#include "ibis/world/world.h"

namespace ibis::interop {
namespace {

namespace gl = ::mrpt::opengl;
using ::mrpt::poses::CPose3D;

// A vertical prism of the rectangle (size, yaw) centred at `centre`, spanning [z0, z1].
gl::CPolyhedron::Ptr orientedPrism(const Vec2& centre, const Vec2& size, double yaw_rad, double z0, double z1) {
  auto p = gl::CPolyhedron::CreateCubicPrism(-0.5 * size.x(), 0.5 * size.x(), -0.5 * size.y(), 0.5 * size.y(), 0.0,
                                             z1 - z0);
  p->setPose(CPose3D(centre.x(), centre.y(), z0, yaw_rad, 0.0, 0.0));
  return p;
}

gl::CCylinder::Ptr cylinder(const world::Cylinder& c, double ground_z_m) {
  // 64 slices only matter for drawing: traceRay is analytic for CCylinder.
  auto cy = gl::CCylinder::Create(static_cast<float>(c.radius_m), static_cast<float>(c.radius_m),
                                  static_cast<float>(c.height_m), 64);
  cy->setLocation(c.centre_m.x(), c.centre_m.y(), ground_z_m + c.z_min_m);
  return cy;
}

gl::CTexturedPlane::Ptr groundPlane(const world::World& w, double margin_m) {
  const auto& b = w.bounds;
  auto g = gl::CTexturedPlane::Create(static_cast<float>(b.x_min_m - margin_m), static_cast<float>(b.x_max_m + margin_m),
                                      static_cast<float>(b.y_min_m - margin_m), static_cast<float>(b.y_max_m + margin_m));
  g->setLocation(0.0, 0.0, w.ground_z_m);
  return g;
}

std::array<Vec2, 4> rectangleCorners(const Vec2& centre, const Vec2& size, double yaw_rad) {
  const Pose2 X{centre.x(), centre.y(), yaw_rad};
  const double hx = 0.5 * size.x(), hy = 0.5 * size.y();
  return {X.transformPoint({-hx, -hy}), X.transformPoint({hx, -hy}), X.transformPoint({hx, hy}),
          X.transformPoint({-hx, hy})};
}

}  // namespace

std::shared_ptr<mrpt::opengl::COpenGLScene> buildMrptScene(const world::World& w) {
  auto scene = gl::COpenGLScene::Create();
  const auto& b = w.bounds;

  auto ground = groundPlane(w, 0.0);
  ground->setColor_u8(150, 140, 110);
  scene->insert(ground);
  // 1 m grid just above the ground so it is not z-fighting the plane
  auto grid = gl::CGridPlaneXY::Create(static_cast<float>(b.x_min_m), static_cast<float>(b.x_max_m),
                                       static_cast<float>(b.y_min_m), static_cast<float>(b.y_max_m),
                                       static_cast<float>(w.ground_z_m + 0.002), 1.0f);
  grid->setColor_u8(90, 90, 90);
  scene->insert(grid);

  for (const auto& box : w.boxes) {
    const double z0 = w.ground_z_m + box.z_min_m;
    auto p = orientedPrism(box.centre_m, box.size_m, box.yaw_rad, z0, z0 + box.height_m);
    p->setName(box.name);
    if (box.z_min_m > 0.0)
      p->setColor_u8(200, 120, 40);  // overhang
    else
      p->setColor_u8(70, 110, 200);
    scene->insert(p);
  }
  for (const auto& c : w.cylinders) {
    auto cy = cylinder(c, w.ground_z_m);
    cy->setName(c.name);
    cy->setColor_u8(60, 170, 80);
    scene->insert(cy);
  }
  for (const auto& h : w.holes) {
    // A dark pit whose top face sits 5 mm above the ground plane, so it shows over it.
    auto pit = orientedPrism(h.centre_m, h.size_m, h.yaw_rad, w.ground_z_m - h.depth_m, w.ground_z_m + 0.005);
    pit->setName(h.name);
    pit->setColor_u8(25, 20, 15);
    scene->insert(pit);
    auto outline = gl::CSetOfLines::Create();
    const auto c = rectangleCorners(h.centre_m, h.size_m, h.yaw_rad);
    const double z = w.ground_z_m + 0.01;
    for (int i = 0; i < 4; ++i) {
      const auto& p0 = c[i];
      const auto& p1 = c[(i + 1) % 4];
      outline->appendLine(p0.x(), p0.y(), z, p1.x(), p1.y(), z);
    }
    outline->setLineWidth(3.0f);
    outline->setColor_u8(240, 220, 0);
    outline->setName(h.name + "_outline");
    scene->insert(outline);
  }
  auto start = gl::CSphere::Create(0.3f);
  start->setLocation(w.start.x_m, w.start.y_m, w.ground_z_m + 0.3);
  start->setColor_u8(0, 200, 0);
  start->setName("start");
  scene->insert(start);
  auto goal = gl::CSphere::Create(0.3f);
  goal->setLocation(w.goal_m.x(), w.goal_m.y(), w.ground_z_m + 0.3);
  goal->setColor_u8(220, 0, 0);
  goal->setName("goal");
  scene->insert(goal);
  return scene;
}

void saveMrptScene(const world::World& w, const std::string& path) {
  const auto scene = buildMrptScene(w);
  io::AtomicPath file(path);
  {
    ::mrpt::io::CFileGZOutputStream out;
    if (!out.open(file.tmpPath())) throw io::OutputError(path, "cannot open a temporary file beside it");
    auto arch = ::mrpt::serialization::archiveFrom(out);
    try {
      arch << *scene;
    } catch (const std::exception& e) {  // MRPT throws a plain exception when the stream refuses bytes
      throw io::OutputError(path, std::string("write failed (disk full?): ") + e.what());
    }
  }
  io::checkGzipFile(file.tmpPath(), path);
  file.commit();
}

MrptSceneRayCaster::MrptSceneRayCaster(const world::World& w) : scene_(gl::COpenGLScene::Create()) {
  // Only primitives whose traceRay is implemented (CBox::traceRay throws, docs/library-notes.md#traceray).
  // world::RayCaster's ground is the infinite plane: extend ours far past any sensor range.
  scene_->insert(groundPlane(w, 1.0e4));
  for (const auto& box : w.boxes) {
    const double z0 = w.ground_z_m + box.z_min_m;
    scene_->insert(orientedPrism(box.centre_m, box.size_m, box.yaw_rad, z0, z0 + box.height_m));
  }
  for (const auto& c : w.cylinders) scene_->insert(cylinder(c, w.ground_z_m));
  // CPolyhedron/CTexturedPlane build their polygon caches lazily: do it now, once.
  double d = 0.0;
  (void)scene_->traceRay(CPose3D(0, 0, w.ground_z_m + 1.0, 0, 0.5, 0), d);
}

MrptSceneRayCaster::~MrptSceneRayCaster() = default;

double MrptSceneRayCaster::cast(const Ray3& ray, double max_range_m) const {
  const Vec3 d = ray.dir_W.normalized();
  // traceRay measures along the pose's +x axis: (cos p cos y, cos p sin y, -sin p) for
  // CPose3D(x, y, z, yaw, pitch, 0), so pitch = -asin(dz).
  const double yaw = std::atan2(d.y(), d.x());
  const double pitch = -std::asin(std::clamp(d.z(), -1.0, 1.0));
  double dist = 0.0;
  const CPose3D pose(ray.origin_W.x(), ray.origin_W.y(), ray.origin_W.z(), yaw, pitch, 0.0);
  if (!scene_->traceRay(pose, dist) || !(dist <= max_range_m) || dist < 0.0) return max_range_m;
  return dist;
}

}  // namespace ibis::interop
