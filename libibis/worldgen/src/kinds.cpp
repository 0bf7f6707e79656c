// The nine layouts of generator.h. Start at the origin facing +x unless a kind says otherwise;
// D is the difficulty in [0, 1].
#include <algorithm>
#include <cmath>
#include <vector>

#include "builder.h"
#include "kinds.h"

namespace ibis::worldgen::detail {
namespace {

constexpr double kWallThickness_m = 0.3;
constexpr double kWallHeight_m = 1.2;

/// A point the random obstacles keep away from (the start, the goal, a gap).
struct KeepOut {
  Vec2 p;
  double r_m;
};

/// n random cylinders (r 0.2..0.5 m) and boxes (0.3..1.2 m, any yaw) in [x0, x1] x [y0, y1], each
/// clear of the keep-out discs (by its own size). Draws a fixed number of candidates per obstacle.
void addField(Builder& b, Rng& rng, int n, double x0, double x1, double y0, double y1,
              const std::vector<KeepOut>& keep) {
  for (int i = 0; i < n; ++i) {
    for (int tries = 0; tries < 20; ++tries) {
      const double x = rng.uniform(x0, x1), y = rng.uniform(y0, y1);
      const bool cylinder = rng.bernoulli(0.5);
      const double a = rng.uniform(0.3, 1.2), c = rng.uniform(0.3, 1.2), yaw = rng.uniform(0.0, 180.0);
      const double r = cylinder ? 0.4 * a + 0.08 : 0.5 * std::hypot(a, c);  // 0.2..0.56 m / half diagonal
      bool clear = true;
      for (const KeepOut& k : keep) clear = clear && (Vec2(x, y) - k.p).norm() > k.r_m + r;
      if (!clear) continue;
      if (cylinder)
        b.cylinder(x, y, 0.4 * a + 0.08);
      else
        b.box(x, y, a, c, yaw);
      break;
    }
  }
}

std::vector<KeepOut> endsOf(const Builder& b, double r_m = 1.6) {
  return {{b.w.start.position(), r_m}, {b.w.goal_m, r_m}};
}

}  // namespace

void field(Builder& b, Rng& rng, double D) {
  const double L = 15.0;
  b.scenario(0, 0, 0, L, 0);
  b.bounds(-3, L + 3, -7, 7);
  addField(b, rng, 8 + static_cast<int>(std::lround(32.0 * D)), 2.0, L - 2.0, -5.5, 5.5, endsOf(b));
}

void corridor(Builder& b, Rng& rng, double D) {
  const double w = 2.8 - 1.2 * D, t = kWallThickness_m, cap = 1.2;
  const int bends = static_cast<int>(std::lround(4.0 * D));
  // Legs alternate +x and +-y; each y leg is separated from the next by an x leg of 4+ m.
  std::vector<Vec2> dir, from;
  std::vector<double> len;
  Vec2 p(0, 0);
  for (int i = 0; i <= bends; ++i) {
    const Vec2 d = i % 2 == 0 ? Vec2(1, 0) : Vec2(0, rng.bernoulli(0.5) ? 1.0 : -1.0);
    const double l = cm(i % 2 == 0 ? rng.uniform(4.0, 6.0) : rng.uniform(3.0, 5.0));
    dir.push_back(d);
    from.push_back(p);
    len.push_back(l);
    p += d * l;
  }
  const std::size_t m = dir.size();
  double x0 = -cap - t, x1 = -cap - t, y0 = 0, y1 = 0;
  for (std::size_t i = 0; i < m; ++i) {
    const Vec2 n(-dir[i].y(), dir[i].x());
    for (const double s : {1.0, -1.0}) {
      // Along-range of the wall on side s: caps at the two ends; at a bend the inner wall stops
      // where the next leg's free strip begins and the outer one runs on to close the corner.
      double a0 = -(cap + t), a1 = len[i] + cap + t;
      if (i > 0) a0 = (n * s).dot(-dir[i - 1]) > 0.5 ? 0.5 * w : -(0.5 * w + t);
      if (i + 1 < m) a1 = (n * s).dot(dir[i + 1]) > 0.5 ? len[i] - 0.5 * w : len[i] + 0.5 * w + t;
      const Vec2 c0 = from[i] + dir[i] * a0 + n * (s * 0.5 * w), c1 = from[i] + dir[i] * a1 + n * (s * (0.5 * w + t));
      b.boxSpan(std::min(c0.x(), c1.x()), std::max(c0.x(), c1.x()), std::min(c0.y(), c1.y()), std::max(c0.y(), c1.y()),
                kWallHeight_m);
      x0 = std::min({x0, c0.x(), c1.x()}), x1 = std::max({x1, c0.x(), c1.x()});
      y0 = std::min({y0, c0.y(), c1.y()}), y1 = std::max({y1, c0.y(), c1.y()});
    }
  }
  // End caps across the first and the last leg.
  const Vec2 nl(-dir[m - 1].y(), dir[m - 1].x());
  const Vec2 s0 = Vec2(-cap - t, -0.5 * w - t), s1 = Vec2(-cap, 0.5 * w + t);
  b.boxSpan(s0.x(), s1.x(), s0.y(), s1.y(), kWallHeight_m);
  const Vec2 e0 = p + dir[m - 1] * cap - nl * (0.5 * w + t), e1 = p + dir[m - 1] * (cap + t) + nl * (0.5 * w + t);
  b.boxSpan(std::min(e0.x(), e1.x()), std::max(e0.x(), e1.x()), std::min(e0.y(), e1.y()), std::max(e0.y(), e1.y()),
            kWallHeight_m);
  b.scenario(0, 0, 0, p.x(), p.y());
  b.bounds(x0 - 2.0, x1 + 2.0, y0 - 2.0, y1 + 2.0);
}

void gapWall(Builder& b, Rng& rng, double D) {
  const double L = 14.0, half_y = 8.0, x = 7.0, g = 3.2 - 1.6 * D;
  const double yc = cm(rng.uniform(-1.0, 1.0) * (1.0 + 3.0 * D));
  b.scenario(0, 0, 0, L, 0);
  b.bounds(-3, L + 3, -half_y, half_y);
  b.boxSpan(x - 0.15, x + 0.15, -half_y, yc - 0.5 * g, kWallHeight_m);
  b.boxSpan(x - 0.15, x + 0.15, yc + 0.5 * g, half_y, kWallHeight_m);
  std::vector<KeepOut> keep = endsOf(b);
  keep.push_back({Vec2(x, yc), 0.5 * g + 1.6});
  addField(b, rng, static_cast<int>(std::lround(6.0 * D)), 2.0, L - 2.0, -6.0, 6.0, keep);
}

void uTrap(Builder& b, Rng& rng, double D) {
  const double L = 16.0, t = 0.4, inner_w = 3.0 + 2.0 * D, depth = 2.5 + 3.0 * D, xb = 9.5 + 1.5 * D;
  const double yo = cm(rng.uniform(-1.0, 1.0) * (1.0 - D));
  b.scenario(0, 0, 0, L, 0);
  b.bounds(-3, L + 3, -8, 8);
  b.boxSpan(xb, xb + t, yo - 0.5 * inner_w - t, yo + 0.5 * inner_w + t, kWallHeight_m);
  b.boxSpan(xb - depth, xb, yo + 0.5 * inner_w, yo + 0.5 * inner_w + t, kWallHeight_m);
  b.boxSpan(xb - depth, xb, yo - 0.5 * inner_w - t, yo - 0.5 * inner_w, kWallHeight_m);
}

void longWall(Builder& b, Rng& rng, double D) {
  const double L = 14.0, x = 7.0, wl = 6.0 + 10.0 * D;
  const double yc = cm(rng.uniform(-1.0, 1.0) * 0.25 * wl * (1.0 - D));
  const double half_y = 0.5 * wl + std::abs(yc) + 4.0;
  b.scenario(0, 0, 0, L, 0);
  b.bounds(-3, L + 3, -half_y, half_y);
  b.boxSpan(x - 0.15, x + 0.15, yc - 0.5 * wl, yc + 0.5 * wl, kWallHeight_m);
}

void ditch(Builder& b, Rng& rng, double D) {
  const double L = 14.0, wd = 4.0 + 8.0 * D, ld = 1.5 + 1.5 * D;
  const double yc = cm(rng.uniform(-1.0, 1.0) * 1.5 * (1.0 - D));
  const double half_y = 0.5 * wd + 5.0;
  b.scenario(0, 0, 0, L, 0);
  b.bounds(-3, L + 3, -half_y, half_y);
  b.hole(6.0, yc, ld, wd, rng.uniform(-20.0, 20.0) * D, 1.0);
  if (D >= 0.5) b.hole(10.5, -yc + rng.uniform(-1.0, 1.0), 1.2, 0.5 * wd, 0.0, 1.0);
}

void overhang(Builder& b, Rng& rng, double D) {
  const double L = 14.0;
  b.scenario(0, 0, 0, L, 0);
  b.bounds(-3, L + 3, -7, 7);
  const int n = 1 + static_cast<int>(std::lround(2.0 * D));
  for (int i = 0; i < n; ++i) {
    const double x = 4.0 + (L - 8.0) * (n == 1 ? 0.5 : static_cast<double>(i) / (n - 1));
    b.box(x, rng.uniform(-1.0, 1.0), rng.uniform(0.6, 1.5), rng.uniform(2.5, 4.0), rng.uniform(-30.0, 30.0), 0.3, 0.7);
  }
  // A beam above the robot's top: no obstacle, only a distraction for the up-tilted rangefinder.
  b.box(rng.uniform(3.0, L - 3.0), rng.uniform(-3.0, 3.0), 1.0, 3.0, rng.uniform(0.0, 180.0), 0.3, 1.3);
}

void reversedStart(Builder& b, Rng& rng, double D) {
  const double L = 10.0 + 4.0 * D;
  b.scenario(0, 0, 180.0 + rng.uniform(-1.0, 1.0) * 60.0 * (1.0 - D), L, 0);
  b.bounds(-5, L + 3, -7, 7);
  const double side = rng.bernoulli(0.5) ? 1.0 : -1.0;
  b.box(rng.uniform(-0.5, 0.5), side * (0.85 + 0.6 + 0.8 * (1.0 - D)), 1.2, 1.2, 0.0);
  addField(b, rng, 2 + static_cast<int>(std::lround(6.0 * D)), 2.5, L - 2.0, -5.0, 5.0, endsOf(b, 2.0));
}

void thinWallGoal(Builder& b, Rng& rng, double D) {
  const double L = 14.0, wl = 4.0 + 6.0 * D, x = L - (1.2 + D);
  const double yc = cm(rng.uniform(-0.5, 0.5) * (1.0 - D));
  b.scenario(0, 0, 0, L, 0);
  b.bounds(-3, L + 3, -(0.5 * wl + 4.0), 0.5 * wl + 4.0);
  b.boxSpan(x - 0.05, x + 0.05, yc - 0.5 * wl, yc + 0.5 * wl, kWallHeight_m);
  std::vector<KeepOut> keep = endsOf(b);
  keep.push_back({Vec2(x, yc), 0.5 * wl + 1.0});
  addField(b, rng, 3 + static_cast<int>(std::lround(12.0 * D)), 2.0, x - 1.5, -0.5 * wl - 2.0, 0.5 * wl + 2.0, keep);
}

}  // namespace ibis::worldgen::detail
