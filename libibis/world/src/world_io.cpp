// World files (maps/*.yaml): loading and validation.
//
// Schema (SI units; *_deg keys are degrees; every key not listed is an error):
//
//   name: paper                         # required, the world's name
//   bounds: {x_min_m: -5, x_max_m: 31, y_min_m: -10, y_max_m: 10}   # required, x_min < x_max, y_min < y_max
//   ground_z_m: 0.0                     # optional (default 0), height of the ground plane in W
//   origin: {latitude_deg: 52.2297, longitude_deg: 21.0122, height_m: 100}
//                                       # required: WGS-84 of (0, 0, ground); lat in [-90, 90], lon in [-180, 180]
//   start: {x_m: 0, y_m: 0, yaw_deg: 0} # required (yaw_deg optional, default 0): inside the bounds and
//                                       # at least 0.43 m (half the robot width) from any ground obstacle
//   goal: {x_m: 25.5, y_m: 0}           # required: inside the bounds, not inside a ground obstacle
//   obstacles:                          # optional list (default: none); each entry is one of
//     - {type: box, name: b1, x_m: 5, y_m: 0.6, length_m: 1.2, width_m: 1.5, yaw_deg: 0, height_m: 1.0, z_min_m: 0}
//         # oriented box; length along its own x, width along its own y; z_min_m >= 0 (default 0)
//     - {type: cylinder, name: c1, x_m: 10, y_m: -0.8, radius_m: 0.45, height_m: 1.2, z_min_m: 0}
//         # vertical cylinder; z_min_m >= 0 (default 0)
//     - {type: hole, name: ditch, x_m: 8, y_m: 0, length_m: 2, width_m: 1, yaw_deg: 30, depth_m: 0.6}
//         # rectangular pit cut into the ground
//     - {type: overhang, name: bar, x_m: 12, y_m: 0, length_m: 1, width_m: 3, yaw_deg: 0, z_min_m: 0.7, height_m: 0.3}
//         # a floating box: z_min_m is required and must be > 0 (stored as a Box with z_min_m > 0)
//   generated: {kind: field, seed: 3, difficulty: 0.5, attempt: 0, optimum_length_m: ..., straight_line_m: ...,
//               path_ratio: ..., min_clearance_m: ..., mean_clearance_m: ..., dispersion: ..., turns: 2}
//         # optional: written by `ibis world generate` (the recipe and the difficulty metrics, GeneratedInfo)
//   Sizes, radius, height and depth must be > 0. yaw_deg defaults to 0. name defaults to
//   "<type><index>" (index in the obstacles list) and must be unique.
#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>

#include "geom2d.h"
#include "ibis/io/yaml.h"
#include "world_limits.h"
#include "ibis/core/format.h"
#include "ibis/world/world.h"

namespace ibis::world {
namespace {

constexpr double kStartMarginM = 0.43;  // half the IBIS body width (0.85 m), rounded up

double requirePositive(const io::Node& n, const std::string& key) {
  (void)n.at(key);  // required
  return n.getPositive(key, 0.0);
}

/// The ground obstacle or hole that contains p (within margin), or nullptr when none.
const std::string* obstacleAt(const World& w, const Vec2& p, double margin) {
  for (const Box& b : w.boxes) {
    if (b.z_min_m != 0.0) continue;  // overhangs do not block a start or goal
    const auto r = detail::makeRect(b.centre_m.x(), b.centre_m.y(), b.yaw_rad, b.size_m.x(), b.size_m.y());
    if (detail::pointRectDistance(r, p.x(), p.y()) <= margin) return &b.name;
  }
  for (const Cylinder& c : w.cylinders) {
    if (c.z_min_m != 0.0) continue;
    if ((p - c.centre_m).norm() <= c.radius_m + margin) return &c.name;
  }
  for (const Hole& h : w.holes) {
    const auto r = detail::makeRect(h.centre_m.x(), h.centre_m.y(), h.yaw_rad, h.size_m.x(), h.size_m.y());
    if (detail::pointRectDistance(r, p.x(), p.y()) <= margin) return &h.name;
  }
  return nullptr;
}

void readObstacle(const io::Node& o, std::size_t index, World& w, std::map<std::string, std::string>& names) {
  o.expectMap();
  const std::string type = o.at("type").asString();
  if (type == "box") {
    o.allowKeys({"type", "name", "x_m", "y_m", "length_m", "width_m", "yaw_deg", "height_m", "z_min_m"});
  } else if (type == "cylinder") {
    o.allowKeys({"type", "name", "x_m", "y_m", "radius_m", "height_m", "z_min_m"});
  } else if (type == "hole") {
    o.allowKeys({"type", "name", "x_m", "y_m", "length_m", "width_m", "yaw_deg", "depth_m"});
  } else if (type == "overhang") {
    o.allowKeys({"type", "name", "x_m", "y_m", "length_m", "width_m", "yaw_deg", "z_min_m", "height_m"});
  } else {
    o.at("type").fail("unknown obstacle type '" + type + "'; known types: box, cylinder, hole, overhang");
  }

  const std::string name = o.getString("name", type + std::to_string(index));
  if (name.empty()) o.at("name").fail("must not be empty");
  const io::Node name_node = o.has("name") ? o.at("name") : o;
  const auto [it, fresh] = names.emplace(name, name_node.where().str());
  if (!fresh) name_node.fail("duplicate obstacle name '" + name + "' (first used at " + it->second + ")");

  const Vec2 centre(o.requireDouble("x_m"), o.requireDouble("y_m"));
  if (type == "cylinder") {
    Cylinder c;
    c.name = name;
    c.centre_m = centre;
    c.radius_m = requirePositive(o, "radius_m");
    c.height_m = requirePositive(o, "height_m");
    c.z_min_m = o.getDouble("z_min_m", 0.0, 0.0);
    w.cylinders.push_back(c);
    return;
  }
  const Vec2 size(requirePositive(o, "length_m"), requirePositive(o, "width_m"));
  const double yaw = o.getAngleDeg("yaw_deg", 0.0);
  if (type == "hole") {
    Hole h;
    h.name = name;
    h.centre_m = centre;
    h.size_m = size;
    h.yaw_rad = yaw;
    h.depth_m = requirePositive(o, "depth_m");
    w.holes.push_back(h);
    return;
  }
  Box b;
  b.name = name;
  b.centre_m = centre;
  b.size_m = size;
  b.yaw_rad = yaw;
  b.height_m = requirePositive(o, "height_m");
  if (type == "overhang") {
    b.z_min_m = o.requireDouble("z_min_m");
    if (!(b.z_min_m > 0.0))
      o.at("z_min_m").fail("an overhang must float: z_min_m must be > 0, got " + format::general(b.z_min_m) +
                           " (use type: box for an obstacle standing on the ground)");
  } else {
    b.z_min_m = o.getDouble("z_min_m", 0.0, 0.0);
  }
  w.boxes.push_back(b);
}

GeneratedInfo readGenerated(const io::Node& g) {
  g.allowKeys({"kind", "seed", "difficulty", "attempt", "optimum_length_m", "straight_line_m", "path_ratio",
               "min_clearance_m", "mean_clearance_m", "dispersion", "turns"});
  GeneratedInfo info;
  info.present = true;
  info.kind = g.at("kind").asString();
  info.seed = static_cast<std::uint64_t>(g.getInt("seed", 0, 0));
  info.difficulty = g.getDouble("difficulty", 0.0, 0.0, 1.0);
  info.attempt = static_cast<int>(g.getInt("attempt", 0, 0, 1000000));
  info.optimum_length_m = g.getDouble("optimum_length_m", 0.0, 0.0);
  info.straight_line_m = g.getDouble("straight_line_m", 0.0, 0.0);
  info.path_ratio = g.getDouble("path_ratio", 1.0, 0.0);
  info.min_clearance_m = g.getDouble("min_clearance_m", 0.0, 0.0);
  info.mean_clearance_m = g.getDouble("mean_clearance_m", 0.0, 0.0);
  info.dispersion = g.getDouble("dispersion", 0.0, 0.0);
  info.turns = static_cast<int>(g.getInt("turns", 0, 0, 1000000));
  return info;
}

}  // namespace

World loadWorld(const std::string& path) {
  const io::Node root = io::Node::loadFile(path);
  root.allowKeys({"name", "bounds", "ground_z_m", "origin", "start", "goal", "obstacles", "generated"});
  World w;
  w.source_file = path;
  w.name = root.at("name").asString();
  if (w.name.empty()) root.at("name").fail("must not be empty");

  const io::Node bn = root.at("bounds");
  bn.allowKeys({"x_min_m", "x_max_m", "y_min_m", "y_max_m"});
  w.bounds.x_min_m = bn.requireDouble("x_min_m");
  w.bounds.x_max_m = bn.requireDouble("x_max_m");
  w.bounds.y_min_m = bn.requireDouble("y_min_m");
  w.bounds.y_max_m = bn.requireDouble("y_max_m");
  if (!(w.bounds.x_max_m > w.bounds.x_min_m))
    bn.at("x_max_m").fail("must be > x_min_m (" + format::general(w.bounds.x_min_m) + "), got " + format::general(w.bounds.x_max_m));
  if (!(w.bounds.y_max_m > w.bounds.y_min_m))
    bn.at("y_max_m").fail("must be > y_min_m (" + format::general(w.bounds.y_min_m) + "), got " + format::general(w.bounds.y_max_m));

  w.ground_z_m = root.getDouble("ground_z_m", 0.0);

  const io::Node on = root.at("origin");
  on.allowKeys({"latitude_deg", "longitude_deg", "height_m"});
  w.origin.latitude_deg = on.requireDouble("latitude_deg", -90.0, 90.0);
  w.origin.longitude_deg = on.requireDouble("longitude_deg", -180.0, 180.0);
  w.origin.height_m = on.requireDouble("height_m");

  const io::Node sn = root.at("start");
  sn.allowKeys({"x_m", "y_m", "yaw_deg"});
  w.start.x_m = sn.requireDouble("x_m");
  w.start.y_m = sn.requireDouble("y_m");
  w.start.yaw_rad = wrapAngle(sn.getAngleDeg("yaw_deg", 0.0));

  const io::Node gn = root.at("goal");
  gn.allowKeys({"x_m", "y_m"});
  w.goal_m = Vec2(gn.requireDouble("x_m"), gn.requireDouble("y_m"));

  if (const auto obs = root.find("obstacles"); obs && !obs->isNull()) {
    obs->expectSequence();
    std::map<std::string, std::string> names;
    for (std::size_t i = 0; i < obs->size(); ++i) readObstacle((*obs)[i], i, w, names);
  }

  if (const auto g = root.find("generated")) w.generated = readGenerated(*g);

  const Vec2 start = w.start.position();
  if (!w.bounds.contains(start))
    sn.fail("start (" + format::general(start.x()) + ", " + format::general(start.y()) + ") is outside the bounds");
  if (!w.bounds.contains(w.goal_m))
    gn.fail("goal (" + format::general(w.goal_m.x()) + ", " + format::general(w.goal_m.y()) + ") is outside the bounds");
  if (const std::string* o = obstacleAt(w, start, kStartMarginM))
    sn.fail("start (" + format::general(start.x()) + ", " + format::general(start.y()) + ") is inside or within " + format::general(kStartMarginM) +
            " m of obstacle '" + *o + "'");
  if (const std::string* o = obstacleAt(w, w.goal_m, 0.0))
    gn.fail("goal (" + format::general(w.goal_m.x()) + ", " + format::general(w.goal_m.y()) + ") is inside obstacle '" + *o + "'");
  detail::checkWorldLimits(root, w);
  return w;
}

bool pointInsideObstacle(const World& world, const Vec2& p_W, double margin_m) {
  return obstacleAt(world, p_W, margin_m) != nullptr;
}

}  // namespace ibis::world
