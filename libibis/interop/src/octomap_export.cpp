// World -> OctoMap .bt: voxels whose centre lies inside a primitive are occupied.
#include "ibis/interop/octomap_export.h"

#include <octomap/OcTree.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "ibis/io/files.h"
#include "ibis/world/world.h"

namespace ibis::interop {
namespace {

// Voxel i spans [i*res, (i+1)*res) with centre (i+0.5)*res, as octomap's key grid
// (key = floor(coord/res) + 2^15). Working with integer indices and keys avoids the
// "x += res" drift that leaves one-voxel holes (docs/library-notes.md#octomap).
class Voxeliser {
 public:
  Voxeliser(octomap::OcTree& tree, double res) : tree_(tree), res_(res) {}

  [[nodiscard]] int indexLo(double v) const { return static_cast<int>(std::floor(v / res_ - 0.5)); }
  [[nodiscard]] int indexHi(double v) const { return static_cast<int>(std::ceil(v / res_ - 0.5)); }
  [[nodiscard]] double centre(int i) const { return (i + 0.5) * res_; }

  void mark(int ix, int iy, int iz) {
    octomap::OcTreeKey key;
    key[0] = toKey(ix);
    key[1] = toKey(iy);
    key[2] = toKey(iz);
    tree_.updateNode(key, true, true);  // lazy: inner nodes updated once at the end
    ++marked_;
  }
  [[nodiscard]] std::size_t marked() const { return marked_; }

  /// Marks every voxel whose centre is inside the vertical prism of a (yawed) rectangle.
  void prism(const Vec2& c, const Vec2& size, double yaw_rad, double z0, double z1) {
    const double cs = std::cos(yaw_rad), sn = std::sin(yaw_rad);
    const double hx = 0.5 * size.x(), hy = 0.5 * size.y();
    const double ex = std::abs(cs) * hx + std::abs(sn) * hy, ey = std::abs(sn) * hx + std::abs(cs) * hy;
    const int iz0 = indexLo(z0), iz1 = indexHi(z1);
    for (int ix = indexLo(c.x() - ex); ix <= indexHi(c.x() + ex); ++ix)
      for (int iy = indexLo(c.y() - ey); iy <= indexHi(c.y() + ey); ++iy) {
        const double dx = centre(ix) - c.x(), dy = centre(iy) - c.y();
        const double lx = cs * dx + sn * dy, ly = -sn * dx + cs * dy;
        if (std::abs(lx) > hx || std::abs(ly) > hy) continue;
        for (int iz = iz0; iz <= iz1; ++iz) {
          const double z = centre(iz);
          if (z >= z0 && z <= z1) mark(ix, iy, iz);
        }
      }
  }

  void cylinder(const Vec2& c, double r, double z0, double z1) {
    const int iz0 = indexLo(z0), iz1 = indexHi(z1);
    for (int ix = indexLo(c.x() - r); ix <= indexHi(c.x() + r); ++ix)
      for (int iy = indexLo(c.y() - r); iy <= indexHi(c.y() + r); ++iy) {
        const double dx = centre(ix) - c.x(), dy = centre(iy) - c.y();
        if (dx * dx + dy * dy > r * r) continue;
        for (int iz = iz0; iz <= iz1; ++iz) {
          const double z = centre(iz);
          if (z >= z0 && z <= z1) mark(ix, iy, iz);
        }
      }
  }

 private:
  static octomap::key_type toKey(int i) {
    constexpr int kOffset = 32768;  // octomap's tree_max_val for 16 levels
    const int k = i + kOffset;
    if (k < 0 || k > std::numeric_limits<octomap::key_type>::max())
      throw std::invalid_argument("exportOctomap: world exceeds the octree's extent at this resolution");
    return static_cast<octomap::key_type>(k);
  }

  octomap::OcTree& tree_;
  double res_;
  std::size_t marked_{0};
};

bool insideAnyHole(const world::World& w, double x, double y) {
  for (const auto& h : w.holes) {
    const Pose2 X{h.centre_m.x(), h.centre_m.y(), h.yaw_rad};
    const Vec2 p = X.inverseTransformPoint({x, y});
    if (std::abs(p.x()) <= 0.5 * h.size_m.x() && std::abs(p.y()) <= 0.5 * h.size_m.y()) return true;
  }
  return false;
}

}  // namespace

OctomapExportStats exportOctomap(const world::World& w, const std::string& bt_path, double resolution_m,
                                 bool include_ground) {
  if (!(resolution_m > 0.0) || !std::isfinite(resolution_m))
    throw std::invalid_argument("exportOctomap: resolution_m must be > 0");
  octomap::OcTree tree(resolution_m);
  Voxeliser vox(tree, resolution_m);
  const double g = w.ground_z_m;
  for (const auto& b : w.boxes) vox.prism(b.centre_m, b.size_m, b.yaw_rad, g + b.z_min_m, g + b.z_min_m + b.height_m);
  for (const auto& c : w.cylinders) vox.cylinder(c.centre_m, c.radius_m, g + c.z_min_m, g + c.z_min_m + c.height_m);
  if (include_ground) {
    // One layer: the voxels whose centre lies in [g - res, g), i.e. just below the surface.
    const int iz = static_cast<int>(std::ceil(g / resolution_m - 0.5)) - 1;
    const auto& bd = w.bounds;
    for (int ix = vox.indexLo(bd.x_min_m); ix <= vox.indexHi(bd.x_max_m); ++ix) {
      const double x = vox.centre(ix);
      if (x < bd.x_min_m || x > bd.x_max_m) continue;
      for (int iy = vox.indexLo(bd.y_min_m); iy <= vox.indexHi(bd.y_max_m); ++iy) {
        const double y = vox.centre(iy);
        if (y < bd.y_min_m || y > bd.y_max_m || insideAnyHole(w, x, y)) continue;
        vox.mark(ix, iy, iz);
      }
    }
    // The pit floors, one layer just below each hole's bottom.
    for (const auto& h : w.holes) {
      const double zb = g - h.depth_m;
      const double zc = vox.centre(static_cast<int>(std::ceil(zb / resolution_m - 0.5)) - 1);
      vox.prism(h.centre_m, h.size_m, h.yaw_rad, zc, zc);
    }
  }
  tree.updateInnerOccupancy();
  OctomapExportStats stats;
  stats.occupied_voxels = vox.marked();
  io::AtomicFile file(bt_path);
  if (!tree.writeBinary(file.stream())) throw io::OutputError(bt_path, "OctoMap could not write the tree");
  file.commit();
  stats.tree_nodes = tree.size();
  return stats;
}

}  // namespace ibis::interop
