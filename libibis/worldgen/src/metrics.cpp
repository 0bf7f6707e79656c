// Difficulty metrics of a world (generator.h, computeMetrics).
#include <cmath>

#include "ibis/planning/clearance.h"
#include "ibis/planning/visibility_graph.h"
#include "ibis/world/contact.h"
#include "ibis/worldgen/generator.h"

namespace ibis::worldgen {
namespace {

constexpr double kClearanceStep_m = 0.1;
constexpr double kClearanceSearch_m = 10.0;
constexpr int kRays = 72;
constexpr double kRayStep_m = 0.05;
constexpr double kRayLength_m = 10.0;
constexpr double kTurnMerge_m = 1.0;
constexpr double kTurnMin_rad = 15.0 * M_PI / 180.0;

/// A point-sized body of the robot's height: contact and clearance of a point with the obstacles
/// the robot can hit.
Footprint pointBody(const Footprint& fp) { return Footprint{1e-6, 1e-6, fp.height_m, 0.0}; }

void clearanceAlong(const world::ContactChecker& checker, const Footprint& point, const std::vector<Vec2>& path,
                    world::GeneratedInfo& info) {
  double min_m = kClearanceSearch_m, sum_m = 0.0;
  long n = 0;
  auto sample = [&](const Vec2& p) {
    const double c = checker.clearance(Pose2{p.x(), p.y(), 0.0}, point, kClearanceSearch_m);
    min_m = std::min(min_m, c);
    sum_m += c;
    ++n;
  };
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const Vec2 d = path[i + 1] - path[i];
    const long steps = std::max(1L, static_cast<long>(std::ceil(d.norm() / kClearanceStep_m)));
    for (long k = 0; k < steps; ++k) sample(path[i] + d * (static_cast<double>(k) / static_cast<double>(steps)));
  }
  sample(path.back());
  info.min_clearance_m = min_m;
  info.mean_clearance_m = sum_m / static_cast<double>(n);
}

double dispersion(const world::ContactChecker& checker, const Footprint& point, const Vec2& centre) {
  long switches = 0;
  const int samples = static_cast<int>(std::lround(kRayLength_m / kRayStep_m));
  for (int r = 0; r < kRays; ++r) {
    const double a = 2.0 * M_PI * r / kRays;
    const Vec2 u(std::cos(a), std::sin(a));
    bool prev = checker.inContact(Pose2{centre.x(), centre.y(), 0.0}, point);
    for (int k = 1; k <= samples; ++k) {
      const Vec2 p = centre + u * (k * kRayStep_m);
      const bool occ = checker.inContact(Pose2{p.x(), p.y(), 0.0}, point);
      switches += occ != prev ? 1 : 0;
      prev = occ;
    }
  }
  return static_cast<double>(switches) / kRays;
}

int turns(const std::vector<Vec2>& path) {
  int count = 0;
  double run_rad = 0.0;
  int run_sign = 0;
  double since_m = 0.0;  // length since the last turning vertex
  for (std::size_t i = 1; i + 1 < path.size(); ++i) {
    const Vec2 a = path[i] - path[i - 1], b = path[i + 1] - path[i];
    const double turn = std::atan2(a.x() * b.y() - a.y() * b.x(), a.dot(b));
    since_m += a.norm();
    if (std::abs(turn) < 1e-9) continue;
    const int sign = turn > 0 ? 1 : -1;
    if (sign != run_sign || since_m > kTurnMerge_m) {
      count += std::abs(run_rad) >= kTurnMin_rad ? 1 : 0;
      run_rad = 0.0;
      run_sign = sign;
    }
    run_rad += turn;
    since_m = 0.0;
  }
  return count + (std::abs(run_rad) >= kTurnMin_rad ? 1 : 0);
}

}  // namespace

bool computeMetrics(const world::World& world, const Footprint& footprint, world::GeneratedInfo& info) {
  const Vec2 start = world.start.position();
  const auto path =
      planning::exactShortestPath(world, start, world.goal_m, planning::footprintRadius(footprint), footprint.height_m);
  if (!path) return false;
  info.optimum_length_m = path->length_m;
  info.straight_line_m = (world.goal_m - start).norm();
  info.path_ratio = info.optimum_length_m / info.straight_line_m;
  const world::ContactChecker checker(world);
  const Footprint point = pointBody(footprint);
  clearanceAlong(checker, point, path->polyline, info);
  info.dispersion = dispersion(checker, point, 0.5 * (start + world.goal_m));
  info.turns = turns(path->polyline);
  return true;
}

}  // namespace ibis::worldgen
