#pragma once
/// Baseline controllers as MRPT navigators, so that the experiment runner drives every controller
/// through the same mrpt::nav::CRobot2NavInterface (and so under the same fault schedules):
///  - MRPT's own reactive navigator, mrpt::nav::CReactiveNavigationSystem (PTGs + CHolonomicFullEval),
///    configured from experiments/baselines/reactive2d-ibis.ini with the robot's limits and shape;
///  - a path tracker (control::PathTracker, regulated pure pursuit) driving a planned path.
/// This header includes MRPT navigation headers: include it only where needed.
#include <mrpt/nav/reactive/CAbstractNavigator.h>

#include <memory>
#include <string>
#include <vector>

#include "ibis/control/path_tracker.h"
#include "ibis/robot/platform.h"

namespace ibis::navigation {

/// MRPT's CReactiveNavigationSystem for the IBIS-sized robot. `ini_file` is the .ini whose header
/// names the @define lines (ROBOT_MAX_V, ROBOT_MAX_W, NAV_MAX_REF_DIST, SHAPE_XS, SHAPE_YS) that
/// this function prepends; `cache_dir` keeps MRPT's PTG collision grids (ReacNavGrid_*.dat.gz,
/// 4.3 MB) between runs, written there whole (through a private folder and a rename), never to the
/// current directory. Initialised.
[[nodiscard]] std::unique_ptr<mrpt::nav::CAbstractNavigator> makeMrptReactiveNavigator(
    mrpt::nav::CRobot2NavInterface& robot, const robot::PlatformParams& platform, double speed_max_mps,
    double yaw_rate_max_degps, const std::string& ini_file, const std::string& cache_dir);

/// The per-user cache folder for the PTG grids: $XDG_CACHE_HOME/ibis/ptg, else ~/.cache/ibis/ptg
/// (else a folder of this user's under the temporary directory); created with mode 0700 and
/// refused (io::OutputError) unless it is a directory owned by this user.
[[nodiscard]] std::string defaultPtgCacheDir();

/// A regulated-pure-pursuit tracker of a fixed path, as an MRPT navigator (wheel speeds sent as
/// CVehicleVelCmd_DiffDriven with the geometric track, like IbisNavigator).
class PathTrackerNavigator : public mrpt::nav::CAbstractNavigator {
 public:
  PathTrackerNavigator(mrpt::nav::CRobot2NavInterface& robot, const control::PathTrackerParams& params,
                       std::vector<Vec2> path, double track_m, double control_period_s);
  void initialize() override {}
  [[nodiscard]] const WheelSpeeds& lastCommand() const { return last_; }
  [[nodiscard]] const std::vector<Vec2>& path() const { return path_; }

 protected:
  void performNavigationStep() override;
  void onStartNewNavigation() override {}
  void updateCurrentPoseAndSpeeds() override;

 private:
  control::PathTracker tracker_;
  std::vector<Vec2> path_;
  double track_m_;
  double control_period_s_;
  WheelSpeeds last_;
};

}  // namespace ibis::navigation
