#include "ibis/navigation/ibis_navigator.h"

#include "ibis/io/files.h"

#include <mrpt/core/Clock.h>
#include <mrpt/kinematics/CVehicleVelCmd_DiffDriven.h>
#include <mrpt/maps/CSimplePointsMap.h>
#include <mrpt/nav/reactive/CLogFileRecord.h>
#include <mrpt/serialization/CArchive.h>

#include <cmath>
#include <exception>
#include <iostream>

namespace ibis::navigation {

using mrpt::kinematics::CVehicleVelCmd_DiffDriven;

// ---------------------------------------------------------------------------------------------
namespace {
constexpr double kEpoch_s = 1.7e9;  // 2023-11-14: any fixed date; simulation time 0 maps here
}

SimulatedClock::SimulatedClock(double t0_s) : previous_clock_(static_cast<int>(mrpt::Clock::getActiveClock())) {
  mrpt::Clock::setActiveClock(mrpt::Clock::Simulated);
  set(t0_s);
}
SimulatedClock::~SimulatedClock() { mrpt::Clock::setActiveClock(static_cast<mrpt::Clock::Source>(previous_clock_)); }
void SimulatedClock::set(double t_s) { mrpt::Clock::setSimulatedTime(mrpt::Clock::fromDouble(kEpoch_s + t_s)); }
double SimulatedClock::epoch_s() { return kEpoch_s; }

void appendObstaclePoints(const ScannerSpec& scanner, const ScanReading& scan, mrpt::maps::CSimplePointsMap& points) {
  for (std::size_t i = 0; i < scan.range_m.size(); ++i) {
    if (!scan.valid[i]) continue;
    const Vec3 p = scanner.beamPoint_B(static_cast<int>(i), scan.range_m[i]);
    if (p.z() < kObstacleMinHeight_m) continue;
    points.insertPoint(static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z()));
  }
}

// ---------------------------------------------------------------------------------------------
IbisNavigator::IbisNavigator(mrpt::nav::CRobot2NavInterface& robot, IbisSensorSource* sensors,
                             const control::ControllerParams& params, const SensorSuiteSpec& robot_build)
    : mrpt::nav::CWaypointsNavigator(robot),
      sensors_(sensors),
      build_(robot_build),
      controller_(std::make_unique<control::IbisController>(params, robot_build)) {
  // The study's runs last up to Tmax = 100 s and may make slow progress around obstacles: the
  // MRPT "not approaching the target" alarm would abort them, so leave the verdict to the metrics.
  params_abstract_navigator.alarm_seems_not_approaching_target_timeout = 1e9;
  // MRPT's navigators log every step at DEBUG/INFO and the e-stop at ERROR on the console;
  // experiments record these in their own outputs (summary.json: emergency_stop), so keep the
  // console quiet (sweeps run thousands of episodes). Messages still reach logging callbacks.
  setMinLoggingLevel(mrpt::system::LVL_WARN);
  robot.setMinLoggingLevel(mrpt::system::LVL_WARN);
  logging_enable_console_output = false;
  m_timlog_delays.enable(false);  // its destructor would print a timing report
  fallback_frame_.scan.range_m.assign(build_.scanner.beams, build_.scanner.range_max_m);
  fallback_frame_.scan.valid.assign(build_.scanner.beams, 0);
  fallback_frame_.ranges.resize(build_.rangefinders.size());
  fallback_frame_.radars.resize(build_.radars.size());
  fallback_frame_.bumpers.resize(build_.bumpers.size());
}

void IbisNavigator::initialize() { controller_->reset(); }

void IbisNavigator::navigateTo(const Vec2& goal_W, double allowed_distance_m) {
  goal_W_ = goal_W;
  mrpt::nav::TWaypointSequence seq;
  seq.waypoints.emplace_back(goal_W.x(), goal_W.y(), allowed_distance_m, /*allow_skip=*/false);
  navigateWaypoints(seq);
}

void IbisNavigator::requestTeleoperation(const std::string& reason) {
  teleoperation_reason_ = reason;  // survives the controller reset of a new navigation
  controller_->requestTeleoperation(reason);
}
void IbisNavigator::requestSemiautonomy() {
  teleoperation_reason_.reset();
  controller_->requestSemiautonomy();
}

void IbisNavigator::navigationStep() {
  mrpt::nav::CWaypointsNavigator::navigationStep();
  if (latch_error_) {  // workaround 1: make the emergency stop stick
    latch_error_ = false;
    m_navigationState = NAV_ERROR;
  }
}

void IbisNavigator::updateCurrentPoseAndSpeeds() {
  m_last_curPoseVelUpdate_robot_time = -1e9;  // workaround 2: always refresh
  mrpt::nav::CWaypointsNavigator::updateCurrentPoseAndSpeeds();
}

void IbisNavigator::onStartNewNavigation() {
  controller_->reset();
  // A handover requested before the navigation started (e.g. a run that starts in teleoperation)
  // still holds: the operator, not the semiautonomy, drives.
  if (teleoperation_reason_) controller_->requestTeleoperation(*teleoperation_reason_);
  has_output_ = false;
}

const SensorFrame& IbisNavigator::sensorsFromObstacles() {
  // Bin the robot-frame obstacle points into the scanner's beams (nearest beam, shortest range).
  mrpt::maps::CSimplePointsMap pts;
  mrpt::system::TTimeStamp ts;
  SensorFrame& f = fallback_frame_;
  f.t_s = m_robot.getNavigationTime();
  std::fill(f.scan.range_m.begin(), f.scan.range_m.end(), build_.scanner.range_max_m);
  std::fill(f.scan.valid.begin(), f.scan.valid.end(), 0);
  f.scan.fresh = true;
  f.scan.t_s = f.t_s;
  if (m_robot.senseObstacles(pts, ts)) {
    const auto& sc = build_.scanner;
    const double step = sc.fov_rad / (sc.beams - 1);
    for (std::size_t i = 0; i < pts.size(); ++i) {
      float px, py, pz;
      pts.getPoint(i, px, py, pz);
      const double dx = px - sc.mount.x_m, dy = py - sc.mount.y_m;
      const double a = wrapAngle(std::atan2(dy, dx) - sc.mount.yaw_rad);
      const long k = std::lround((a + 0.5 * sc.fov_rad) / step);
      if (k < 0 || k >= sc.beams) continue;
      const double r = std::hypot(dx, dy);
      if (r < sc.range_min_m || r > sc.range_max_m) continue;
      if (!f.scan.valid[k] || r < f.scan.range_m[k]) {
        f.scan.range_m[k] = r;
        f.scan.valid[k] = 1;
      }
    }
  }
  for (auto& r : f.ranges) r = RangeReading{f.t_s, true, 0.0, false};
  return f;
}

void IbisNavigator::performNavigationStep() {
  ++steps_;
  control::ControllerInput in;
  in.t_s = m_robot.getNavigationTime();
  in.X_WB_estimate = Pose2{m_curPoseVel.pose.x, m_curPoseVel.pose.y, m_curPoseVel.pose.phi};
  in.speed_mps = m_curPoseVel.velLocal.vx;
  in.goal_W = goal_W_;
  if (sensors_ != nullptr) {
    in.sensors = &sensors_->ibisSensors();
    in.health = sensors_->ibisSensorHealth();
    in.operator_command = sensors_->operatorCommand();
  } else {
    in.sensors = &sensorsFromObstacles();
    in.health.rangefinder_failed.assign(build_.rangefinders.size(), true);  // no rangefinders here
  }
  if (in.health.rangefinder_failed.size() != build_.rangefinders.size())
    in.health.rangefinder_failed.resize(build_.rangefinders.size(), false);

  last_output_ = controller_->step(in);
  has_output_ = true;

  if (last_output_.mode == control::Mode::EmergencyStop) {
    doEmergencyStop("IBIS: bumper contact, emergency stop");
    latch_error_ = true;
    return;
  }
  CVehicleVelCmd_DiffDriven cmd;  // never copy-construct a CVehicleVelCmd (MRPT 2.5.8 aborts)
  cmd.lin_vel = 0.5 * (last_output_.command.right_mps + last_output_.command.left_mps);
  cmd.ang_vel = (last_output_.command.right_mps - last_output_.command.left_mps) / build_.body.track_m;
  changeSpeeds(cmd);
  if (navlog_) writeNavlogRecord(in, cmd);
}

struct IbisNavigator::Navlog {
  explicit Navlog(const std::string& path) : file(path) {
    if (!out.open(file.tmpPath())) throw io::OutputError(path, "cannot open a temporary file beside it");
  }
  io::AtomicPath file;
  mrpt::io::CFileGZOutputStream out;
  int exceptions_at_open{std::uncaught_exceptions()};
};

void IbisNavigator::enableNavlog(const std::string& path) { navlog_ = std::make_unique<Navlog>(path); }

void IbisNavigator::closeNavlog() {
  if (!navlog_) return;
  const std::unique_ptr<Navlog> log = std::move(navlog_);
  log->out.close();
  io::checkGzipFile(log->file.tmpPath(), log->file.path());
  log->file.commit();
}

IbisNavigator::~IbisNavigator() {
  if (!navlog_ || std::uncaught_exceptions() > navlog_->exceptions_at_open) return;
  try {
    closeNavlog();
  } catch (const io::OutputError& e) {
    std::cerr << "error: " << e.what() << "\n";
  }
}

void IbisNavigator::writeNavlogRecord(const control::ControllerInput& in, const mrpt::kinematics::CVehicleVelCmd& cmd) {
  mrpt::nav::CLogFileRecord rec;
  rec.nPTGs = 0;
  rec.robotPoseLocalization = m_curPoseVel.pose;
  rec.robotPoseOdometry = m_curPoseVel.rawOdometry;
  rec.cur_vel = m_curPoseVel.velGlobal;
  rec.cur_vel_local = m_curPoseVel.velLocal;
  const Vec2 g_B = in.X_WB_estimate.inverseTransformPoint(goal_W_);
  rec.WS_targets_relative.emplace_back(g_B.x(), g_B.y(), 0.0);
  rec.robotShape_radius = build_.body.halfDiagonal_m();
  appendObstaclePoints(build_.scanner, in.sensors->scan, rec.WS_Obstacles);
  auto c = std::make_shared<CVehicleVelCmd_DiffDriven>();
  *c = dynamic_cast<const CVehicleVelCmd_DiffDriven&>(cmd);  // operator= is safe, the copy ctor is not
  rec.cmd_vel = c;
  rec.timestamps["tim_start_iteration"] = mrpt::Clock::now();
  const auto& o = last_output_;
  rec.values["ibis.u_L"] = o.command.left_mps;
  rec.values["ibis.u_R"] = o.command.right_mps;
  for (int j = 0; j < 4; ++j) {
    rec.values["ibis.c" + std::to_string(j + 1)] = o.weights[j];
    rec.values["ibis.u_L" + std::to_string(j + 1)] = o.sub_behaviour[j].left_mps;
    rec.values["ibis.u_R" + std::to_string(j + 1)] = o.sub_behaviour[j].right_mps;
  }
  rec.values["ibis.water_tank"] = o.water_tank_level;
  rec.additional_debug_msgs["ibis.behaviour"] = control::toString(o.behaviour);
  rec.additional_debug_msgs["ibis.mode"] = control::toString(o.mode);
  auto arch = mrpt::serialization::archiveFrom(navlog_->out);
  try {
    arch << rec;
  } catch (const std::exception& e) {  // MRPT throws a plain exception when the stream refuses bytes
    throw io::OutputError(navlog_->file.path(), std::string("write failed (disk full?): ") + e.what());
  }
}

}  // namespace ibis::navigation
