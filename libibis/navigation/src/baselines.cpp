#include "ibis/navigation/baselines.h"

#include <mrpt/config/CConfigFileMemory.h>
#include <mrpt/kinematics/CVehicleVelCmd_DiffDriven.h>
#include <mrpt/nav/reactive/CReactiveNavigationSystem.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace ibis::navigation {
namespace {

/// CReactiveNavigationSystem with its console output and delay time logger silenced (its table
/// would print at every destruction, i.e. after every episode of a sweep).
class QuietReactiveNav final : public mrpt::nav::CReactiveNavigationSystem {
 public:
  explicit QuietReactiveNav(mrpt::nav::CRobot2NavInterface& robot) : CReactiveNavigationSystem(robot, false, false) {
    m_timlog_delays.enable(false);
    setMinLoggingLevel(mrpt::system::LVL_ERROR);
    logging_enable_console_output = false;
    // Runs last up to Tmax and are scored by the metrics, not by MRPT's progress alarm.
    params_abstract_navigator.alarm_seems_not_approaching_target_timeout = 1e9;
  }
};

}  // namespace

std::unique_ptr<mrpt::nav::CAbstractNavigator> makeMrptReactiveNavigator(
    mrpt::nav::CRobot2NavInterface& robot, const robot::PlatformParams& p, double speed_max_mps,
    double yaw_rate_max_degps, const std::string& ini_file, const std::string& cache_dir) {
  std::ifstream in(ini_file);
  if (!in) throw std::runtime_error("cannot read the MRPT reactive navigator configuration " + ini_file);
  std::stringstream body;
  body << in.rdbuf();
  const double hx = p.body.halfLength_m(), hy = p.body.halfWidth_m();
  std::ostringstream os;
  os << "@define ROBOT_MAX_V " << speed_max_mps << "\n"
     << "@define ROBOT_MAX_W " << yaw_rate_max_degps << "\n"
     << "@define NAV_MAX_REF_DIST 10.0\n"
     << "@define SHAPE_XS " << -hx << " " << hx << " " << hx << " " << -hx << "\n"
     << "@define SHAPE_YS " << hy << " " << hy << " " << -hy << " " << -hy << "\n"
     << body.str();
  mrpt::config::CConfigFileMemory cfg(os.str());
  std::filesystem::create_directories(cache_dir);
  cfg.write("CAbstractPTGBasedReactive", "ptg_cache_files_directory", cache_dir);
  auto nav = std::make_unique<QuietReactiveNav>(robot);
  nav->loadConfigFile(cfg);
  nav->params_abstract_navigator.alarm_seems_not_approaching_target_timeout = 1e9;
  robot.setMinLoggingLevel(mrpt::system::LVL_ERROR);
  nav->initialize();
  return nav;
}

PathTrackerNavigator::PathTrackerNavigator(mrpt::nav::CRobot2NavInterface& robot,
                                           const control::PathTrackerParams& params, std::vector<Vec2> path,
                                           double track_m, double control_period_s)
    : mrpt::nav::CAbstractNavigator(robot),
      tracker_(params, track_m),
      path_(std::move(path)),
      track_m_(track_m),
      control_period_s_(control_period_s) {
  params_abstract_navigator.alarm_seems_not_approaching_target_timeout = 1e9;
  setMinLoggingLevel(mrpt::system::LVL_WARN);
  logging_enable_console_output = false;
  m_timlog_delays.enable(false);
}

void PathTrackerNavigator::updateCurrentPoseAndSpeeds() {
  m_last_curPoseVelUpdate_robot_time = -1e9;  // MRPT 2.5.8: refresh on every step (docs/library-notes.md#navigator)
  mrpt::nav::CAbstractNavigator::updateCurrentPoseAndSpeeds();
}

void PathTrackerNavigator::performNavigationStep() {
  const Pose2 X_WB{m_curPoseVel.pose.x, m_curPoseVel.pose.y, m_curPoseVel.pose.phi};
  last_ = tracker_.step(X_WB, path_, control_period_s_);
  mrpt::kinematics::CVehicleVelCmd_DiffDriven cmd;
  cmd.lin_vel = 0.5 * (last_.right_mps + last_.left_mps);
  cmd.ang_vel = (last_.right_mps - last_.left_mps) / track_m_;
  changeSpeeds(cmd);
}

}  // namespace ibis::navigation
