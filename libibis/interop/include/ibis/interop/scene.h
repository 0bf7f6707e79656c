#pragma once
/// MRPT 3D scenes of a world: a `.3Dscene` file for viewing (SceneViewer3D) and a traceable
/// scene used as an independent oracle for world::RayCaster in the tests.
/// Namespace note: the glue lives in ibis::interop, not ibis::mrpt, so that code inside
/// namespace ibis can keep writing `mrpt::...` without it being shadowed.
#include <memory>
#include <string>

#include "ibis/core/geometry.h"

namespace mrpt::opengl {
class COpenGLScene;
}

namespace ibis::world {
struct World;
}

namespace ibis::interop {

/// Builds the visual scene: ground grid and textured plane over the bounds, boxes and overhangs
/// as yawed CPolyhedron prisms, cylinders as CCylinder, holes as dark pits below the ground with
/// a yellow CSetOfLines outline on the ground, start (green) and goal (red) markers.
[[nodiscard]] std::shared_ptr<mrpt::opengl::COpenGLScene> buildMrptScene(const world::World& world);

/// Writes buildMrptScene(world) as a gz-compressed serialized COpenGLScene (the `.3Dscene` format
/// SceneViewer3D opens), atomically: io::OutputError when the file cannot be written.
void saveMrptScene(const world::World& world, const std::string& path);

/// Ray casting through MRPT's COpenGLScene::traceRay on a scene made of traceable primitives
/// only (CPolyhedron boxes, CCylinder, CTexturedPlane ground over the bounds; CBox::traceRay
/// throws). An independent oracle for world::RayCaster.
/// Limitation: holes are NOT modelled (the ground is one plane), so only compare on hole-free
/// worlds. The ground plane extends 10 km past the bounds (world::RayCaster's is infinite).
class MrptSceneRayCaster {
 public:
  explicit MrptSceneRayCaster(const world::World& world);
  ~MrptSceneRayCaster();
  MrptSceneRayCaster(const MrptSceneRayCaster&) = delete;
  MrptSceneRayCaster& operator=(const MrptSceneRayCaster&) = delete;
  /// Distance along the ray to the first surface, or max_range_m when nothing is hit within it.
  [[nodiscard]] double cast(const Ray3& ray, double max_range_m) const;

 private:
  std::shared_ptr<mrpt::opengl::COpenGLScene> scene_;
};

}  // namespace ibis::interop
