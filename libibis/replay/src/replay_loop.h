#pragma once
// The replay as experiment::LoopView (private to the replay module).
#include <mrpt/kinematics/CVehicleVelCmd_DiffDriven.h>
#include <mrpt/maps/CSimplePointsMap.h>
#include <mrpt/nav/reactive/CRobot2NavInterface.h>

#include <memory>
#include <optional>
#include <vector>

#include "ibis/experiment/closed_loop.h"
#include "ibis/experiment/controllers.h"
#include "ibis/faults/fault_injector.h"
#include "ibis/localisation/gps_ins_ekf.h"
#include "ibis/localisation/gps_integrity.h"
#include "ibis/navigation/ibis_navigator.h"
#include "ibis/replay/replay.h"
#include "ibis/teleop/operator_model.h"

namespace ibis::replay {

class ReplayLoop;

/// MRPT's robot interface over the replay: the pose is the replay's estimate, a command is
/// recorded (never applied), the raw sensors are the delivered frame.
class ReplayRobot final : public mrpt::nav::CRobot2NavInterface, public navigation::IbisSensorSource {
 public:
  ReplayRobot(ReplayLoop& loop, const SensorSuiteSpec& sensors);
  bool getCurrentPoseAndSpeeds(mrpt::math::TPose2D& pose, mrpt::math::TTwist2D& vel_global,
                               mrpt::system::TTimeStamp& timestamp, mrpt::math::TPose2D& odometry,
                               std::string& frame_id) override;
  bool changeSpeeds(const mrpt::kinematics::CVehicleVelCmd& vel_cmd) override;
  bool stop(bool is_emergency) override;
  mrpt::kinematics::CVehicleVelCmd::Ptr getEmergencyStopCmd() override { return getStopCmd(); }
  mrpt::kinematics::CVehicleVelCmd::Ptr getStopCmd() override;
  bool senseObstacles(mrpt::maps::CSimplePointsMap& obstacles, mrpt::system::TTimeStamp& timestamp) override;
  double getNavigationTime() override;
  void resetNavigationTimer() override;
  const SensorFrame& ibisSensors() override;
  control::SensorHealth ibisSensorHealth() override { return health_; }
  WheelSpeeds operatorCommand() override;
  [[nodiscard]] const WheelSpeeds& commanded() const { return command_; }

 private:
  ReplayLoop& loop_;
  const SensorSuiteSpec& sensors_;
  WheelSpeeds command_;
  control::SensorHealth health_;
  double nav_t0_s_{0.0};
};

/// Dead reckoning on odometry alone: X_WB = X_WB0 * X_O0^-1 * X_OB.
struct OdometryPose {
  Pose2 X_WB0, X_WB;
  std::optional<Pose2> X_O0;
  double v_mps{0.0}, last_t_s{-1.0};
  void update(const OdometryReading& o);
};

class ReplayLoop final : public experiment::LoopView {
 public:
  ReplayLoop(const RecordedLog& log, const ReplaySetup& setup, bool with_faults, ReplayPass& pass);
  ~ReplayLoop() override;
  void addObserver(experiment::LoopObserver& o) { observers_.push_back(&o); }
  void run();

  // LoopView
  [[nodiscard]] double time_s() const override { return now_s_; }
  [[nodiscard]] const SensorFrame& delivered() const override { return delivered_; }
  [[nodiscard]] Pose2 estimate() const override;
  [[nodiscard]] Eigen::Matrix3d estimateCovariance() const override;
  [[nodiscard]] double estimatedSpeed_mps() const override;
  [[nodiscard]] const robot::PlatformState* truth() const override { return truth_ ? &*truth_ : nullptr; }
  [[nodiscard]] std::uint64_t faultsActiveMask(double t_s) const override;
  [[nodiscard]] bool bodyContact() const override { return false; }
  [[nodiscard]] double bodyClearance_m(double) const override { return std::nan(""); }
  [[nodiscard]] const Vec2& goal() const override { return pass_.goal; }

  [[nodiscard]] WheelSpeeds operatorCommand();

 private:
  void choosePoseSource();
  void chooseStartAndGoal();
  void applyStep(const LogStep& step);
  void controlStep(double t_s);
  [[nodiscard]] double controlTime(long j) const;
  void endRun();

  const RecordedLog& log_;
  const ReplaySetup& setup_;
  ReplayPass& pass_;
  experiment::ExperimentSpec spec_;  ///< the setup's, with the start and origin the log implies
  std::vector<faults::FaultSpec> scored_;
  navigation::SimulatedClock clock_{0.0};
  SensorFrame ideal_, delivered_;
  std::unique_ptr<faults::FaultInjector> injector_;
  std::unique_ptr<localisation::GpsInsLocaliser> ekf_;
  OdometryPose odometry_;
  std::unique_ptr<localisation::GpsIntegrityMonitor> integrity_;
  std::unique_ptr<teleop::OperatorModel> operator_;
  std::unique_ptr<ReplayRobot> robot_;
  std::unique_ptr<experiment::Driver> driver_;
  std::vector<experiment::LoopObserver*> observers_;
  std::optional<robot::PlatformState> truth_;
  bool has_gps_{false};
  double now_s_{0.0}, period_s_{0.05};
  long control_every_{1};
  bool controlling_{true};
};

}  // namespace ibis::replay
