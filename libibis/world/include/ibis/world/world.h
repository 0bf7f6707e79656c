#pragma once
/// The simulated world: a flat ground plane at z = ground_z_m, a WGS-84 origin for GPS, and
/// obstacles made of primitives. All positions in the world frame W (x east, y north, z up), SI units.
///  - Box: an oriented box standing on the ground (z_min_m = 0) or floating above it
///    (z_min_m > 0: an overhang, which only the upward rangefinder and the robot's top can meet).
///  - Cylinder: a vertical cylinder.
///  - Hole: a rectangular pit (ditch) cut into the ground, depth_m deep: a concave obstacle that
///    down-tilted rangefinders see as "longer than flat ground" and that the robot must not enter.
#include <cstdint>
#include <string>
#include <vector>

#include "ibis/core/geodetic.h"
#include "ibis/core/geometry.h"

namespace ibis::world {

struct Box {
  std::string name;
  Vec2 centre_m{0.0, 0.0};
  Vec2 size_m{1.0, 1.0};  ///< extent along the box's own x (length) and y (width)
  double yaw_rad{0.0};
  double z_min_m{0.0};   ///< bottom face height above ground; > 0 makes it an overhang
  double height_m{1.0};  ///< vertical extent: the box spans [z_min_m, z_min_m + height_m]
};

struct Cylinder {
  std::string name;
  Vec2 centre_m{0.0, 0.0};
  double radius_m{0.5};
  double z_min_m{0.0};
  double height_m{1.0};
};

struct Hole {
  std::string name;
  Vec2 centre_m{0.0, 0.0};
  Vec2 size_m{1.0, 1.0};
  double yaw_rad{0.0};
  double depth_m{0.5};  ///< the pit spans [ground - depth_m, ground]
};

struct Bounds {
  double x_min_m{-10.0}, x_max_m{10.0};
  double y_min_m{-10.0}, y_max_m{10.0};
  [[nodiscard]] bool contains(const Vec2& p) const {
    return p.x() >= x_min_m && p.x() <= x_max_m && p.y() >= y_min_m && p.y() <= y_max_m;
  }
};


/// What `ibis world generate` records in a world it made (`generated:` key; worldgen module):
/// the recipe, which regenerates the file bit for bit, and the difficulty metrics.
struct GeneratedInfo {
  bool present{false};
  std::string kind;
  std::uint64_t seed{0};
  double difficulty{0.0};  ///< 0 (easy) .. 1 (hard)
  int attempt{0};          ///< derived seeds tried before a solvable layout (0: the first)
  double optimum_length_m{0.0};   ///< exact shortest path for the footprint's disc
  double straight_line_m{0.0};    ///< start-goal distance
  double path_ratio{1.0};         ///< optimum_length_m / straight_line_m
  double min_clearance_m{0.0};    ///< smallest distance from the optimum's points to an obstacle
  double mean_clearance_m{0.0};   ///< ... its mean along the path
  double dispersion{0.0};         ///< free/occupied switches per ray around the start-goal midpoint
  int turns{0};                   ///< bends of the optimum (heading changes of >= 15 deg)
};

struct World {
  std::string name;
  std::string source_file;  ///< the file it was loaded from (for messages and provenance)
  Bounds bounds;
  double ground_z_m{0.0};
  GeodeticOrigin origin;
  std::vector<Box> boxes;  ///< includes overhangs (z_min_m > 0)
  std::vector<Cylinder> cylinders;
  std::vector<Hole> holes;
  /// Default scenario of the world (an experiment may override both).
  Pose2 start;
  Vec2 goal_m{10.0, 0.0};
  GeneratedInfo generated;

  [[nodiscard]] std::size_t obstacleCount() const { return boxes.size() + cylinders.size() + holes.size(); }
};

/// Limits beyond the per-key ranges, checked by loadWorld() (README "Robustness"). The ray-cast
/// and contact grids use 2 m cells, so a side of 2 km is a million cells per grid; the flat
/// east-north frame of the GPS model is meant for a site, not a region.
struct WorldLimits {
  static constexpr double kMaxSide_m = 2000.0;         ///< x_max_m - x_min_m and y_max_m - y_min_m; obstacle dimensions
  static constexpr double kMaxCoordinate_m = 1.0e5;    ///< |bound| (a site within 100 km of the origin)
  static constexpr double kMaxGroundZ_m = 1000.0;      ///< |ground_z_m|
  static constexpr double kMinOriginHeight_m = -1000.0;  ///< origin.height_m, ellipsoidal (Dead Sea shore -430 m)
  static constexpr double kMaxOriginHeight_m = 10000.0;  ///< (Everest 8849 m)
};

/// Loads and validates a world file (maps/*.yaml). Throws ConfigError ("file:line: key: message")
/// for unknown keys, wrong types, NaN, non-positive sizes, a start or goal inside an obstacle or
/// outside the bounds, and a world beyond WorldLimits.
[[nodiscard]] World loadWorld(const std::string& path);
/// The reference of every key of a world file (docs/parameters.md).
[[nodiscard]] std::string worldMarkdown();

/// True when the 2D point lies inside the footprint of a ground obstacle or hole (used to
/// validate starts and goals; overhangs do not count).
[[nodiscard]] bool pointInsideObstacle(const World& world, const Vec2& p_W, double margin_m = 0.0);

}  // namespace ibis::world
