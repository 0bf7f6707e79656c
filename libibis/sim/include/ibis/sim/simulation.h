#pragma once
/// The simulated IBIS in its world: platform + sensor suite + body contact, advanced with a fixed
/// step. Owns nothing the controller may see except through SensorFrame; ground truth is read
/// only by the experiment layer (metrics, logs).
#include <memory>

#include "ibis/core/readings.h"
#include "ibis/core/rng.h"
#include "ibis/robot/platform.h"
#include "ibis/sensors/robot_file.h"
#include "ibis/sensors/sensor_suite.h"
#include "ibis/world/contact.h"
#include "ibis/world/world.h"

namespace ibis::sim {

class Simulation {
 public:
  /// `world` and `robot` must outlive the simulation.
  Simulation(const world::World& world, const sensors::RobotDescription& robot, const Pose2& X_WB0,
             const Rng& run_rng);

  /// Advances the platform by dt_s under `cmd`. The body cannot pass through obstacles: a step
  /// that would end in contact is undone and the wheels stop (a collision is counted when a
  /// contact begins). Then samples the sensors that are due at the new time.
  void step(const WheelSpeeds& cmd, double dt_s);
  /// From t_s on, samples of `sensor` carry no values (sensors::SensorSuite::skipValuesFrom).
  void skipSensorValuesFrom(SensorId sensor, double t_s) { suite_.skipValuesFrom(sensor, t_s); }
  /// Brakes the platform (emergency stop).
  void brake() { platform_.brake(); }

  [[nodiscard]] double time_s() const { return platform_.state().t_s; }
  [[nodiscard]] const robot::PlatformState& truth() const { return platform_.state(); }
  [[nodiscard]] const SensorFrame& sensors() const { return frame_; }
  [[nodiscard]] int collisions() const { return collisions_; }
  /// True from a blocked step until the body is 2 cm clear again (one contact episode).
  [[nodiscard]] bool inContact() const { return in_contact_; }
  /// Exact 2D clearance from the body to the nearest obstacle now.
  [[nodiscard]] double clearance_m(double search_radius_m = 20.0) const;
  /// Share of the footprint's area over holes now (0..1; world::ContactChecker::holeFraction).
  [[nodiscard]] double holeFraction() const;
  /// True when a corner of the footprint lies outside the world's bounds now.
  [[nodiscard]] bool outOfBounds() const;
  [[nodiscard]] const world::World& world() const { return world_; }
  [[nodiscard]] const sensors::RobotDescription& robot() const { return robot_; }
  [[nodiscard]] const sensors::SensorSuite& suite() const { return suite_; }

 private:
  const world::World& world_;
  const sensors::RobotDescription& robot_;
  robot::SkidSteerPlatform platform_;
  sensors::SensorSuite suite_;
  world::ContactChecker contact_;
  Footprint footprint_;
  world::ContactGuard body_guard_;  ///< the per-step contact test (same answers, cheaper)
  SensorFrame frame_;
  int collisions_{0};
  bool in_contact_{false};
};

}  // namespace ibis::sim
