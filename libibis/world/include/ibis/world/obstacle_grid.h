#pragma once
/// The obstacle grid of a world: its boxes, cylinders and holes in one GridIndex, built once and
/// shared by the ray caster and the contact checker (which keep only their own visit marks).
/// Ids: boxes 0..nb-1, cylinders nb..nb+nc-1, holes nb+nc..; layer 0 holds the solids (boxes and
/// cylinders), layer 1 the holes. Each obstacle is gridded by its 2D bounding box.
#include <cstdint>
#include <memory>

#include "ibis/world/grid_index.h"
#include "ibis/world/world.h"

namespace ibis::world {

class ObstacleGrid {
 public:
  enum class Kind : std::uint8_t { Box = 1, Cylinder = 2, Hole = 3 };  ///< as Contact::kind
  static constexpr int kSolids = 0, kHoles = 1;                         ///< layers

  /// Keeps a reference to `world`, which must outlive the grid and not change.
  explicit ObstacleGrid(const World& world, double cell_size_m = 2.0);

  [[nodiscard]] const World& world() const { return world_; }
  [[nodiscard]] const GridIndex& index() const { return index_; }
  [[nodiscard]] std::uint32_t boxes() const { return nb_; }
  [[nodiscard]] std::uint32_t cylinders() const { return nc_; }
  [[nodiscard]] std::uint32_t size() const { return static_cast<std::uint32_t>(index_.itemCount()); }
  [[nodiscard]] Kind kind(std::uint32_t id) const {
    return id < nb_ ? Kind::Box : id < nb_ + nc_ ? Kind::Cylinder : Kind::Hole;
  }
  /// Index into World::boxes / cylinders / holes.
  [[nodiscard]] std::uint32_t indexOf(std::uint32_t id) const {
    return id < nb_ ? id : id < nb_ + nc_ ? id - nb_ : id - nb_ - nc_;
  }

 private:
  const World& world_;
  std::uint32_t nb_{0}, nc_{0};
  GridIndex index_;
};

/// A grid for `world` to share between a RayCaster and a ContactChecker.
[[nodiscard]] std::shared_ptr<const ObstacleGrid> makeObstacleGrid(const World& world, double cell_size_m = 2.0);

}  // namespace ibis::world
