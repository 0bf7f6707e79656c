#pragma once
// The ibis simulator seen through MRPT's robot interface (private to the experiment module).
#include <mrpt/kinematics/CVehicleVelCmd_DiffDriven.h>
#include <mrpt/maps/CSimplePointsMap.h>
#include <mrpt/nav/reactive/CRobot2NavInterface.h>

#include <cmath>

#include "ibis/control/teleop_script.h"
#include "ibis/experiment/simulation.h"
#include "ibis/mrpt/ibis_navigator.h"

namespace ibis::experiment {

/// Implements mrpt::nav::CRobot2NavInterface on the ibis Simulation, plus the typed IBIS sensor
/// extension. Localisation is ideal here (the pose is ground truth); the GPS/INS estimate plugs in
/// at getCurrentPoseAndSpeeds.
class SimRobotInterface final : public mrpt::nav::CRobot2NavInterface, public mrptnav::IbisSensorSource {
 public:
  /// `delivered` is the frame the controller sees (after fault injection); it must outlive this.
  SimRobotInterface(Simulation& sim, const SensorFrame& delivered, const control::TeleopScript* teleop)
      : sim_(sim), delivered_(delivered), teleop_(teleop), track_m_(sim.robot().platform.track_m) {
    health_.rangefinder_failed.assign(sim.robot().sensors.rangefinders.size(), false);
  }

  bool getCurrentPoseAndSpeeds(mrpt::math::TPose2D& pose, mrpt::math::TTwist2D& vel_global,
                               mrpt::system::TTimeStamp& timestamp, mrpt::math::TPose2D& odometry,
                               std::string& frame_id) override {
    const auto& s = sim_.truth();
    pose = mrpt::math::TPose2D(s.X_WB.x_m, s.X_WB.y_m, s.X_WB.yaw_rad);
    vel_global = mrpt::math::TTwist2D(std::cos(s.X_WB.yaw_rad) * s.v_mps, std::sin(s.X_WB.yaw_rad) * s.v_mps,
                                      s.omega_radps);
    timestamp = mrpt::Clock::now();  // simulated clock (mrptnav::SimulatedClock)
    const Pose2& o = delivered_.odometry.X_OB;
    odometry = mrpt::math::TPose2D(o.x_m, o.y_m, o.yaw_rad);
    frame_id = "map";
    return true;
  }
  bool changeSpeeds(const mrpt::kinematics::CVehicleVelCmd& vel_cmd) override {
    const auto& c = dynamic_cast<const mrpt::kinematics::CVehicleVelCmd_DiffDriven&>(vel_cmd);
    command_.left_mps = c.lin_vel - 0.5 * track_m_ * c.ang_vel;
    command_.right_mps = c.lin_vel + 0.5 * track_m_ * c.ang_vel;
    return true;
  }
  bool stop(bool is_emergency) override {
    command_ = {};
    if (is_emergency) sim_.brake();
    return true;
  }
  mrpt::kinematics::CVehicleVelCmd::Ptr getEmergencyStopCmd() override { return getStopCmd(); }
  mrpt::kinematics::CVehicleVelCmd::Ptr getStopCmd() override {
    return std::make_shared<mrpt::kinematics::CVehicleVelCmd_DiffDriven>();
  }
  bool senseObstacles(mrpt::maps::CSimplePointsMap& obstacles, mrpt::system::TTimeStamp& timestamp) override {
    obstacles.clear();
    const auto& sc = sim_.robot().sensors.scanner;
    const auto& scan = delivered_.scan;
    for (std::size_t i = 0; i < scan.range_m.size(); ++i) {
      if (!scan.valid[i]) continue;
      const double a = sc.mount.yaw_rad + sc.beamAngle(static_cast<int>(i));
      const double r = scan.range_m[i] * std::cos(sc.mount.pitch_rad);
      obstacles.insertPoint(static_cast<float>(sc.mount.x_m + r * std::cos(a)),
                            static_cast<float>(sc.mount.y_m + r * std::sin(a)), 0.0f);
    }
    timestamp = mrpt::Clock::now();
    return true;
  }
  double getNavigationTime() override { return sim_.time_s() - nav_t0_s_; }
  void resetNavigationTimer() override { nav_t0_s_ = sim_.time_s(); }

  // --- IbisSensorSource
  const SensorFrame& ibisSensors() override { return delivered_; }
  control::SensorHealth ibisSensorHealth() override { return health_; }
  control::WheelSpeeds operatorCommand() override {
    return teleop_ ? teleop_->commandAt(sim_.time_s()) : control::WheelSpeeds{};
  }

  [[nodiscard]] robot::WheelCommand command() const { return command_; }
  control::SensorHealth& health() { return health_; }

 private:
  Simulation& sim_;
  const SensorFrame& delivered_;
  const control::TeleopScript* teleop_;
  double track_m_;
  double nav_t0_s_{0.0};
  robot::WheelCommand command_;
  control::SensorHealth health_;
};

}  // namespace ibis::experiment
