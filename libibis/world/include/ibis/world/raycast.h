#pragma once
/// Exact 3D ray casting against the ground plane (with its holes) and every primitive.
/// The world's ObstacleGrid indexes the obstacles, so the cost of a ray grows with the obstacles
/// it passes, not with the obstacles in the world. A fan of rays from one origin (a scanner, a
/// radar) is cast in one call: the obstacles near the fan are found once and each is tested only
/// against the rays whose bearing can meet it.
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "ibis/core/geometry.h"
#include "ibis/world/obstacle_grid.h"
#include "ibis/world/world.h"

namespace ibis::world {

enum class HitKind : std::uint8_t { None, Ground, Hole, Box, Cylinder };

struct RayHit {
  double range_m{0.0};  ///< distance along the ray to the first surface; = max range when kind == None
  HitKind kind{HitKind::None};
  int index{-1};        ///< index into World::boxes / cylinders / holes; -1 for ground and none
  [[nodiscard]] bool hit() const { return kind != HitKind::None; }
};

/// Rays sharing one body-fixed origin whose horizontal bearings, in the given order, turn
/// counter-clockwise through less than 180 degrees (a planar scanner fan, a radar cone). Built
/// once; RayCaster::castFan takes the world-frame rays of any planar pose.
class RayFan {
 public:
  /// dirs_B: unit directions in the body frame; nullopt when the bearings do not turn
  /// counter-clockwise through less than 180 degrees or a ray is (nearly) vertical.
  [[nodiscard]] static std::optional<RayFan> make(const std::vector<Vec3>& dirs_B);
  [[nodiscard]] std::size_t size() const { return bearing_rad_.size(); }

 private:
  RayFan() = default;
  friend class RayCaster;
  std::vector<double> bearing_rad_;  ///< body-frame bearing of each ray relative to the first (0 .. < pi)
  double first_bearing_rad_{0.0};    ///< body-frame bearing of the first ray
};

class RayCaster {
 public:
  /// Keeps a reference to `world`: the world must outlive the caster. `cast` is const but uses a
  /// mutable visit stamp, so one caster must not be shared between threads (make one per thread).
  explicit RayCaster(const World& world, double cell_size_m = 2.0);
  /// Uses a shared grid (one per world, also used by a ContactChecker).
  explicit RayCaster(std::shared_ptr<const ObstacleGrid> grid);
  /// First surface along `ray` within [0, max_range_m].
  [[nodiscard]] RayHit cast(const Ray3& ray, double max_range_m) const;
  /// The same hits as cast() ray by ray (bit for bit), for rays[i] = the fan's ray i at a planar
  /// pose of yaw yaw_rad (all from one origin). hits is resized to the fan's size.
  void castFan(const RayFan& fan, double yaw_rad, const std::vector<Ray3>& rays, double max_range_m,
               std::vector<RayHit>& hits) const;
  [[nodiscard]] const World& world() const { return world_; }
  [[nodiscard]] const std::shared_ptr<const ObstacleGrid>& grid() const { return grid_; }

 private:
  // Precomputed primitives (world-frame z ranges, yaw cos/sin) so that cast() does no trig.
  struct BoxData {
    double cx, cy, c, s, hx, hy, z_lo, z_hi;
  };
  struct CylData {
    double cx, cy, r2, z_lo, z_hi;
  };
  struct HoleData {
    double cx, cy, c, s, hx, hy, z_floor;
  };
  [[nodiscard]] double intersectSolid(std::uint32_t id, const Ray3& ray) const;
  [[nodiscard]] double pitExit(const HoleData& h, const Ray3& ray) const;
  /// A hole (other than `exclude`) whose open volume contains (x, y, z), or -1.
  [[nodiscard]] int findHole(double x, double y, double z, int exclude) const;
  /// The ground or pit hit of `ray` (kind None beyond max range); t_end: where solids stop counting.
  [[nodiscard]] RayHit groundHit(const Ray3& ray, double max_range_m, double& t_end) const;
  /// Keeps solid `id` as the hit when it is nearer than best and not beyond t_end.
  void consider(std::uint32_t id, const Ray3& ray, double t_end, RayHit& best) const;
  [[nodiscard]] std::uint32_t nextMark() const;

  std::shared_ptr<const ObstacleGrid> grid_;
  const World& world_;
  const GridIndex& index_;
  // Solid ids as the grid's: boxes 0..nb-1, cylinders nb..nb+nc-1; holes indexed from 0.
  std::vector<BoxData> boxes_;
  std::vector<CylData> cyls_;
  std::vector<HoleData> holes_;
  std::vector<double> bound_radius_;  ///< per solid: radius of its vertical bounding cylinder
  std::uint32_t n_boxes_{0};
  mutable std::vector<std::uint32_t> stamp_;  ///< per-obstacle visit mark (not thread safe: one caster per thread)
  mutable std::uint32_t stamp_counter_{0};
  mutable std::vector<std::uint32_t> fan_ids_;  ///< castFan's candidate buffer
  mutable std::vector<double> fan_t_end_;
};

}  // namespace ibis::world
