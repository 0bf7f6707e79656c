#pragma once
/// What the controller knows of its sensors' geometry (the robot's build, docs/study.md#45-sub-behaviour-4-braitenberg-map-of-the-rangefinders, §3.5):
/// where each scanner beam and rangefinder meets flat ground, so that ground returns are not
/// mistaken for obstacles and missing ground is recognised as a hole. Computed once from the
/// specs; the robot is assumed level (body z = 0 on the ground plane).
#include <limits>
#include <string>
#include <vector>

#include "ibis/core/error.h"
#include "ibis/core/geometry.h"
#include "ibis/core/readings.h"
#include "ibis/core/sensor_specs.h"

namespace ibis::control {

constexpr double kNoGround = std::numeric_limits<double>::infinity();

/// Geometry of one ray from a body-mounted sensor.
struct RayGeometry {
  Vec2 origin_B{0.0, 0.0};   ///< sensor origin projected on the ground plane
  Vec2 dir_B{1.0, 0.0};      ///< unit direction of the ray's horizontal projection
  double yaw_B_rad{0.0};     ///< atan2 of dir_B
  double horizontal_per_m{1.0};  ///< horizontal distance per metre of range
  double vertical_per_m{0.0};    ///< height change per metre of range (< 0: down)
  double mount_height_m{0.0};
  double ground_range_m{kNoGround};  ///< range at which the ray meets flat ground (inf: never)

  [[nodiscard]] Vec2 pointB(double range_m) const { return origin_B + dir_B * (range_m * horizontal_per_m); }
  [[nodiscard]] double heightAt(double range_m) const { return mount_height_m + range_m * vertical_per_m; }
};

/// Ray of a sensor mounted at `mount`, pointing along the sensor's x axis rotated by `in_plane_rad`
/// about the sensor's z axis (scanner beams; 0 for a rangefinder).
[[nodiscard]] RayGeometry rayGeometry(const MountPose& mount, double in_plane_rad);

/// Per-beam geometry of the 2D scanner, computed once.
class ScannerGeometry {
 public:
  explicit ScannerGeometry(const ScannerSpec& spec);
  [[nodiscard]] const ScannerSpec& spec() const { return spec_; }
  [[nodiscard]] int beams() const { return static_cast<int>(rays_.size()); }
  [[nodiscard]] const RayGeometry& ray(int i) const { return rays_[static_cast<std::size_t>(i)]; }
  /// Beam i is an obstacle return: valid, beyond range_min and shorter than its expected ground
  /// range minus the tolerance (a return at the ground range is the flat ground).
  [[nodiscard]] bool isObstacle(int i, double range_m, bool valid, double ground_tolerance_m) const;

 private:
  ScannerSpec spec_;
  std::vector<RayGeometry> rays_;
};

enum class HazardKind { None, Convex, Concave, Overhang };
const char* toString(HazardKind k);

/// One rangefinder reading interpreted against the flat-ground expectation.
struct RangeHazard {
  HazardKind kind{HazardKind::None};
  double horizontal_m{0.0};   ///< horizontal distance from the sensor to the hazard
  Vec2 point_B{0.0, 0.0};     ///< hazard position (for a hole: where the ground should have been)
};

struct RangeClassifyParams {
  double ground_tolerance_m{0.4};
  double overhang_clearance_height_m{1.05};
};

/// Geometry of one rangefinder and the rules of docs/study.md#45-sub-behaviour-4-braitenberg-map-of-the-rangefinders:
///  - down-tilted (expected ground range d_g = h / sin(delta) within its range): reading < d_g - tol
///    -> convex obstacle; reading > d_g + tol or no echo -> concave (hole);
///  - up-tilted: an echo at height h + d sin(eps) below the clearance height -> overhang;
///  - otherwise (ground beyond its range): any echo -> convex obstacle.
/// Readings below range_min (e.g. the 0.01 m failure sentinel) or above range_max are ignored.
class RangefinderGeometry {
 public:
  explicit RangefinderGeometry(const RangefinderSpec& spec);
  [[nodiscard]] const RangefinderSpec& spec() const { return spec_; }
  [[nodiscard]] const RayGeometry& ray() const { return ray_; }
  [[nodiscard]] bool upTilted() const { return ray_.vertical_per_m > 1e-9; }
  /// True when a flat-ground echo is expected (d_g within [range_min, range_max - tol]).
  [[nodiscard]] bool expectsGround(double tol_m) const;
  [[nodiscard]] RangeHazard classify(const RangeReading& r, const RangeClassifyParams& p) const;

 private:
  RangefinderSpec spec_;
  RayGeometry ray_;
};

}  // namespace ibis::control
