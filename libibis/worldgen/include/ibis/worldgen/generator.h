#pragma once
/// Generated worlds for the suite (`ibis world generate`, `ibis suite`): nine kinds of layout, each
/// from (kind, seed, difficulty) alone, checked solvable by the exact shortest-path planner for the
/// robot's footprint and carrying difficulty metrics in the spirit of the BARN benchmark.
///
///   field           random cylinders and boxes between start and goal; count 8 + 32 D
///   corridor        a walled corridor with round(4 D) right-angle bends, width 2.8 - 1.2 D m, closed at both ends
///   gap_wall        a wall across the whole world with one gap of 3.2 - 1.6 D m, plus round(6 D) cylinders
///   u_trap          a U open towards the start, the goal behind it; deeper and wider with D
///   long_wall       a wall across the way, 6 + 10 D m long, to be driven around
///   ditch           pits across the way (1 m deep), 4 + 8 D m wide; a second one from D >= 0.5
///   overhang        floating beams 0.7 m above the ground (below the robot's top) across the way, 1 + 2 D of them
///   reversed_start  the start faces away from the goal (180 deg +- 60 (1 - D)) with a box beside it
///   thin_wall_goal  a 0.1 m wall 1.2 + D m in front of the goal, 4 + 6 D m long, and a light field
///
/// Every length is rounded to the centimetre and every angle to 0.1 deg before the world is
/// checked, so the file written holds exactly the world that was checked. A layout the exact
/// planner cannot solve for the footprint's disc is drawn again from the next derived seed
/// (GeneratedInfo::attempt counts them).
#include <cstdint>
#include <string>
#include <vector>

#include "ibis/core/sensor_specs.h"
#include "ibis/world/world.h"

namespace ibis::worldgen {

/// The kinds, in the order above.
[[nodiscard]] const std::vector<std::string>& kinds();

struct GenerateOptions {
  std::string kind;
  std::uint64_t seed{1};
  double difficulty{0.5};   ///< 0..1
  int max_attempts{100};    ///< derived seeds tried before giving up (std::runtime_error)
  Footprint footprint{};    ///< the robot the world must be solvable for (IBIS by default)
};

/// Generates a world with its start, goal and `generated` info (metrics filled). Throws
/// std::invalid_argument for an unknown kind or a difficulty outside [0, 1], std::runtime_error
/// when no attempt was solvable.
[[nodiscard]] world::World generate(const GenerateOptions& options);

/// The difficulty metrics of a world for the footprint (the `generated` fields after attempt);
/// returns false when the exact planner finds no path.
///  - optimum_length_m: the exact shortest path of the footprint's disc (planning module);
///  - path_ratio: optimum over the straight start-goal distance;
///  - min/mean_clearance_m: distance from points every 0.1 m along the optimum to the nearest
///    obstacle the body can hit (overhangs above the robot's top do not count), searched to 10 m;
///  - dispersion: on 72 rays (every 5 deg) from the start-goal midpoint, sampled every 0.05 m out
///    to 10 m, the free/occupied switches per ray;
///  - turns: runs of same-sense heading changes along the optimum (vertices less than 1 m apart
///    belong to one run) that add up to at least 15 deg.
bool computeMetrics(const world::World& world, const Footprint& footprint, world::GeneratedInfo& info);

/// The world as a world file (loadWorld reads it back; the `generated` key carries the recipe
/// and the metrics). Deterministic text.
[[nodiscard]] std::string worldYaml(const world::World& world);

}  // namespace ibis::worldgen
