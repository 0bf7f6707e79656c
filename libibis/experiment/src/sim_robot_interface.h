#pragma once
// The ibis simulator seen through MRPT's robot interface (private to the experiment module).
#include <mrpt/kinematics/CVehicleVelCmd_DiffDriven.h>
#include <mrpt/maps/CSimplePointsMap.h>
#include <mrpt/nav/reactive/CRobot2NavInterface.h>

#include <cmath>

#include "ibis/sim/simulation.h"
#include "ibis/localisation/gps_ins_ekf.h"
#include "ibis/teleop/operator_model.h"
#include "ibis/navigation/ibis_navigator.h"

namespace ibis::experiment {

/// Implements mrpt::nav::CRobot2NavInterface on the ibis Simulation, plus the typed IBIS sensor
/// extension. The pose it reports is the position controller's estimate (GPS/INS EKF, or ground
/// truth in the ideal-localisation ablation); the operator (teleoperation) watches the real robot.
class SimRobotInterface final : public mrpt::nav::CRobot2NavInterface, public navigation::IbisSensorSource {
 public:
  /// `delivered` is the frame the controller sees (after fault injection); all references must
  /// outlive this object.
  SimRobotInterface(sim::Simulation& sim, const SensorFrame& delivered, const localisation::GpsInsLocaliser& localiser,
                    teleop::OperatorModel& op, const Vec2& goal_W)
      : sim_(sim), delivered_(delivered), localiser_(localiser), operator_(op), goal_W_(goal_W),
        track_m_(sim.robot().platform.body.track_m) {
    health_.rangefinder_failed.assign(sim.robot().sensors.rangefinders.size(), false);
  }

  bool getCurrentPoseAndSpeeds(mrpt::math::TPose2D& pose, mrpt::math::TTwist2D& vel_global,
                               mrpt::system::TTimeStamp& timestamp, mrpt::math::TPose2D& odometry,
                               std::string& frame_id) override {
    const Pose2 X = localiser_.estimate();
    const double v = localiser_.speed_mps();
    pose = mrpt::math::TPose2D(X.x_m, X.y_m, X.yaw_rad);
    vel_global = mrpt::math::TTwist2D(std::cos(X.yaw_rad) * v, std::sin(X.yaw_rad) * v, delivered_.odometry.omega_radps);
    timestamp = mrpt::Clock::now();  // simulated clock (navigation::SimulatedClock)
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
  /// The scanner's returns as robot-frame points, for navigators that only read obstacles (MRPT's
  /// reactive navigator). Ground returns of the down-tilted fan are not obstacles: only points at
  /// least navigation::kObstacleMinHeight_m above the ground are reported.
  bool senseObstacles(mrpt::maps::CSimplePointsMap& obstacles, mrpt::system::TTimeStamp& timestamp) override {
    obstacles.clear();
    navigation::appendObstaclePoints(sim_.robot().sensors.scanner, delivered_.scan, obstacles);
    timestamp = mrpt::Clock::now();
    return true;
  }
  double getNavigationTime() override { return sim_.time_s() - nav_t0_s_; }
  void resetNavigationTimer() override { nav_t0_s_ = sim_.time_s(); }

  // --- IbisSensorSource
  const SensorFrame& ibisSensors() override { return delivered_; }
  control::SensorHealth ibisSensorHealth() override { return health_; }
  WheelSpeeds operatorCommand() override {
    return operator_.command(sim_.time_s(), sim_.truth().X_WB, goal_W_);
  }

  [[nodiscard]] WheelSpeeds command() const { return command_; }
  [[nodiscard]] const WheelSpeeds& commandRef() const { return command_; }
  control::SensorHealth& health() { return health_; }

 private:
  sim::Simulation& sim_;
  const SensorFrame& delivered_;
  const localisation::GpsInsLocaliser& localiser_;
  teleop::OperatorModel& operator_;
  Vec2 goal_W_;
  double track_m_;
  double nav_t0_s_{0.0};
  WheelSpeeds command_;
  control::SensorHealth health_;
};

}  // namespace ibis::experiment
