#pragma once
/// The IBIS controller as an MRPT reactive navigator: an mrpt::nav::CWaypointsNavigator that drives
/// any mrpt::nav::CRobot2NavInterface. MRPT supplies the navigation state machine (IDLE /
/// NAVIGATING / NAV_ERROR), the target-reached test, the events and the navlog format; ibis
/// supplies the step (control::IbisController on the raw sensors).
///
/// Raw sensors: the navigator takes an IbisSensorSource beside the robot interface (the ibis
/// simulator, a rawlog replay), which hands it the 101-beam scan and the rangefinders directly.
/// Without one (nullptr), any CRobot2NavInterface (e.g. MRPT's
/// CRobot2NavInterfaceForSimulator_DiffDriven) is served through senseObstacles(): the obstacle
/// points are binned into the scanner's beams, and the rangefinders count as unavailable
/// (failed), which lowers c4 as the study prescribes.
///
/// Commands: wheel speeds (u_L, u_R) are sent as CVehicleVelCmd_DiffDriven with
///   lin_vel = (u_R + u_L)/2,  ang_vel = (u_R - u_L)/track_m
/// so an interface that inverts with the same track recovers them exactly.
///
/// MRPT 2.5.8 workarounds (docs/library-notes.md#navigator): the emergency stop is latched after the base step
/// (the base restores NAVIGATING); the pose is refreshed on every step (the first step after
/// navigate() would assert); callers run mrpt::Clock in Simulated mode (see SimulatedClock).
/// This header includes MRPT navigation headers: include it only where needed.
#include <mrpt/io/CFileGZOutputStream.h>
#include <mrpt/nav/reactive/CWaypointsNavigator.h>

#include <memory>
#include <optional>
#include <string>

#include "ibis/control/controller.h"
#include "ibis/control/ibis_controller.h"
#include "ibis/control/params.h"

namespace mrpt::maps {
class CSimplePointsMap;
}

namespace ibis::navigation {

/// Scanner returns below this height above the ground are the tilted fan meeting the ground, not
/// obstacles (the obstacle points given to navigators and written to navlogs).
constexpr double kObstacleMinHeight_m = 0.10;

/// Appends the scanner's valid returns at least kObstacleMinHeight_m above the ground to `points`,
/// as robot-frame 3D points (the fan lies in the scanner's tilted plane).
void appendObstaclePoints(const ScannerSpec& scanner, const ScanReading& scan, mrpt::maps::CSimplePointsMap& points);

/// What a robot with the IBIS sensor suite offers the navigator beside MRPT's robot interface.
class IbisSensorSource {
 public:
  virtual ~IbisSensorSource() = default;
  /// The latest readings (already through any fault injection: the navigator cannot tell).
  virtual const SensorFrame& ibisSensors() = 0;
  /// Sensors the robot's failure detection currently flags as failed.
  virtual control::SensorHealth ibisSensorHealth() = 0;
  /// The operator's wheel command (teleoperation).
  virtual WheelSpeeds operatorCommand() { return {}; }
};

/// Makes mrpt::Clock follow simulated time for the lifetime of this object (MRPT timers and
/// timestamps then use simulation time, which also makes runs deterministic).
class SimulatedClock {
 public:
  explicit SimulatedClock(double t0_s = 0.0);
  ~SimulatedClock();
  void set(double t_s);
  SimulatedClock(const SimulatedClock&) = delete;
  SimulatedClock& operator=(const SimulatedClock&) = delete;
  static double epoch_s();  ///< mrpt time (seconds since 1970) of simulation time 0

 private:
  int previous_clock_;
};

class IbisNavigator : public mrpt::nav::CWaypointsNavigator {
 public:
  /// `sensors` may be nullptr (see above); it must outlive the navigator. The body (track, footprint)
  /// and the sensor layout come from `robot_build` (the robot file).
  IbisNavigator(mrpt::nav::CRobot2NavInterface& robot, IbisSensorSource* sensors,
                const control::ControllerParams& params, const SensorSuiteSpec& robot_build);
  /// Also closes the navlog when one is open (see closeNavlog()).
  ~IbisNavigator() override;

  void initialize() override;
  /// Starts navigating to goal_W (a single waypoint, allowed distance = the controller's goal tolerance).
  void navigateTo(const Vec2& goal_W, double allowed_distance_m);
  /// The mission's operating area (world frame) for the controller's route guidance
  /// (control::IbisController::setOperatingArea); kept across navigations.
  void setOperatingArea(const Vec2& min_W, const Vec2& max_W) { controller_->setOperatingArea(min_W, max_W); }
  void navigationStep() override;
  /// Hands over to the operator (teleoperation) from now on.
  void requestTeleoperation(const std::string& reason);
  /// Returns control to the semiautonomy (e.g. the GPS recovered and the setting allows it).
  void requestSemiautonomy();
  /// Writes one mrpt::nav::CLogFileRecord per step (navlog-viewer format) to `path`, under a
  /// temporary name until closeNavlog() (io::AtomicPath; io::OutputError when it cannot).
  void enableNavlog(const std::string& path);
  /// Closes the navlog, checks that it is complete and renames it to its path (io::OutputError).
  /// The destructor does it too when no exception is in flight, and only prints a failure.
  void closeNavlog();

  [[nodiscard]] const control::ControllerOutput& lastOutput() const { return last_output_; }
  [[nodiscard]] bool hasOutput() const { return has_output_; }
  [[nodiscard]] const control::IbisController& controller() const { return *controller_; }
  [[nodiscard]] int steps() const { return steps_; }

 protected:
  void updateCurrentPoseAndSpeeds() override;
  bool impl_waypoint_is_reachable(const mrpt::math::TPoint2D&) const override { return false; }
  void performNavigationStep() override;
  void onStartNewNavigation() override;

 private:
  const SensorFrame& sensorsFromObstacles();
  void writeNavlogRecord(const control::ControllerInput& in, const mrpt::kinematics::CVehicleVelCmd& cmd);

  IbisSensorSource* sensors_;
  SensorSuiteSpec build_;
  std::unique_ptr<control::IbisController> controller_;
  control::ControllerOutput last_output_;
  bool has_output_{false};
  bool latch_error_{false};
  std::optional<std::string> teleoperation_reason_;  ///< set while the operator is in charge
  int steps_{0};
  Vec2 goal_W_{0.0, 0.0};
  SensorFrame fallback_frame_;  ///< built from senseObstacles() for plain CRobot2NavInterfaces
  struct Navlog;
  std::unique_ptr<Navlog> navlog_;
};

}  // namespace ibis::navigation
