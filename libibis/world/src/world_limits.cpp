#include "world_limits.h"

#include <algorithm>
#include <cmath>

#include "ibis/core/format.h"

namespace ibis::world::detail {
namespace {

void atMost(const io::Node& n, const char* what, double v, double limit) {
  if (!(std::fabs(v) <= limit))
    n.fail(std::string(what) + " " + format::general(v) + " m is beyond the limit of " + format::general(limit) + " m");
}

/// An obstacle's centre and dimensions, against the limits.
void checkObstacle(const io::Node& n, const Vec2& c, std::initializer_list<double> dims, const Bounds& b) {
  const double margin = WorldLimits::kMaxSide_m;
  if (!(c.x() >= b.x_min_m - margin && c.x() <= b.x_max_m + margin && c.y() >= b.y_min_m - margin &&
        c.y() <= b.y_max_m + margin))
    n.fail("the obstacle lies more than " + format::general(margin) + " m outside the world bounds");
  for (double d : dims) atMost(n, "a dimension of", d, WorldLimits::kMaxSide_m);
}

}  // namespace

void checkWorldLimits(const io::Node& root, const World& w) {
  const io::Node bn = root.at("bounds");
  const Bounds& b = w.bounds;
  for (const char* k : {"x_min_m", "x_max_m", "y_min_m", "y_max_m"})
    atMost(bn.at(k), "a bound of", bn.at(k).asDouble(), WorldLimits::kMaxCoordinate_m);
  atMost(bn.at("x_max_m"), "a world width (x_max_m - x_min_m) of", b.x_max_m - b.x_min_m, WorldLimits::kMaxSide_m);
  atMost(bn.at("y_max_m"), "a world depth (y_max_m - y_min_m) of", b.y_max_m - b.y_min_m, WorldLimits::kMaxSide_m);
  if (root.has("ground_z_m")) atMost(root.at("ground_z_m"), "a ground height of", w.ground_z_m, WorldLimits::kMaxGroundZ_m);
  const io::Node h = root.at("origin").at("height_m");
  if (!(w.origin.height_m >= WorldLimits::kMinOriginHeight_m && w.origin.height_m <= WorldLimits::kMaxOriginHeight_m))
    h.fail("must be in [" + format::general(WorldLimits::kMinOriginHeight_m) + ", " +
           format::general(WorldLimits::kMaxOriginHeight_m) + "] m (ellipsoidal height), got " +
           format::general(w.origin.height_m));
  if (!root.has("obstacles") || root.at("obstacles").isNull()) return;
  // readObstacle() appends in file order within each kind; walk the file and count per kind.
  const io::Node obs = root.at("obstacles");
  std::size_t ib = 0, ic = 0, ih = 0;
  for (std::size_t i = 0; i < obs.size(); ++i) {
    const std::string type = obs[i].getString("type", "");
    if ((type == "box" || type == "overhang") && ib < w.boxes.size()) {
      const Box& x = w.boxes[ib++];
      checkObstacle(obs[i], x.centre_m, {x.size_m.x(), x.size_m.y(), x.z_min_m, x.height_m}, b);
    } else if (type == "cylinder" && ic < w.cylinders.size()) {
      const Cylinder& x = w.cylinders[ic++];
      checkObstacle(obs[i], x.centre_m, {x.radius_m, x.z_min_m, x.height_m}, b);
    } else if (type == "hole" && ih < w.holes.size()) {
      const Hole& x = w.holes[ih++];
      checkObstacle(obs[i], x.centre_m, {x.size_m.x(), x.size_m.y(), x.depth_m}, b);
    }
  }
}

}  // namespace ibis::world::detail
