#pragma once
/// Robot-body contact and clearance with exact 2D geometry on the footprint rectangle, with a
/// height test against each obstacle's vertical extent (overhangs below the robot's top count).
#include <cstdint>
#include <memory>
#include <vector>

#include "ibis/core/geometry.h"
#include "ibis/core/sensor_specs.h"
#include "ibis/world/obstacle_grid.h"
#include "ibis/world/world.h"

namespace ibis::world {

struct Contact {
  int kind{0};   ///< 1 box, 2 cylinder, 3 hole (the body's centre is over a pit)
  int index{-1};
};

class ContactChecker {
 public:
  /// Keeps a reference to `world` (which must outlive it and not change). The queries are const but
  /// share a mutable visit stamp: use one checker per thread.
  explicit ContactChecker(const World& world, double cell_size_m = 2.0);
  /// Uses a shared grid (one per world, also used by a RayCaster).
  explicit ContactChecker(std::shared_ptr<const ObstacleGrid> grid);
  /// All obstacles that the footprint at X_WB overlaps (touching counts).
  [[nodiscard]] std::vector<Contact> contacts(const Pose2& X_WB, const Footprint& fp) const;
  [[nodiscard]] bool inContact(const Pose2& X_WB, const Footprint& fp) const;
  /// Smallest 2D distance from the footprint to any obstacle that it could hit (0 when in contact),
  /// searched up to `search_radius_m` (returns search_radius_m when nothing is closer).
  [[nodiscard]] double clearance(const Pose2& X_WB, const Footprint& fp, double search_radius_m = 20.0) const;
  /// Share of the footprint's area (0..1) that lies over holes, estimated on a regular grid of
  /// kHoleSamplesX x kHoleSamplesY points over the rectangle (exact for axis-aligned pits whose
  /// edges fall between sample rows; within 1/kHoleSamplesX otherwise).
  [[nodiscard]] double holeFraction(const Pose2& X_WB, const Footprint& fp) const;
  static constexpr int kHoleSamplesX = 26;
  static constexpr int kHoleSamplesY = 17;

 private:
  /// Calls f(id) once for every obstacle (either layer) registered in cells [ix0..ix1] x [iy0..iy1].
  template <class F>
  void forCells(int ix0, int ix1, int iy0, int iy1, std::uint32_t mark, F&& f) const;
  /// Calls f(id) for the obstacles outside the grid, then once for each one in the footprint's cells.
  template <class F>
  void forFootprintCells(double cx, double cy, double ex, double ey, F&& f) const;
  [[nodiscard]] std::uint32_t nextMark() const;

  std::shared_ptr<const ObstacleGrid> grid_;
  const World& world_;
  const GridIndex& index_;
  mutable std::vector<std::uint32_t> stamp_;  ///< visit marks (not thread safe: one checker per thread)
  mutable std::uint32_t stamp_counter_{0};
};

/// A lower bound on ContactChecker::clearance at a pose, from its exact value at another pose:
/// between the two no point of the footprint moves farther than |dp| + r |dyaw| (r: the
/// footprint's farthest corner from the body origin), and the distance to a fixed obstacle
/// changes by at most that (the clipping at the search radius keeps the bound). A caller that
/// wants only the minimum clearance along a path computes it exactly where the bound falls
/// below the minimum so far, and gets the same minimum bit for bit.
class ClearanceBound {
 public:
  explicit ClearanceBound(const Footprint& fp);
  /// The exact clearance at X_WB (a NaN keeps the bound at NaN: nothing is ever skipped).
  void set(const Pose2& X_WB, double clearance_m);
  /// True when the clearance at X_WB is certainly above `level_m` (false before the first set).
  [[nodiscard]] bool above(const Pose2& X_WB, double level_m) const;

 private:
  double corner_radius_m_;
  Pose2 X_last_;
  double clearance_last_m_;
};

/// ContactChecker::inContact for one footprint that moves a little between calls (the body, a
/// bumper strip), with the same answers at a fraction of the cost: a ClearanceBound proves "no
/// contact" at poses that cannot have reached an obstacle since the last probe; a probe is one
/// clearance query within kProbe_m. Close to an obstacle (the last probe under kNear_m) it tests
/// plainly for kPlainCallsNear calls before probing again, so a robot pressed against a wall pays
/// no more than before. One guard per footprint and caller.
class ContactGuard {
 public:
  explicit ContactGuard(const Footprint& fp) : fp_(fp), bound_(fp) {}
  [[nodiscard]] bool inContact(const ContactChecker& checker, const Pose2& X_WB);
  [[nodiscard]] const Footprint& footprint() const { return fp_; }

  static constexpr double kProbe_m = 1.0;
  static constexpr double kNear_m = 0.02;
  static constexpr int kPlainCallsNear = 10;

 private:
  Footprint fp_;
  ClearanceBound bound_;
  int plain_calls_left_{0};
};

}  // namespace ibis::world
