#include "ibis/planning/visibility_graph.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

#include "geom.h"

namespace ibis::planning {
namespace {

using detail::wrapTwoPi;

struct Circle {
  Vec2 c;
  double r{0.0};
  int disc{-1};  ///< index into InflatedObstacles::discs() (skipped in its own arc checks)
};

/// A tangent point on a circle, travelled in direction dir (+1 ccw, -1 cw, 0 on a point).
struct Node {
  int circle{0};
  int dir{0};
  bool incoming{false};  ///< reached by a tangent (true) or leaving along one (false)
  double angle{0.0};
  Vec2 p;
  int tangent_to{-1};    ///< out-node: the in-node its tangent reaches
  double tangent_len{0.0};
};

inline Vec2 perp(const Vec2& v) { return {-v.y(), v.x()}; }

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
  if (!obs.pointFree(start) || !obs.pointFree(goal)) return std::nullopt;

  // Circles: 0 start, 1 goal (radius 0), then the rectangles' corners, then the discs.
  std::vector<Circle> circles{{start, 0.0, -1}, {goal, 0.0, -1}};
  const double r = obs.radius();
  for (const auto& rect : obs.rects())
    for (int k = 0; k < 4; ++k) circles.push_back({rect.corner(k), r, -1});
  for (std::size_t i = 0; i < obs.discs().size(); ++i)
    circles.push_back({obs.discs()[i].centre_m, obs.discs()[i].radius_m, static_cast<int>(i)});
  const int n_circles = static_cast<int>(circles.size());

  std::vector<Node> nodes;
  std::vector<std::vector<int>> out_nodes(n_circles);  // per circle, out-nodes (arc targets)
  ExactPath result;

  auto addTangent = [&](int i, int si, const Vec2& pi, int j, int sj, const Vec2& pj, double len) {
    if (i == 1 || j == 0) return;  // nothing leaves the goal or enters the start
    Node in{j, sj, true, std::atan2(pj.y() - circles[j].c.y(), pj.x() - circles[j].c.x()), pj, -1, 0.0};
    Node out{i, si, false, std::atan2(pi.y() - circles[i].c.y(), pi.x() - circles[i].c.x()), pi, -1, len};
    nodes.push_back(in);
    out.tangent_to = static_cast<int>(nodes.size()) - 1;
    nodes.push_back(out);
    out_nodes[i].push_back(static_cast<int>(nodes.size()) - 1);
  };

  for (int i = 0; i < n_circles; ++i) {
    for (int j = i + 1; j < n_circles; ++j) {
      const Circle& A = circles[i];
      const Circle& B = circles[j];
      const Vec2 D = B.c - A.c;
      const double d2 = D.squaredNorm();
      if (d2 < 1e-18) continue;
      const int dirs_a = A.r > 0.0 ? 2 : 1, dirs_b = B.r > 0.0 ? 2 : 1;
      for (int ia = 0; ia < dirs_a; ++ia) {
        for (int ib = 0; ib < dirs_b; ++ib) {
          const int sa = A.r > 0.0 ? (ia == 0 ? 1 : -1) : 0;
          const int sb = B.r > 0.0 ? (ib == 0 ? 1 : -1) : 0;
          // Travel direction u from A to B with the centre of A on the side sa (left for ccw):
          // p = centre - s r perp(u), and D = L u + k perp(u) with k = sb rb - sa ra.
          const double k = sb * B.r - sa * A.r;
          if (d2 <= k * k + 1e-18) continue;
          const double L = std::sqrt(d2 - k * k);
          const Vec2 u = (L * D - k * perp(D)) / d2;
          const Vec2 pa = A.c - sa * A.r * perp(u);
          const Vec2 pb = B.c - sb * B.r * perp(u);
          if (!obs.segmentFree(pa, pb)) continue;
          ++result.tangents;
          addTangent(i, sa, pa, j, sb, pb, L);
          addTangent(j, -sb, pb, i, -sa, pa, L);  // the same segment travelled from B to A
        }
      }
    }
  }

  // A* over nodes. Out-nodes of the start are the sources; any in-node on the goal is the target.
  const std::size_t n = nodes.size();
  std::vector<double> g(n, std::numeric_limits<double>::infinity());
  std::vector<int> prev(n, -1);
  std::vector<char> closed(n, 0);
  using Item = std::pair<double, int>;  // (f = g + h, node)
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  auto h = [&](int id) { return (goal - nodes[id].p).norm(); };
  for (int id : out_nodes[0]) {
    g[id] = 0.0;
    open.push({h(id), id});
  }
  int target = -1;
  while (!open.empty()) {
    const int id = open.top().second;
    open.pop();
    if (closed[id]) continue;
    closed[id] = 1;
    const Node& nd = nodes[id];
    if (nd.incoming && nd.circle == 1) {
      target = id;
      break;
    }
    auto relax = [&](int to, double cost) {
      const double gn = g[id] + cost;
      if (gn < g[to]) {
        g[to] = gn;
        prev[to] = id;
        open.push({gn + h(to), to});
      }
    };
    if (!nd.incoming) {
      relax(nd.tangent_to, nd.tangent_len);
      continue;
    }
    // Arcs on this circle in the same turning direction, checked only when they would improve.
    const Circle& C = circles[nd.circle];
    for (int to : out_nodes[nd.circle]) {
      const Node& o = nodes[to];
      if (o.dir != nd.dir || closed[to]) continue;
      double sweep = o.dir * wrapTwoPi(o.dir * (o.angle - nd.angle));
      if (std::abs(sweep) > 2.0 * kPi - 1e-9) sweep = 0.0;  // the same point up to rounding
      const double cost = C.r * std::abs(sweep);
      if (g[id] + cost >= g[to]) continue;
      ++result.arcs_checked;
      if (!obs.arcFree(C.c, C.r, nd.angle, sweep, C.disc)) continue;
      relax(to, cost);
    }
  }
  if (target < 0) return std::nullopt;

  std::vector<int> chain;
  for (int id = target; id >= 0; id = prev[id]) chain.push_back(id);
  std::reverse(chain.begin(), chain.end());
  result.length_m = g[target];
  result.provably_optimal = !obs.touchesBounds();
  result.polyline.push_back(start);
  auto push = [&](const Vec2& p) {
    if ((p - result.polyline.back()).norm() > 1e-9) result.polyline.push_back(p);
  };
  for (std::size_t k = 1; k < chain.size(); ++k) {
    const Node& a = nodes[chain[k - 1]];
    const Node& b = nodes[chain[k]];
    if (a.incoming && !b.incoming) {  // an arc on a's circle
      const Circle& C = circles[a.circle];
      double sweep = b.dir * wrapTwoPi(b.dir * (b.angle - a.angle));
      if (std::abs(sweep) > 2.0 * kPi - 1e-9) sweep = 0.0;
      // Circumscribed polygon: vertices at the mid-angles on radius rho / cos(step / 2), so every
      // chord is tangent to the circle and the polyline never enters the inflated obstacle.
      const int steps = static_cast<int>(std::ceil(std::abs(sweep) / options.arc_step_rad - 1e-9));
      if (steps > 0) {
        const double step = sweep / steps;
        const double rv = C.r / std::cos(0.5 * step);
        for (int s = 0; s < steps; ++s) {
          const double th = a.angle + (s + 0.5) * step;
          push(C.c + rv * Vec2(std::cos(th), std::sin(th)));
        }
      }
    }
    push(b.p);
  }
  push(goal);
  return result;
}

}  // namespace ibis::planning
