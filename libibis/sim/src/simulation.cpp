#include "ibis/sim/simulation.h"

namespace ibis::sim {

Simulation::Simulation(const world::World& world, const sensors::RobotDescription& robot, const Pose2& X_WB0,
                       const Rng& run_rng)
    : world_(world),
      robot_(robot),
      platform_(robot.platform, X_WB0),
      suite_(robot.sensors, world, run_rng),
      contact_(suite_.obstacleGrid()),  // one obstacle grid for the sensors and the body
      footprint_(robot.platform.footprint()),
      body_guard_(footprint_),
      frame_(suite_.makeFrame()) {
  suite_.sample(platform_.state(), 0.0, frame_);
}

void Simulation::step(const WheelSpeeds& cmd, double dt_s) {
  const robot::PlatformState before = platform_.state();
  platform_.step(cmd, dt_s);
  const bool contact = body_guard_.inContact(contact_, platform_.state().X_WB);
  if (contact) {
    // The body stops at the obstacle: keep the pre-step pose, zero the wheels, advance time.
    robot::PlatformState blocked = before;
    blocked.t_s = platform_.state().t_s;
    blocked.left_wheel_mps = blocked.right_wheel_mps = 0.0;
    blocked.v_mps = blocked.omega_radps = 0.0;
    blocked.accel_x_mps2 = 0.0;
    blocked.X_OB_encoders = platform_.state().X_OB_encoders;  // wheels may spin: encoders still count
    platform_.setState(blocked);
    platform_.brake();
    if (!in_contact_) ++collisions_;
    in_contact_ = true;
  } else if (in_contact_) {
    // The undone step leaves the body a few mm short; creeping back must not count as a new
    // collision, so the episode ends only once the body is clearly away.
    constexpr double kRelease_m = 0.02;
    in_contact_ = contact_.clearance(platform_.state().X_WB, footprint_, kRelease_m) < kRelease_m;
  }
  suite_.sample(platform_.state(), platform_.state().t_s, frame_);
}

double Simulation::clearance_m(double search_radius_m) const {
  return contact_.clearance(platform_.state().X_WB, footprint_, search_radius_m);
}

double Simulation::holeFraction() const { return contact_.holeFraction(platform_.state().X_WB, footprint_); }

bool Simulation::outOfBounds() const {
  const Pose2& X = platform_.state().X_WB;
  for (const double sx : {-0.5, 0.5})
    for (const double sy : {-0.5, 0.5})
      if (!world_.bounds.contains(
              X.transformPoint(Vec2(footprint_.x_offset_m + sx * footprint_.length_m, sy * footprint_.width_m))))
        return true;
  return false;
}

}  // namespace ibis::sim
