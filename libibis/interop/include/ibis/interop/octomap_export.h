#pragma once
/// Export of a world to an OctoMap binary tree (`.bt`, readable by octovis and octomap-tools).
#include <cstddef>
#include <string>

namespace ibis::world {
struct World;
}

namespace ibis::interop {

struct OctomapExportStats {
  std::size_t occupied_voxels{0};  ///< voxels marked occupied (before pruning)
  std::size_t tree_nodes{0};       ///< nodes of the pruned tree
};

/// Voxelises boxes (with yaw), overhangs and cylinders: a voxel is occupied when its CENTRE lies
/// inside a primitive (integer index loops, so no drift holes). With include_ground, adds a
/// one-voxel ground layer just below ground_z_m over the bounds, with the holes cut out (a
/// ground voxel whose centre lies over a hole is left unknown). Writes atomically:
/// io::OutputError when the file cannot be written; std::invalid_argument for resolution_m <= 0.
OctomapExportStats exportOctomap(const world::World& world, const std::string& bt_path, double resolution_m = 0.1,
                                 bool include_ground = false);

}  // namespace ibis::interop
