// The lazy exact planner against an independent brute force: the whole visibility graph (every
// tangent of every pair of circles, each tested against every obstacle, no spatial index, no
// pruning) searched by Dijkstra, on random small worlds. Both must give the same length.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <queue>
#include <vector>

#include "ibis/planning/visibility_graph.h"
#include "planning_worlds.h"

namespace ibis::planning {
namespace {

struct OracleNode {
  int circle, dir;
  bool incoming;
  double angle;
  int tangent_to{-1};
  double tangent_len{0.0};
};

double wrap2pi(double a) {
  a = std::fmod(a, 2.0 * kPi);
  return a < 0.0 ? a + 2.0 * kPi : a;
}

/// Shortest start-goal length over the full graph (infinity: no path).
double bruteForceOptimum(const InflatedObstacles& obs, const Vec2& start, const Vec2& goal) {
  if (!obs.pointFree(start) || !obs.pointFree(goal)) return std::numeric_limits<double>::infinity();
  struct C {
    Vec2 c;
    double r;
    int disc;
  };
  std::vector<C> cs{{start, 0.0, -1}, {goal, 0.0, -1}};
  for (const auto& rc : obs.rects())
    for (int k = 0; k < 4; ++k) cs.push_back({rc.corner(k), obs.radius(), -1});
  for (std::size_t i = 0; i < obs.discs().size(); ++i) cs.push_back({obs.discs()[i].centre_m, obs.discs()[i].radius_m, int(i)});
  std::vector<OracleNode> nodes;
  for (int i = 0; i < int(cs.size()); ++i) {
    for (int j = 0; j < int(cs.size()); ++j) {
      if (i == j || i == 1 || j == 0) continue;
      for (int sa : cs[i].r > 0 ? std::vector<int>{1, -1} : std::vector<int>{0}) {
        for (int sb : cs[j].r > 0 ? std::vector<int>{1, -1} : std::vector<int>{0}) {
          // Directed tangent from circle i (centre on side sa) to circle j (side sb).
          const Vec2 D = cs[j].c - cs[i].c;
          const double k = sb * cs[j].r - sa * cs[i].r, d2 = D.squaredNorm();
          if (d2 <= k * k + 1e-12) continue;
          const double L = std::sqrt(d2 - k * k);
          const Vec2 n(-D.y(), D.x());
          const Vec2 u = (L * D - k * n) / d2, pu(-u.y(), u.x());
          const Vec2 pa = cs[i].c - sa * cs[i].r * pu, pb = cs[j].c - sb * cs[j].r * pu;
          if (!obs.segmentFree(pa, pb)) continue;
          nodes.push_back({j, sb, true, std::atan2(pb.y() - cs[j].c.y(), pb.x() - cs[j].c.x())});
          nodes.push_back({i, sa, false, std::atan2(pa.y() - cs[i].c.y(), pa.x() - cs[i].c.x()), int(nodes.size()) - 1, L});
        }
      }
    }
  }
  std::vector<double> dist(nodes.size(), std::numeric_limits<double>::infinity());
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  for (int id = 0; id < int(nodes.size()); ++id)
    if (!nodes[id].incoming && nodes[id].circle == 0) dist[id] = 0.0, open.push({0.0, id});
  while (!open.empty()) {
    const auto [d, id] = open.top();
    open.pop();
    if (d > dist[id]) continue;
    const OracleNode& nd = nodes[id];
    if (nd.incoming && nd.circle == 1) return d;
    auto relax = [&](int to, double cost) {
      if (d + cost < dist[to]) dist[to] = d + cost, open.push({dist[to], to});
    };
    if (!nd.incoming) {
      relax(nd.tangent_to, nd.tangent_len);
      continue;
    }
    for (int to = 0; to < int(nodes.size()); ++to) {
      const OracleNode& o = nodes[to];
      if (o.incoming || o.circle != nd.circle || o.dir != nd.dir) continue;
      double sweep = o.dir * wrap2pi(o.dir * (o.angle - nd.angle));
      if (std::abs(sweep) > 2.0 * kPi - 1e-9) sweep = 0.0;
      if (obs.arcFree(cs[nd.circle].c, cs[nd.circle].r, nd.angle, sweep, cs[nd.circle].disc))
        relax(to, cs[nd.circle].r * std::abs(sweep));
    }
  }
  return std::numeric_limits<double>::infinity();
}

TEST(ExactShortestPathOracle, EqualsTheBruteForceGraphOnRandomWorlds) {
  int with_path = 0;
  for (std::uint64_t seed = 1; seed <= 24; ++seed) {
    const world::World w = testing::randomPlanningWorld(100 + seed, 5 + seed % 4, 3 + seed % 3);
    const double r = 0.5 + 0.05 * (seed % 6);
    const InflatedObstacles indexed(w, r, 0.95);
    const InflatedObstacles brute(w, r, 0.95, 0.0);  // no spatial index
    const Vec2 s = w.start.position(), g = w.goal_m;
    const double expected = bruteForceOptimum(brute, s, g);
    const auto p = exactShortestPath(indexed, s, g);
    if (!std::isfinite(expected)) {
      EXPECT_FALSE(p) << "seed " << seed;
      continue;
    }
    ASSERT_TRUE(p) << "seed " << seed;
    EXPECT_NEAR(p->length_m, expected, 1e-9 * expected) << "seed " << seed;
    EXPECT_LE(p->segments_checked, p->tangents);
    ++with_path;
  }
  EXPECT_GE(with_path, 18);  // most random worlds have a path: the comparison is not vacuous
}

TEST(ExactShortestPathOracle, TimeBudgetStopsTheSearch) {
  const world::World w = world::loadWorld(std::string(IBIS_SOURCE_DIR) + "/test/data/worlds/field1000.yaml");
  const InflatedObstacles obs(w, footprintRadius(Footprint{}), 0.95);
  ExactPathOptions o;
  o.time_limit_s = 0.0;  // already spent: the first check gives up
  const ExactSearch cut = searchExactShortestPath(obs, w.start.position(), w.goal_m, o);
  EXPECT_TRUE(cut.timed_out);
  EXPECT_FALSE(cut.path);
  const ExactSearch full = searchExactShortestPath(obs, w.start.position(), w.goal_m);
  EXPECT_FALSE(full.timed_out);
  ASSERT_TRUE(full.path);
  // Around small obstacles: longer than the straight line, by little.
  const double straight = (w.goal_m - w.start.position()).norm();
  EXPECT_GT(full.path->length_m, straight);
  EXPECT_LT(full.path->length_m, 1.05 * straight);
}

}  // namespace
}  // namespace ibis::planning
