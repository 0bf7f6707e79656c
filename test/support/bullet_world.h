#pragma once
/// A Bullet collision world (btCollisionWorld) mirroring an ibis world: ground plane, boxes and
/// overhangs as btBoxShape, cylinders as btCylinderShapeZ, all with zero collision margin.
/// An independent oracle and speed baseline for world::RayCaster and world::ContactChecker.
/// Limitation: holes are NOT modelled (the ground is one plane); compare on hole-free worlds only.
#include <memory>

#include "ibis/core/geometry.h"
#include "ibis/world/contact.h"

namespace ibis::world {
struct World;
}

namespace ibis::testing {

class BulletWorld {
 public:
  /// with_ground: include the infinite ground plane (rays); leave it out for footprint contact
  /// tests, where the body rests on it.
  explicit BulletWorld(const world::World& world, bool with_ground = true);
  ~BulletWorld();
  BulletWorld(const BulletWorld&) = delete;
  BulletWorld& operator=(const BulletWorld&) = delete;

  /// Distance along the ray to the first surface (rayTest, closest hit), or max_range_m.
  /// Approximate: Bullet casts rays at convex shapes with an iterative GJK convex cast, which was
  /// measured off by up to centimetres on cylinders and box edges (with outliers). A speed
  /// baseline, not an accuracy oracle (MrptSceneRayCaster is the exact one).
  [[nodiscard]] double cast(const Ray3& ray, double max_range_m) const;
  /// True when the footprint box (height [0, fp.height_m] above ground) at X_WB touches or
  /// penetrates any obstacle (contactTest, distance <= 0).
  [[nodiscard]] bool inContact(const Pose2& X_WB, const Footprint& fp) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ibis::testing
