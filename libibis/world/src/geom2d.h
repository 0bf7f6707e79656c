#pragma once
/// Private 2D helpers shared by the world module (loader, ray caster, contact checker).
/// Oriented rectangles are stored with their yaw's cosine/sine so the hot paths never call trig.
#include <algorithm>
#include <cmath>
#include <limits>

#include "ibis/core/geometry.h"

namespace ibis::world::detail {

struct OrientedRect {
  double cx{0.0}, cy{0.0};  ///< centre in W
  double c{1.0}, s{0.0};    ///< cos/sin of the yaw
  double hx{0.5}, hy{0.5};  ///< half extents along the rectangle's own x and y
};

inline OrientedRect makeRect(double cx, double cy, double yaw_rad, double length_m, double width_m) {
  return OrientedRect{cx, cy, std::cos(yaw_rad), std::sin(yaw_rad), 0.5 * length_m, 0.5 * width_m};
}

/// Point (px, py) in W expressed in the rectangle's frame.
inline void toLocal(const OrientedRect& r, double px, double py, double& lx, double& ly) {
  const double dx = px - r.cx, dy = py - r.cy;
  lx = r.c * dx + r.s * dy;
  ly = -r.s * dx + r.c * dy;
}

/// Distance from a point to the solid rectangle (0 inside).
inline double pointRectDistance(const OrientedRect& r, double px, double py) {
  double lx, ly;
  toLocal(r, px, py, lx, ly);
  const double ex = std::max(std::abs(lx) - r.hx, 0.0);
  const double ey = std::max(std::abs(ly) - r.hy, 0.0);
  return std::sqrt(ex * ex + ey * ey);
}

inline bool pointInRect(const OrientedRect& r, double px, double py, double eps = 0.0) {
  double lx, ly;
  toLocal(r, px, py, lx, ly);
  return std::abs(lx) <= r.hx + eps && std::abs(ly) <= r.hy + eps;
}

/// Half-width of the rectangle's projection on the unit axis (ax, ay).
inline double projectedRadius(const OrientedRect& r, double ax, double ay) {
  return r.hx * std::abs(r.c * ax + r.s * ay) + r.hy * std::abs(-r.s * ax + r.c * ay);
}

/// Separating axis theorem for two oriented rectangles; touching (gap <= eps) counts as overlap.
inline bool rectsOverlap(const OrientedRect& a, const OrientedRect& b, double eps = 1e-9) {
  const double dx = b.cx - a.cx, dy = b.cy - a.cy;
  const double axes[4][2] = {{a.c, a.s}, {-a.s, a.c}, {b.c, b.s}, {-b.s, b.c}};
  for (const auto& ax : axes) {
    const double d = std::abs(dx * ax[0] + dy * ax[1]);
    if (d > projectedRadius(a, ax[0], ax[1]) + projectedRadius(b, ax[0], ax[1]) + eps) return false;
  }
  return true;
}

/// The four corners of the rectangle in W.
inline void corners(const OrientedRect& r, double out[4][2]) {
  const double ux = r.c * r.hx, uy = r.s * r.hx;    // half length along the rect's x
  const double vx = -r.s * r.hy, vy = r.c * r.hy;   // half width along the rect's y
  out[0][0] = r.cx + ux + vx, out[0][1] = r.cy + uy + vy;
  out[1][0] = r.cx - ux + vx, out[1][1] = r.cy - uy + vy;
  out[2][0] = r.cx - ux - vx, out[2][1] = r.cy - uy - vy;
  out[3][0] = r.cx + ux - vx, out[3][1] = r.cy + uy - vy;
}

/// Exact distance between two solid rectangles: 0 when they overlap; otherwise the closest pair
/// of two disjoint convex polygons always includes a vertex of one of them, so the minimum of the
/// eight vertex-to-rectangle distances is exact.
inline double rectRectDistance(const OrientedRect& a, const OrientedRect& b) {
  if (rectsOverlap(a, b)) return 0.0;  // same 1e-9 touching tolerance as the contact test
  double ca[4][2], cb[4][2];
  corners(a, ca);
  corners(b, cb);
  double d = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 4; ++i) {
    d = std::min(d, pointRectDistance(b, ca[i][0], ca[i][1]));
    d = std::min(d, pointRectDistance(a, cb[i][0], cb[i][1]));
  }
  return d;
}

/// Distance from a solid rectangle to a solid disc (0 when they overlap).
inline double rectCircleDistance(const OrientedRect& r, double cx, double cy, double radius) {
  const double d = pointRectDistance(r, cx, cy) - radius;
  return d <= 1e-9 ? 0.0 : d;  // same touching tolerance as the contact test
}

/// Axis-aligned bounding box half extents of the rectangle.
inline void rectAabbHalf(const OrientedRect& r, double& ex, double& ey) {
  ex = std::abs(r.c) * r.hx + std::abs(r.s) * r.hy;
  ey = std::abs(r.s) * r.hx + std::abs(r.c) * r.hy;
}

}  // namespace ibis::world::detail
