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
// The keys, units and ranges are the field tables below (docs/parameters.md is written from them);
// what a row cannot say (bounds order, start and goal clear, the world's size) is checked after.
#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>

#include "geom2d.h"
#include "ibis/core/format.h"
#include "ibis/io/field_table.h"
#include "ibis/io/yaml.h"
#include "ibis/world/world.h"

namespace ibis::world {
namespace {

using io::Range;
constexpr double kStartMarginM = 0.43;  // half the IBIS body width (0.85 m), rounded up
const Range kCoord = Range::closed(-WorldLimits::kMaxCoordinate_m, WorldLimits::kMaxCoordinate_m);
const Range kSide = Range::above(0, WorldLimits::kMaxSide_m);
const Range kHeight = Range::closed(0, WorldLimits::kMaxSide_m);
const Range kYaw = Range::closed(-360, 360);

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

void noParse(const io::Node&, World&) {}
template <class O>
void noType(const io::Node&, O&) {}

/// The rows every obstacle has: type, name and the centre.
template <class O>
std::vector<io::Field<O>> placeRows(const char* type) {
  return {io::custom<O>("type", noType<O>, [](YAML::Emitter&, const O&, bool) {}, [](const O&) { return false; }, "",
                        std::string("the obstacle type: ") + type).req(),
          io::text<O>(IBIS_FIELD(O, name), "unique obstacle name (default: <type><index>)"),
          io::real<O>("x_m", IBIS_MEMBER(O, centre_m.x()), "m", kCoord, "centre, x in the world frame").req(),
          io::real<O>("y_m", IBIS_MEMBER(O, centre_m.y()), "m", kCoord, "centre, y in the world frame").req()};
}

template <class O>
std::vector<io::Field<O>> rectRows(const char* type) {
  std::vector<io::Field<O>> r = placeRows<O>(type);
  r.push_back(io::real<O>("length_m", IBIS_MEMBER(O, size_m.x()), "m", kSide, "extent along its own x").req());
  r.push_back(io::real<O>("width_m", IBIS_MEMBER(O, size_m.y()), "m", kSide, "extent along its own y").req());
  r.push_back(io::angle<O>("yaw_deg", IBIS_MEMBER(O, yaw_rad), kYaw, "orientation of its x axis"));
  return r;
}

/// One table per obstacle type (an overhang is a Box with z_min_m > 0).
const io::FieldTable<Box>& boxTable(bool overhang) {
  const auto make = [](bool floating) {
    std::vector<io::Field<Box>> r = rectRows<Box>(floating ? "overhang" : "box");
    r.push_back(io::real<Box>(IBIS_FIELD(Box, height_m), "m", kSide, "vertical extent above z_min_m").req());
    io::Field<Box> z = io::real<Box>(IBIS_FIELD(Box, z_min_m), "m", kHeight,
                                     floating ? "height of the bottom face (must be > 0: it floats)" : "height of the bottom face (0: on the ground)");
    z.required = floating;
    r.push_back(std::move(z));
    return r;
  };
  static const io::FieldTable<Box> box(make(false)), over(make(true));
  return overhang ? over : box;
}

const io::FieldTable<Cylinder>& cylinderTable() {
  static const io::FieldTable<Cylinder> t([] {
    std::vector<io::Field<Cylinder>> r = placeRows<Cylinder>("cylinder");
    r.push_back(io::real<Cylinder>(IBIS_FIELD(Cylinder, radius_m), "m", kSide, "radius").req());
    r.push_back(io::real<Cylinder>(IBIS_FIELD(Cylinder, height_m), "m", kSide, "vertical extent above z_min_m").req());
    r.push_back(io::real<Cylinder>(IBIS_FIELD(Cylinder, z_min_m), "m", kHeight, "height of the bottom face (0: on the ground)"));
    return r;
  }());
  return t;
}

const io::FieldTable<Hole>& holeTable() {
  static const io::FieldTable<Hole> t([] {
    std::vector<io::Field<Hole>> r = rectRows<Hole>("hole");
    r.push_back(io::real<Hole>(IBIS_FIELD(Hole, depth_m), "m", kSide, "depth of the pit below the ground").req());
    return r;
  }());
  return t;
}

/// The obstacle must not lie far outside the bounds (the grids cover the bounds plus a margin).
void checkPlace(const io::Node& n, const Vec2& c, const Bounds& b) {
  const double margin = WorldLimits::kMaxSide_m;
  if (!(c.x() >= b.x_min_m - margin && c.x() <= b.x_max_m + margin && c.y() >= b.y_min_m - margin &&
        c.y() <= b.y_max_m + margin))
    n.fail("the obstacle lies more than " + format::general(margin) + " m outside the world bounds");
}

template <class O>
O readOne(const io::Node& o, const io::FieldTable<O>& table, const std::string& type, std::size_t index) {
  O x;
  x.name = type + std::to_string(index);
  table.read(o, x);
  return x;
}

void readObstacle(const io::Node& o, std::size_t index, World& w, std::map<std::string, std::string>& names) {
  o.expectMap();
  const std::string type = o.at("type").asString();
  std::string name;
  Vec2 centre;
  if (type == "box" || type == "overhang") {
    const Box b = readOne(o, boxTable(type == "overhang"), type, index);
    if (type == "overhang" && !(b.z_min_m > 0.0))
      o.at("z_min_m").fail("an overhang must float: z_min_m must be > 0, got " + format::general(b.z_min_m) +
                           " (use type: box for an obstacle standing on the ground)");
    w.boxes.push_back(b);
    name = b.name, centre = b.centre_m;
  } else if (type == "cylinder") {
    w.cylinders.push_back(readOne(o, cylinderTable(), type, index));
    name = w.cylinders.back().name, centre = w.cylinders.back().centre_m;
  } else if (type == "hole") {
    w.holes.push_back(readOne(o, holeTable(), type, index));
    name = w.holes.back().name, centre = w.holes.back().centre_m;
  } else {
    o.at("type").fail("unknown obstacle type '" + type + "'; known types: box, cylinder, hole, overhang");
  }
  if (name.empty()) o.at("name").fail("must not be empty");
  const io::Node name_node = o.has("name") ? o.at("name") : o;
  const auto [it, fresh] = names.emplace(name, name_node.where().str());
  if (!fresh) name_node.fail("duplicate obstacle name '" + name + "' (first used at " + it->second + ")");
  checkPlace(o, centre, w.bounds);
}

void readObstacles(const io::Node& obs, World& w) {
  if (obs.isNull()) return;
  obs.expectSequence();
  std::map<std::string, std::string> names;
  for (std::size_t i = 0; i < obs.size(); ++i) readObstacle(obs[i], i, w, names);
}

/// The world file's top level. Obstacles are read last (after the bounds they are checked against).
const io::FieldTable<World>& worldTable() {
  using W = World;
  const Range height = Range::closed(WorldLimits::kMinOriginHeight_m, WorldLimits::kMaxOriginHeight_m);
  static const io::FieldTable<W> t({
      io::text<W>(IBIS_FIELD(W, name), "the world's name").req(),
      io::section<W>("bounds", "the rectangle the robot may use (x_min_m < x_max_m, y_min_m < y_max_m; sides <= 2000 m)").req(),
      io::real<W>(IBIS_FIELD(W, bounds.x_min_m), "m", kCoord, "").req(),
      io::real<W>(IBIS_FIELD(W, bounds.x_max_m), "m", kCoord, "").req(),
      io::real<W>(IBIS_FIELD(W, bounds.y_min_m), "m", kCoord, "").req(),
      io::real<W>(IBIS_FIELD(W, bounds.y_max_m), "m", kCoord, "").req(),
      io::real<W>(IBIS_FIELD(W, ground_z_m), "m", Range::closed(-WorldLimits::kMaxGroundZ_m, WorldLimits::kMaxGroundZ_m), "height of the ground plane in W"),
      io::section<W>("origin", "WGS-84 position of (0, 0, ground)").req(),
      io::real<W>(IBIS_FIELD(W, origin.latitude_deg), "deg", Range::closed(-90, 90), "latitude").req(),
      io::real<W>(IBIS_FIELD(W, origin.longitude_deg), "deg", Range::closed(-180, 180), "longitude").req(),
      io::real<W>(IBIS_FIELD(W, origin.height_m), "m", height, "ellipsoidal height").req(),
      io::section<W>("start", "the default start pose: inside the bounds, 0.43 m clear of ground obstacles").req(),
      io::real<W>(IBIS_FIELD(W, start.x_m), "m", kCoord, "").req(),
      io::real<W>(IBIS_FIELD(W, start.y_m), "m", kCoord, "").req(),
      io::angle<W>("start.yaw_deg", IBIS_MEMBER(W, start.yaw_rad), kYaw, "heading, positive left of x"),
      io::section<W>("goal", "the default goal: inside the bounds, not inside an obstacle").req(),
      io::real<W>("goal.x_m", IBIS_MEMBER(W, goal_m.x()), "m", kCoord, "").req(),
      io::real<W>("goal.y_m", IBIS_MEMBER(W, goal_m.y()), "m", kCoord, "").req(),
      io::custom<W>("obstacles", noParse, nullptr, [](const W&) { return false; }, "",
                    "list of boxes, cylinders, holes and overhangs (the tables below)"),
      io::custom<W>("generated", noParse, nullptr, [](const W&) { return false; }, "",
                    "written by `ibis world generate`: the recipe (kind, seed, difficulty, attempt) and the difficulty metrics"),
  });
  return t;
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

void atMost(const io::Node& n, const char* what, double v, double limit) {
  if (!(std::fabs(v) <= limit))
    n.fail(std::string(what) + " " + format::general(v) + " m is beyond the limit of " + format::general(limit) + " m");
}

void checkWorld(const io::Node& root, const World& w) {
  const io::Node bn = root.at("bounds"), sn = root.at("start"), gn = root.at("goal");
  const Bounds& b = w.bounds;
  if (!(b.x_max_m > b.x_min_m))
    bn.at("x_max_m").fail("must be > x_min_m (" + format::general(b.x_min_m) + "), got " + format::general(b.x_max_m));
  if (!(b.y_max_m > b.y_min_m))
    bn.at("y_max_m").fail("must be > y_min_m (" + format::general(b.y_min_m) + "), got " + format::general(b.y_max_m));
  atMost(bn.at("x_max_m"), "a world width (x_max_m - x_min_m) of", b.x_max_m - b.x_min_m, WorldLimits::kMaxSide_m);
  atMost(bn.at("y_max_m"), "a world depth (y_max_m - y_min_m) of", b.y_max_m - b.y_min_m, WorldLimits::kMaxSide_m);
  const Vec2 start = w.start.position();
  const auto xy = [](const Vec2& p) { return "(" + format::general(p.x()) + ", " + format::general(p.y()) + ")"; };
  if (!b.contains(start)) sn.fail("start " + xy(start) + " is outside the bounds");
  if (!b.contains(w.goal_m)) gn.fail("goal " + xy(w.goal_m) + " is outside the bounds");
  if (const std::string* o = obstacleAt(w, start, kStartMarginM))
    sn.fail("start " + xy(start) + " is inside or within " + format::general(kStartMarginM) + " m of obstacle '" + *o + "'");
  if (const std::string* o = obstacleAt(w, w.goal_m, 0.0)) gn.fail("goal " + xy(w.goal_m) + " is inside obstacle '" + *o + "'");
}

}  // namespace

World loadWorld(const std::string& path) {
  const io::Node root = io::Node::loadFile(path);
  World w;
  w.source_file = path;
  worldTable().read(root, w);
  if (w.name.empty()) root.at("name").fail("must not be empty");
  w.start.yaw_rad = wrapAngle(w.start.yaw_rad);
  if (const auto obs = root.find("obstacles")) readObstacles(*obs, w);
  if (const auto g = root.find("generated")) w.generated = readGenerated(*g);
  checkWorld(root, w);
  return w;
}

std::string worldMarkdown() {
  std::string md = "### World file (top level)\n\n" + worldTable().markdown(World{}) + "\n";
  md += "### `obstacles[]`, `type: box`\n\n" + boxTable(false).markdown(Box{}) + "\n";
  md += "### `obstacles[]`, `type: overhang`\n\n" + boxTable(true).markdown(Box{}) + "\n";
  md += "### `obstacles[]`, `type: cylinder`\n\n" + cylinderTable().markdown(Cylinder{}) + "\n";
  md += "### `obstacles[]`, `type: hole`\n\n" + holeTable().markdown(Hole{}) + "\n";
  return md;
}

bool pointInsideObstacle(const World& world, const Vec2& p_W, double margin_m) {
  return obstacleAt(world, p_W, margin_m) != nullptr;
}

}  // namespace ibis::world
