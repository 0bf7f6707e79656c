#pragma once
/// Exact 3D ray casting against the ground plane (with its holes) and every primitive.
/// A uniform 2D grid over the world bounds indexes the obstacles, so the cost of a ray grows
/// with the obstacles it passes, not with the obstacles in the world.
#include <cstdint>
#include <vector>

#include "ibis/core/geometry.h"
#include "ibis/world/world.h"

namespace ibis::world {

enum class HitKind : std::uint8_t { None, Ground, Hole, Box, Cylinder };

struct RayHit {
  double range_m{0.0};  ///< distance along the ray to the first surface; = max range when kind == None
  HitKind kind{HitKind::None};
  int index{-1};        ///< index into World::boxes / cylinders / holes; -1 for ground and none
  [[nodiscard]] bool hit() const { return kind != HitKind::None; }
};

class RayCaster {
 public:
  /// Keeps a reference to `world`: the world must outlive the caster. `cast` is const but uses a
  /// mutable visit stamp, so one caster must not be shared between threads (make one per thread).
  explicit RayCaster(const World& world, double cell_size_m = 2.0);
  /// First surface along `ray` within [0, max_range_m].
  [[nodiscard]] RayHit cast(const Ray3& ray, double max_range_m) const;
  [[nodiscard]] const World& world() const { return world_; }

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

  const World& world_;
  double cell_size_m_;
  double inv_cell_{0.5};
  int nx_{0}, ny_{0};
  double x0_{0.0}, y0_{0.0};
  // Solid obstacle ids: boxes are 0..nb-1, cylinders nb..nb+nc-1 (one flat id space for the stamp).
  // cells_[iy * nx_ + ix] lists the solids whose 2D bounding box covers that cell while building; it
  // is then flattened into cell_begin_/cell_items_ (CSR) for cache-friendly traversal and cleared. Holes have their own CSR lists
  // (only needed at the ground hit point).
  std::vector<std::vector<std::uint32_t>> cells_;
  std::vector<std::uint32_t> cell_begin_, cell_items_;
  std::vector<std::uint32_t> hole_begin_, hole_items_;
  std::vector<std::uint32_t> outside_;        ///< solids extending beyond the bounds (always tested)
  std::vector<std::uint32_t> outside_holes_;  ///< holes extending beyond the bounds (always tested)
  std::vector<BoxData> boxes_;
  std::vector<CylData> cyls_;
  std::vector<HoleData> holes_;
  std::uint32_t n_boxes_{0};
  mutable std::vector<std::uint32_t> stamp_;  ///< per-obstacle visit mark (not thread safe: one caster per thread)
  mutable std::uint32_t stamp_counter_{0};
  friend class ContactChecker;
};

}  // namespace ibis::world
