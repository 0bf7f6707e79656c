#include "ibis/world/grid_index.h"

#include "ibis/core/error.h"

namespace ibis::world {

GridIndex::GridIndex(const Bounds& area, double cell_size_m, const std::vector<Aabb>& boxes,
                     const std::vector<std::uint8_t>& layer)
    : cell_m_(cell_size_m), n_items_(boxes.size()) {
  IBIS_CHECK(cell_size_m > 0.0 && std::isfinite(cell_size_m), "cell size must be positive");
  IBIS_CHECK(area.x_max_m > area.x_min_m && area.y_max_m > area.y_min_m, "grid area is empty");
  IBIS_CHECK(layer.empty() || layer.size() == boxes.size(), "one layer per item");
  inv_cell_ = 1.0 / cell_size_m;
  x0_ = area.x_min_m;
  y0_ = area.y_min_m;
  nx_ = std::max(1, static_cast<int>(std::ceil((area.x_max_m - area.x_min_m) * inv_cell_)));
  ny_ = std::max(1, static_cast<int>(std::ceil((area.y_max_m - area.y_min_m) * inv_cell_)));
  IBIS_CHECK(static_cast<double>(nx_) * ny_ <= 16.0e6, "grid too fine for its area");
  const std::size_t n_cells = static_cast<std::size_t>(nx_) * ny_;

  // Two passes over the items: count per (cell, layer) slot, then fill (counting sort).
  auto forEachSlot = [&](auto&& f) {
    for (std::uint32_t i = 0; i < boxes.size(); ++i) {
      const Aabb& b = boxes[i];
      const int l = layer.empty() ? 0 : layer[i];
      if (b.x_min_m < area.x_min_m || b.x_max_m > area.x_max_m || b.y_min_m < area.y_min_m ||
          b.y_max_m > area.y_max_m) {
        f(i, l, static_cast<std::size_t>(-1));
        continue;
      }
      forCellsInBox(b.x_min_m, b.x_max_m, b.y_min_m, b.y_max_m,
                    [&](std::size_t cell) { f(i, l, kLayers * cell + l); });
    }
  };
  offsets_.assign(kLayers * n_cells + 1, 0);
  forEachSlot([&](std::uint32_t, int, std::size_t slot) {
    if (slot != static_cast<std::size_t>(-1)) ++offsets_[slot + 1];
  });
  for (std::size_t s = 1; s < offsets_.size(); ++s) offsets_[s] += offsets_[s - 1];
  items_.resize(offsets_.back());
  std::vector<std::uint32_t> fill(offsets_.begin(), offsets_.end() - 1);
  forEachSlot([&](std::uint32_t id, int l, std::size_t slot) {
    if (slot == static_cast<std::size_t>(-1)) {
      outside_[l].push_back(id);
    } else {
      items_[fill[slot]++] = id;
    }
  });
}

}  // namespace ibis::world
