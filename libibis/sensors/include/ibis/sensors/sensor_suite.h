#pragma once
/// Ideal IBIS sensors plus their noise, sampled from ground truth at each sensor's own rate.
/// Scanner, rangefinders and radars cast exact 3D rays (world::RayCaster; the scanner and each
/// radar as one fan); bumpers test the front/rear strips of the body (world::ContactChecker), both
/// on one world::ObstacleGrid; GPS converts ground truth ENU to WGS-84
/// with mrpt::topography; compass, inclinometers, IMU and encoder odometry come from the platform.
/// Randomness: one stream per sensor, child of the run's stream, named "sensor/<name>".
#include <memory>

#include "ibis/core/readings.h"
#include "ibis/core/rng.h"
#include "ibis/core/sensor_registry.h"
#include "ibis/core/sensor_specs.h"
#include "ibis/robot/platform.h"
#include "ibis/world/contact.h"
#include "ibis/world/raycast.h"

namespace ibis::sensors {

class SensorSuite {
 public:
  /// `world` must outlive the suite.
  SensorSuite(const SensorSuiteSpec& spec, const world::World& world, const Rng& run_rng);
  ~SensorSuite();
  /// Samples every sensor whose period has elapsed at t_s (the first sample is at t = 0);
  /// sensors not due keep their previous reading with fresh = false.
  void sample(const robot::PlatformState& truth, double t_s, SensorFrame& frame);
  /// Samples every sensor now, regardless of rates (benchmarks, tests). Ignores skipValuesFrom.
  void sampleAll(const robot::PlatformState& truth, double t_s, SensorFrame& frame);
  /// From t_s on, a due sample of `sensor` only advances its time stamp and freshness: no rays,
  /// no noise drawn, the values stay those of the last full sample. For a sensor whose delivered
  /// values a fault replaces for good (faults::FaultInjector::valuesReplacedForGood): the
  /// delivered frames stay the same bit for bit (each sensor draws from its own stream) and the
  /// sample costs next to nothing. Scanner, rangefinders, radars and bumpers; others are refused.
  void skipValuesFrom(SensorId sensor, double t_s);
  [[nodiscard]] const SensorSuiteSpec& spec() const { return spec_; }
  /// The world's obstacle grid that the suite's rays and bumpers use: a body-contact checker of
  /// the same world can share it (world::ContactChecker(grid)).
  [[nodiscard]] const std::shared_ptr<const world::ObstacleGrid>& obstacleGrid() const;
  /// A frame with every vector sized for this suite.
  [[nodiscard]] SensorFrame makeFrame() const;

 private:
  struct Impl;
  SensorSuiteSpec spec_;
  std::unique_ptr<Impl> impl_;
};

/// ENU position (m, relative to the world's geodetic origin) to WGS-84 latitude/longitude/height,
/// through mrpt::topography::ENU_axes_from_WGS84 + geocentricToGeodetic.
void enuToGeodetic(const GeodeticOrigin& origin, const Vec3& p_enu_m, double& latitude_deg,
                   double& longitude_deg, double& height_m);
/// Inverse, through mrpt::topography::geodeticToENU_WGS84.
[[nodiscard]] Vec3 geodeticToEnu(const GeodeticOrigin& origin, double latitude_deg, double longitude_deg,
                                 double height_m);

}  // namespace ibis::sensors
