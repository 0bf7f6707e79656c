// Bullet mirror of an ibis world (collision only; see bullet_world.h).
#include "support/bullet_world.h"

#include <btBulletCollisionCommon.h>

#include <algorithm>
#include <vector>

#include "ibis/world/world.h"

namespace ibis::testing {
namespace {

btTransform poseOf(double x, double y, double z, double yaw_rad) {
  btTransform T;
  T.setIdentity();
  T.setOrigin(btVector3(x, y, z));
  btQuaternion q;
  q.setRotation(btVector3(0, 0, 1), yaw_rad);
  T.setRotation(q);
  return T;
}

struct AnyContact : btCollisionWorld::ContactResultCallback {
  btScalar addSingleResult(btManifoldPoint& cp, const btCollisionObjectWrapper*, int, int,
                           const btCollisionObjectWrapper*, int, int) override {
    if (cp.getDistance() <= 0) any = true;
    return 0;
  }
  bool any{false};
};

}  // namespace

struct BulletWorld::Impl {
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btCollisionWorld world{&dispatcher, &broadphase, &config};
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btCollisionObject>> objects;
  // the footprint probe, reshaped per query
  mutable std::unique_ptr<btBoxShape> probe_shape;
  mutable btCollisionObject probe;

  void add(btCollisionShape* s, const btTransform& T, int id) {
    s->setMargin(0.0);  // exact geometry: Bullet's default 4 cm margin rounds edges
    shapes.emplace_back(s);
    auto o = std::make_unique<btCollisionObject>();
    o->setCollisionShape(s);
    o->setWorldTransform(T);
    o->setUserIndex(id);
    world.addCollisionObject(o.get());
    objects.push_back(std::move(o));
  }

  void placeProbe(const Pose2& X_WB, const Footprint& fp) const {
    const btVector3 half(0.5 * fp.length_m, 0.5 * fp.width_m, 0.5 * fp.height_m);
    if (!probe_shape || !(probe_shape->getHalfExtentsWithMargin() == half)) {
      probe_shape = std::make_unique<btBoxShape>(half);
      probe_shape->setMargin(0.0);
      probe.setCollisionShape(probe_shape.get());
    }
    const Vec2 c = X_WB.transformPoint({fp.x_offset_m, 0.0});
    probe.setWorldTransform(poseOf(c.x(), c.y(), ground_z + 0.5 * fp.height_m, X_WB.yaw_rad));
  }
  double ground_z{0.0};
};

BulletWorld::BulletWorld(const world::World& w, bool with_ground) : impl_(std::make_unique<Impl>()) {
  impl_->ground_z = w.ground_z_m;
  int id = 0;
  if (with_ground) impl_->add(new btStaticPlaneShape(btVector3(0, 0, 1), w.ground_z_m), poseOf(0, 0, 0, 0), id);
  ++id;
  for (const auto& b : w.boxes) {  // btBoxShape takes half extents
    impl_->add(new btBoxShape(btVector3(0.5 * b.size_m.x(), 0.5 * b.size_m.y(), 0.5 * b.height_m)),
               poseOf(b.centre_m.x(), b.centre_m.y(), w.ground_z_m + b.z_min_m + 0.5 * b.height_m, b.yaw_rad), id++);
  }
  for (const auto& c : w.cylinders) {
    impl_->add(new btCylinderShapeZ(btVector3(c.radius_m, c.radius_m, 0.5 * c.height_m)),
               poseOf(c.centre_m.x(), c.centre_m.y(), w.ground_z_m + c.z_min_m + 0.5 * c.height_m, 0.0), id++);
  }
  impl_->world.updateAabbs();
}

BulletWorld::~BulletWorld() = default;

double BulletWorld::cast(const Ray3& ray, double max_range_m) const {
  const btVector3 from(ray.origin_W.x(), ray.origin_W.y(), ray.origin_W.z());
  const Vec3 e = ray.origin_W + max_range_m * ray.dir_W.normalized();
  const btVector3 to(e.x(), e.y(), e.z());
  btCollisionWorld::ClosestRayResultCallback cb(from, to);
  impl_->world.rayTest(from, to, cb);
  return cb.hasHit() ? cb.m_closestHitFraction * max_range_m : max_range_m;
}

bool BulletWorld::inContact(const Pose2& X_WB, const Footprint& fp) const {
  impl_->placeProbe(X_WB, fp);
  AnyContact cb;
  impl_->world.contactTest(&impl_->probe, cb);
  return cb.any;
}

}  // namespace ibis::testing
