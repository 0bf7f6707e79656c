#include "ibis/world/obstacle_grid.h"

#include "geom2d.h"
#include "ibis/core/error.h"

namespace ibis::world {
namespace {

Aabb rectBox(double cx, double cy, double yaw_rad, const Vec2& size_m) {
  double ex, ey;
  detail::rectAabbHalf(detail::makeRect(cx, cy, yaw_rad, size_m.x(), size_m.y()), ex, ey);
  return {cx - ex, cx + ex, cy - ey, cy + ey};
}

GridIndex buildIndex(const World& w, double cell_size_m) {
  IBIS_CHECK(w.obstacleCount() < (1u << 31), "too many obstacles");
  std::vector<Aabb> boxes;
  std::vector<std::uint8_t> layer;
  boxes.reserve(w.obstacleCount());
  for (const Box& b : w.boxes) boxes.push_back(rectBox(b.centre_m.x(), b.centre_m.y(), b.yaw_rad, b.size_m));
  for (const Cylinder& c : w.cylinders) {
    const double x = c.centre_m.x(), y = c.centre_m.y(), r = c.radius_m;
    boxes.push_back({x - r, x + r, y - r, y + r});
  }
  layer.assign(boxes.size(), ObstacleGrid::kSolids);
  for (const Hole& h : w.holes) {
    boxes.push_back(rectBox(h.centre_m.x(), h.centre_m.y(), h.yaw_rad, h.size_m));
    layer.push_back(ObstacleGrid::kHoles);
  }
  return GridIndex(w.bounds, cell_size_m, boxes, layer);
}

}  // namespace

ObstacleGrid::ObstacleGrid(const World& world, double cell_size_m)
    : world_(world),
      nb_(static_cast<std::uint32_t>(world.boxes.size())),
      nc_(static_cast<std::uint32_t>(world.cylinders.size())),
      index_(buildIndex(world, cell_size_m)) {}

std::shared_ptr<const ObstacleGrid> makeObstacleGrid(const World& world, double cell_size_m) {
  return std::make_shared<const ObstacleGrid>(world, cell_size_m);
}

}  // namespace ibis::world
