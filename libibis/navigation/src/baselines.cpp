#include "ibis/navigation/baselines.h"

#include <mrpt/config/CConfigFileMemory.h>
#include <mrpt/kinematics/CVehicleVelCmd_DiffDriven.h>
#include <mrpt/nav/reactive/CReactiveNavigationSystem.h>

#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "ibis/io/files.h"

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

namespace fs = std::filesystem;

/// MRPT writes its PTG grids straight to their final names, so two processes sharing a cache could
/// read each other's half-written files. Each navigator works in a private folder inside the cache:
/// the cached grids are copied in, MRPT loads (or computes and writes) them there, and what it wrote
/// is renamed into the cache (rename is atomic), so the cache only ever holds whole files.
class PrivatePtgCache {
 public:
  explicit PrivatePtgCache(const std::string& cache_dir) : cache_(cache_dir) {
    io::createDirectories(cache_dir);
    std::string templ = (cache_ / ".work-XXXXXX").string();
    if (::mkdtemp(templ.data()) == nullptr) throw io::OutputError(cache_dir, "cannot create a folder in the PTG cache");
    work_ = templ;
    for (const auto& e : fs::directory_iterator(cache_)) {
      if (!e.is_regular_file() || e.path().extension() != ".gz") continue;
      std::error_code ec;
      fs::copy_file(e.path(), work_ / e.path().filename(), ec);  // a file renamed away meanwhile: MRPT recomputes it
      if (!ec) stamps_[e.path().filename().string()] = fs::last_write_time(work_ / e.path().filename(), ec);
    }
  }
  ~PrivatePtgCache() {
    std::error_code ec;
    fs::remove_all(work_, ec);
  }
  PrivatePtgCache(const PrivatePtgCache&) = delete;
  PrivatePtgCache& operator=(const PrivatePtgCache&) = delete;
  [[nodiscard]] std::string dir() const { return work_.string(); }
  /// Moves the grids MRPT wrote (new, or rewritten because they did not match) into the cache.
  void publish() {
    for (const auto& e : fs::directory_iterator(work_)) {
      std::error_code ec;
      const auto it = stamps_.find(e.path().filename().string());
      if (it != stamps_.end() && fs::last_write_time(e.path(), ec) == it->second) continue;
      fs::rename(e.path(), cache_ / e.path().filename(), ec);  // best effort: the cache is only a cache
    }
  }

 private:
  fs::path cache_, work_;
  std::map<std::string, fs::file_time_type> stamps_;
};

}  // namespace

std::string defaultPtgCacheDir() {
  const char* xdg = std::getenv("XDG_CACHE_HOME");
  const char* home = std::getenv("HOME");
  fs::path base;
  if (xdg != nullptr && *xdg == '/') base = xdg;
  else if (home != nullptr && *home == '/') base = fs::path(home) / ".cache";
  else base = fs::temp_directory_path() / ("ibis-" + std::to_string(::getuid()));
  const fs::path dir = base / "ibis" / "ptg";
  io::createDirectories(dir.string());
  // Safely: our own directory, not a symlink planted by someone else, not readable by others.
  struct stat st {};
  if (::lstat(dir.c_str(), &st) != 0 || !S_ISDIR(st.st_mode) || st.st_uid != ::getuid())
    throw io::OutputError(dir.string(), "the PTG cache folder is not a directory of this user");
  ::chmod(dir.c_str(), 0700);
  return dir.string();
}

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
  auto nav = std::make_unique<QuietReactiveNav>(robot);
  nav->loadConfigFile(cfg);
  // Set after loading: a value written into the configuration is not what initialize() uses
  // (MRPT 2.5.8 wrote the grids to the current directory with it).
  PrivatePtgCache cache(cache_dir);
  nav->params_abstract_ptg_navigator.ptg_cache_files_directory = cache.dir();
  nav->params_abstract_navigator.alarm_seems_not_approaching_target_timeout = 1e9;
  robot.setMinLoggingLevel(mrpt::system::LVL_ERROR);
  nav->initialize();
  cache.publish();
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
