#include "ibis/planning/visibility_graph.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <queue>

#include "geom.h"

namespace ibis::planning {
namespace {

using detail::wrapTwoPi;

constexpr double kInf = std::numeric_limits<double>::infinity();

struct Circle {
  Vec2 c;
  double r{0.0};
  int disc{-1};  ///< index into InflatedObstacles::discs() (skipped in its own arc checks)
  int rect{-1};  ///< the rectangle this circle is a corner of (its own obstacle), -1 for none
};

/// A tangent segment leaving a circle in a turning direction (+1 ccw, -1 cw, 0 on a point) and
/// arriving on circle `to`; once the search closes it, g is the path length to its arrival point.
struct Tangent {
  Vec2 p_from, p_to;
  double angle_from{0.0};  ///< of p_from about its circle's centre
  double angle_to{0.0};    ///< of p_to about the centre of `to` (set when closed)
  double len{0.0};
  double g{kInf};
  int to{0};
  int prev{-1};            ///< the tangent before it on the path, -1 for the start
  signed char to_dir{0};
  signed char seg{-1};     ///< segment test: -1 not run yet, 0 blocked, 1 free
  bool closed{false};
};

inline Vec2 perp(const Vec2& v) { return {-v.y(), v.x()}; }

inline double angleOn(const Circle& c, const Vec2& p) { return std::atan2(p.y() - c.c.y(), p.x() - c.c.x()); }

/// Signed sweep from angle a0 to a1 turning in direction dir (the same point up to rounding: 0).
inline double sweepOf(int dir, double a0, double a1) {
  double sweep = dir * wrapTwoPi(dir * (a1 - a0));
  if (std::abs(sweep) > 2.0 * kPi - 1e-9) sweep = 0.0;
  return sweep;
}

/// The visibility graph, built on demand: the tangents leaving (circle, direction) are made the
/// first time the search needs them and stored contiguously.
class LazyGraph {
 public:
  LazyGraph(const InflatedObstacles& obs, std::vector<Circle> circles)
      : obs_(obs), circles_(std::move(circles)), range_(3 * circles_.size(), {-1, -1}) {}

  [[nodiscard]] const Circle& circle(int i) const { return circles_[i]; }
  [[nodiscard]] Tangent& tangent(int id) { return tangents_[id]; }
  [[nodiscard]] std::size_t size() const { return tangents_.size(); }

  /// Ids [first, last) of the tangents leaving circle c turning in direction dir.
  std::pair<int, int> leaving(int c, int dir) {
    auto& r = range_[3 * c + (dir + 1)];
    if (r.first < 0) {
      r.first = static_cast<int>(tangents_.size());
      build(c, dir);
      r.second = static_cast<int>(tangents_.size());
    }
    return r;
  }

 private:
  // The tangents of every pair (A, B), A < B, in the signs (sa, sb), travelled A -> B or B -> A
  // (then leaving B with -sb, arriving on A with -sa): the same expressions for both ways, so
  // the two travel directions share their end points bit for bit.
  void build(int c, int dir) {
    const int n = static_cast<int>(circles_.size());
    if (c == 1) return;  // nothing leaves the goal
    for (int j = 0; j < n; ++j) {
      if (j == c || j == 0) continue;  // nothing enters the start
      const bool forward = c < j;
      const Circle& other = circles_[j];
      const int n_other = other.r > 0.0 ? 2 : 1;
      for (int io = 0; io < n_other; ++io) {
        const int so = other.r > 0.0 ? (io == 0 ? 1 : -1) : 0;
        if (forward) {
          add(c, dir, j, so, false);
        } else {
          add(j, -so, c, -dir, true);
        }
      }
    }
  }

  void add(int a, int sa, int b, int sb, bool reversed) {
    const Circle& A = circles_[a];
    const Circle& B = circles_[b];
    const Vec2 D = B.c - A.c;
    const double d2 = D.squaredNorm();
    if (d2 < 1e-18) return;
    // Travel direction u from A to B with the centre of A on the side sa (left for ccw):
    // p = centre - s r perp(u), and D = L u + k perp(u) with k = sb rb - sa ra.
    const double k = sb * B.r - sa * A.r;
    if (d2 <= k * k + 1e-18) return;
    const double L = std::sqrt(d2 - k * k);
    const Vec2 u = (L * D - k * perp(D)) / d2;
    const Vec2 pa = A.c - sa * A.r * perp(u);
    const Vec2 pb = B.c - sb * B.r * perp(u);
    // An end inside its own rounded rectangle: segmentFree would reject the tangent.
    if ((A.rect >= 0 && obs_.insideInflatedRect(A.rect, pa)) || (B.rect >= 0 && obs_.insideInflatedRect(B.rect, pb)))
      return;
    Tangent t;
    t.len = L;
    if (!reversed) {
      t.p_from = pa, t.p_to = pb, t.to = b, t.to_dir = static_cast<signed char>(sb);
      t.angle_from = angleOn(A, pa);
    } else {
      t.p_from = pb, t.p_to = pa, t.to = a, t.to_dir = static_cast<signed char>(-sa);
      t.angle_from = angleOn(B, pb);
    }
    tangents_.push_back(t);
  }

  const InflatedObstacles& obs_;
  std::vector<Circle> circles_;
  std::vector<std::pair<int, int>> range_;  ///< per (circle, direction + 1)
  std::vector<Tangent> tangents_;
};

/// Circles: 0 start, 1 goal (radius 0), then the rectangles' corners, then the discs.
std::vector<Circle> circlesOf(const InflatedObstacles& obs, const Vec2& start, const Vec2& goal) {
  std::vector<Circle> circles{{start, 0.0, -1, -1}, {goal, 0.0, -1, -1}};
  const double r = obs.radius();
  for (std::size_t i = 0; i < obs.rects().size(); ++i)
    for (int k = 0; k < 4; ++k) circles.push_back({obs.rects()[i].corner(k), r, -1, static_cast<int>(i)});
  for (std::size_t i = 0; i < obs.discs().size(); ++i)
    circles.push_back({obs.discs()[i].centre_m, obs.discs()[i].radius_m, static_cast<int>(i), -1});
  return circles;
}

/// A candidate edge: from the arrival point of tangent `parent` (-1: the start) along an arc of
/// `sweep` on that circle, then along tangent `tangent`; g is the length at its far end.
struct Entry {
  double f, g;
  int tangent, parent;
  double sweep;
  bool operator>(const Entry& o) const {
    if (f != o.f) return f > o.f;
    if (tangent != o.tangent) return tangent > o.tangent;
    return parent > o.parent;
  }
};

/// A* over the lazy graph; returns the id of the closed tangent that reaches the goal, or -1.
int search(const InflatedObstacles& obs, LazyGraph& graph, const Vec2& goal, const ExactPathOptions& options,
           ExactPath& stats, bool& timed_out) {
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  auto h = [&](const Tangent& t) { return (goal - t.p_to).norm(); };
  auto push = [&](int id, int parent, double g_here, double sweep) {
    const Tangent& t = graph.tangent(id);
    const double g = g_here + t.len;
    open.push({g + h(t), g, id, parent, sweep});
  };
  {
    const auto [first, last] = graph.leaving(0, 0);
    for (int id = first; id < last; ++id) push(id, -1, 0.0, 0.0);
  }
  const auto t0 = std::chrono::steady_clock::now();
  const bool limited = std::isfinite(options.time_limit_s);
  for (std::size_t pops = 0; !open.empty(); ++pops) {
    if (limited && (pops & 63) == 0 &&
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() >= options.time_limit_s) {
      timed_out = true;
      return -1;
    }
    const Entry e = open.top();
    open.pop();
    if (graph.tangent(e.tangent).closed) continue;
    if (e.parent >= 0) {  // the arc on the parent's arrival circle
      const Tangent& p = graph.tangent(e.parent);
      const Circle& C = graph.circle(p.to);
      ++stats.arcs_checked;
      if (!obs.arcFree(C.c, C.r, p.angle_to, e.sweep, C.disc)) continue;
    }
    Tangent& t = graph.tangent(e.tangent);
    if (t.seg < 0) {
      ++stats.segments_checked;
      t.seg = obs.segmentFree(t.p_from, t.p_to) ? 1 : 0;
    }
    if (t.seg == 0) continue;
    t.closed = true;
    t.g = e.g;
    t.prev = e.parent;
    if (t.to == 1) return e.tangent;
    const Circle& C = graph.circle(t.to);
    t.angle_to = angleOn(C, t.p_to);
    const int dir = t.to_dir;
    const double g_in = t.g, angle_in = t.angle_to;
    const auto [first, last] = graph.leaving(t.to, dir);  // may grow the tangent store: no references kept
    for (int id = first; id < last; ++id) {
      const Tangent& o = graph.tangent(id);
      if (o.closed || o.seg == 0) continue;
      const double sweep = sweepOf(dir, angle_in, o.angle_from);
      push(id, e.tangent, g_in + C.r * std::abs(sweep), sweep);
    }
  }
  return -1;
}

/// Start, tangent points, goal, with every arc replaced by its circumscribed polygon.
std::vector<Vec2> polylineOf(LazyGraph& graph, int target, const Vec2& start, const Vec2& goal, double arc_step_rad) {
  std::vector<int> chain;
  for (int id = target; id >= 0; id = graph.tangent(id).prev) chain.push_back(id);
  std::reverse(chain.begin(), chain.end());
  std::vector<Vec2> poly{start};
  auto push = [&](const Vec2& p) {
    if ((p - poly.back()).norm() > 1e-9) poly.push_back(p);
  };
  for (std::size_t k = 0; k < chain.size(); ++k) {
    const Tangent& b = graph.tangent(chain[k]);
    if (k > 0) {  // the arc on the previous tangent's arrival circle
      const Tangent& a = graph.tangent(chain[k - 1]);
      const Circle& C = graph.circle(a.to);
      const double sweep = sweepOf(a.to_dir, a.angle_to, b.angle_from);
      // Circumscribed polygon: vertices at the mid-angles on radius rho / cos(step / 2), so every
      // chord is tangent to the circle and the polyline never enters the inflated obstacle.
      const int steps = static_cast<int>(std::ceil(std::abs(sweep) / arc_step_rad - 1e-9));
      if (steps > 0) {
        const double step = sweep / steps;
        const double rv = C.r / std::cos(0.5 * step);
        for (int s = 0; s < steps; ++s) {
          const double th = a.angle_to + (s + 0.5) * step;
          push(C.c + rv * Vec2(std::cos(th), std::sin(th)));
        }
      }
      push(b.p_from);
    }
    push(b.p_to);
  }
  push(goal);
  return poly;
}

}  // namespace

double polylineLength(const std::vector<Vec2>& path) {
  double len = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) len += (path[i] - path[i - 1]).norm();
  return len;
}

std::optional<ExactPath> exactShortestPath(const world::World& world, const Vec2& start, const Vec2& goal,
                                           double radius_m, double robot_height_m) {
  return exactShortestPath(InflatedObstacles(world, radius_m, robot_height_m), start, goal);
}

std::optional<ExactPath> exactShortestPath(const InflatedObstacles& obs, const Vec2& start, const Vec2& goal,
                                           const ExactPathOptions& options) {
  return searchExactShortestPath(obs, start, goal, options).path;
}

ExactSearch searchExactShortestPath(const InflatedObstacles& obs, const Vec2& start, const Vec2& goal,
                                    const ExactPathOptions& options) {
  ExactSearch out;
  if (!obs.pointFree(start) || !obs.pointFree(goal)) return out;
  LazyGraph graph(obs, circlesOf(obs, start, goal));
  ExactPath result;
  const int target = search(obs, graph, goal, options, result, out.timed_out);
  result.tangents = graph.size();
  if (target < 0) return out;
  result.length_m = graph.tangent(target).g;
  result.provably_optimal = !obs.touchesBounds();
  result.polyline = polylineOf(graph, target, start, goal, options.arc_step_rad);
  out.path = std::move(result);
  return out;
}

}  // namespace ibis::planning
