#pragma once
/// Private 2D helpers of the planning module.
#include <algorithm>
#include <cmath>

#include "ibis/core/geometry.h"

namespace ibis::planning::detail {

/// Angle wrapped to [0, 2 pi).
inline double wrapTwoPi(double a) {
  a = std::fmod(a, 2.0 * kPi);
  return a < 0.0 ? a + 2.0 * kPi : a;
}

/// Is the direction th on the arc that starts at a0 and sweeps `sweep` (signed: > 0 ccw)?
/// A hair of slack (1e-12 rad) keeps the arc's own end points on it.
inline bool angleInSweep(double th, double a0, double sweep) {
  constexpr double slack = 1e-12;
  const double t = sweep >= 0.0 ? wrapTwoPi(th - a0) : wrapTwoPi(a0 - th);
  return t <= std::abs(sweep) + slack || t >= 2.0 * kPi - slack;
}

inline double pointSegmentDistance(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

}  // namespace ibis::planning::detail
