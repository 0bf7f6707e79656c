#include "replay_loop.h"

#include <mrpt/core/Clock.h>

#include <cmath>

#include "ibis/core/rng.h"
#include "ibis/replay/label_map.h"
#include "ibis/sensors/sensor_suite.h"

namespace ibis::replay {
namespace {

constexpr double kTimeEps_s = 1e-6;

SensorFrame emptyFrame(const SensorSuiteSpec& s) {
  SensorFrame f;
  f.scan.range_m.assign(static_cast<std::size_t>(s.scanner.beams), s.scanner.range_max_m);
  f.scan.valid.assign(static_cast<std::size_t>(s.scanner.beams), 0);
  f.ranges.resize(s.rangefinders.size());
  for (std::size_t k = 0; k < s.rangefinders.size(); ++k) f.ranges[k].range_m = s.rangefinders[k].range_max_m;
  f.radars.resize(s.radars.size());
  f.bumpers.resize(s.bumpers.size());
  return f;
}

void clearFresh(SensorFrame& f) {
  f.scan.fresh = f.gps.fresh = f.compass.fresh = f.inclinometer.fresh = f.imu.fresh = f.odometry.fresh = false;
  for (auto& r : f.ranges) r.fresh = false;
  for (auto& r : f.radars) r.fresh = false;
  for (auto& b : f.bumpers) b.fresh = false;
}

}  // namespace

// ------------------------------------------------------------------------------ robot interface

ReplayRobot::ReplayRobot(ReplayLoop& loop, const SensorSuiteSpec& sensors) : loop_(loop), sensors_(sensors) {
  health_.rangefinder_failed.assign(sensors.rangefinders.size(), false);
  setMinLoggingLevel(mrpt::system::LVL_WARN);
}

bool ReplayRobot::getCurrentPoseAndSpeeds(mrpt::math::TPose2D& pose, mrpt::math::TTwist2D& vel_global,
                                          mrpt::system::TTimeStamp& timestamp, mrpt::math::TPose2D& odometry,
                                          std::string& frame_id) {
  const Pose2 X = loop_.estimate();
  const double v = loop_.estimatedSpeed_mps();
  const OdometryReading& o = loop_.delivered().odometry;
  pose = {X.x_m, X.y_m, X.yaw_rad};
  vel_global = {std::cos(X.yaw_rad) * v, std::sin(X.yaw_rad) * v, o.omega_radps};
  timestamp = mrpt::Clock::now();  // log time (navigation::SimulatedClock)
  odometry = {o.X_OB.x_m, o.X_OB.y_m, o.X_OB.yaw_rad};
  frame_id = "map";
  return true;
}

bool ReplayRobot::changeSpeeds(const mrpt::kinematics::CVehicleVelCmd& vel_cmd) {
  const auto& c = dynamic_cast<const mrpt::kinematics::CVehicleVelCmd_DiffDriven&>(vel_cmd);
  const double half_turn = 0.5 * sensors_.body.track_m * c.ang_vel;
  command_ = WheelSpeeds{c.lin_vel - half_turn, c.lin_vel + half_turn};
  return true;
}

bool ReplayRobot::stop(bool) {
  command_ = WheelSpeeds{};  // open loop: nothing to brake
  return true;
}

mrpt::kinematics::CVehicleVelCmd::Ptr ReplayRobot::getStopCmd() {
  return std::make_shared<mrpt::kinematics::CVehicleVelCmd_DiffDriven>();
}

bool ReplayRobot::senseObstacles(mrpt::maps::CSimplePointsMap& obstacles, mrpt::system::TTimeStamp& timestamp) {
  obstacles.clear();
  navigation::appendObstaclePoints(sensors_.scanner, loop_.delivered().scan, obstacles);
  timestamp = mrpt::Clock::now();
  return true;
}

double ReplayRobot::getNavigationTime() { return loop_.time_s() - nav_t0_s_; }
void ReplayRobot::resetNavigationTimer() { nav_t0_s_ = loop_.time_s(); }
const SensorFrame& ReplayRobot::ibisSensors() { return loop_.delivered(); }
WheelSpeeds ReplayRobot::operatorCommand() { return loop_.operatorCommand(); }

void OdometryPose::update(const OdometryReading& o) {
  if (o.t_s < 0.0 || o.t_s <= last_t_s) return;
  last_t_s = o.t_s;
  if (!X_O0) X_O0 = o.X_OB;
  X_WB = X_WB0 * (X_O0->inverse() * o.X_OB);
  v_mps = o.v_mps;
}

// ------------------------------------------------------------------------------ loop

ReplayLoop::ReplayLoop(const RecordedLog& log, const ReplaySetup& setup, bool with_faults, ReplayPass& pass)
    : log_(log), setup_(setup), pass_(pass), spec_(setup.spec) {
  const SensorSuiteSpec& sensors = spec_.robot.sensors;
  has_gps_ = matchedCount(log, sensors, {SensorKind::Gps, 0}) > 0;
  choosePoseSource();
  chooseStartAndGoal();
  ideal_ = delivered_ = emptyFrame(sensors);
  scored_ = setup.recorded;
  std::vector<faults::FaultSpec> injected = with_faults ? setup.injected : std::vector<faults::FaultSpec>{};
  scored_.insert(scored_.end(), injected.begin(), injected.end());
  injector_ = std::make_unique<faults::FaultInjector>(injected, sensors, spec_.world.origin,
                                                      Rng(setup.seed).child("replay"));
  if (pass_.pose_source != "odometry" && pass_.pose_source != "none")
    ekf_ = std::make_unique<localisation::GpsInsLocaliser>(spec_.localisation, sensors, spec_.world.origin, spec_.start);
  odometry_.X_WB0 = odometry_.X_WB = spec_.start;
  integrity_ = std::make_unique<localisation::GpsIntegrityMonitor>(spec_.localisation.integrity, spec_.world.origin);
  operator_ = teleop::makeOperatorModel(spec_.op.model);
  robot_ = std::make_unique<ReplayRobot>(*this, sensors);
  if (setup.from_experiment) {
    control_every_ = std::max(1L, std::lround(1.0 / (spec_.controller.control_rate_hz * spec_.dt_s)));
    period_s_ = static_cast<double>(control_every_) * spec_.dt_s;
  } else {
    period_s_ = 1.0 / spec_.controller.control_rate_hz;
  }
  if (pass_.controller) {
    const experiment::DriverContext context{spec_, *robot_, *robot_, robot_->commanded(), period_s_, "", pass_.result};
    driver_ = experiment::ControllerRegistry::instance().make("ibis", context);
  }
}

ReplayLoop::~ReplayLoop() = default;

void ReplayLoop::choosePoseSource() {
  const SensorSuiteSpec& s = spec_.robot.sensors;
  const bool odo = matchedCount(log_, s, {SensorKind::Odometry, 0}) > 0;
  const bool imu = matchedCount(log_, s, {SensorKind::Imu, 0}) > 0;
  pass_.controller = odo || imu || !has_gps_;
  if (has_gps_ || imu)
    pass_.pose_source = "gps_ins_ekf";
  else
    pass_.pose_source = odo ? "odometry" : "none";
}

void ReplayLoop::chooseStartAndGoal() {
  std::optional<Pose2> first_odo, last_odo, last_truth;
  std::optional<Vec2> last_fix;
  const bool fix_frame = has_gps_ && !setup_.from_experiment;
  if (fix_frame && log_.first_fix) {  // a foreign GPS log: ENU about its first fix
    spec_.world.origin = GeodeticOrigin{log_.first_fix->latitude_deg, log_.first_fix->longitude_deg,
                                        log_.first_fix->altitude_m};
  }
  for (const LogStep& st : log_.steps) {
    if (st.truth) last_truth = st.truth;
    for (const Update& u : st.updates) {
      if (const auto* o = std::get_if<OdometryReading>(&u.reading)) {
        if (!first_odo) first_odo = o->X_OB;
        last_odo = o->X_OB;
      } else if (const auto* g = std::get_if<GpsReading>(&u.reading); g && g->fix_quality > 0) {
        const Vec3 p = sensors::geodeticToEnu(spec_.world.origin, g->latitude_deg, g->longitude_deg, g->altitude_m);
        last_fix = Vec2(p.x(), p.y());
      }
    }
  }
  if (!setup_.from_experiment) {
    spec_.start = fix_frame ? Pose2{0.0, 0.0, 0.0} : first_odo.value_or(Pose2{0.0, 0.0, 0.0});
    if (fix_frame) spec_.localisation.initial_yaw_std_rad = deg2rad(90.0);  // heading unknown at the start
  }
  if (setup_.goal) {
    pass_.goal = *setup_.goal;
    pass_.goal_source = setup_.goal_source;
  } else if (last_truth) {
    pass_.goal = last_truth->position();
    pass_.goal_source = "last ground-truth pose";
  } else if (fix_frame && last_fix) {
    pass_.goal = *last_fix;
    pass_.goal_source = "last GPS fix";
  } else if (last_odo && first_odo) {
    pass_.goal = (spec_.start * (first_odo->inverse() * *last_odo)).position();
    pass_.goal_source = "last odometry pose";
  } else {
    pass_.goal = spec_.start.position();
    pass_.goal_source = "start (the log has no pose)";
  }
}

Pose2 ReplayLoop::estimate() const { return ekf_ ? ekf_->estimate() : odometry_.X_WB; }
Eigen::Matrix3d ReplayLoop::estimateCovariance() const { return ekf_ ? ekf_->covariance() : Eigen::Matrix3d::Zero(); }
double ReplayLoop::estimatedSpeed_mps() const { return ekf_ ? ekf_->speed_mps() : odometry_.v_mps; }

std::uint64_t ReplayLoop::faultsActiveMask(double t_s) const {
  std::uint64_t mask = 0;
  const std::size_t n = setup_.recorded.size();
  for (std::size_t i = 0; i < n && i < 64; ++i)
    if (setup_.recorded[i].activeAt(t_s)) mask |= std::uint64_t{1} << i;
  return n >= 64 ? mask : mask | (injector_->activeMask(t_s) << n);
}

WheelSpeeds ReplayLoop::operatorCommand() {
  return operator_->command(now_s_, truth_ ? truth_->X_WB : estimate(), pass_.goal);
}

double ReplayLoop::controlTime(long j) const {
  // The closed loop's control clock: step k = j * control_every at k * dt (a product, no drift).
  if (setup_.from_experiment) return static_cast<double>(j * control_every_) * spec_.dt_s;
  return static_cast<double>(j) * period_s_;
}

void ReplayLoop::applyStep(const LogStep& step) {
  clearFresh(ideal_);
  for (const Update& u : step.updates) applyUpdate(u, ideal_);
  ideal_.t_s = step.frame_t_s;
  now_s_ = step.frame_t_s;
  if (step.truth) {
    robot::PlatformState s;
    const double nan = std::nan("");
    s.v_mps = s.left_wheel_mps = s.right_wheel_mps = s.omega_radps = nan;
    s.X_WB = *step.truth;
    s.t_s = step.t_s;
    truth_ = s;
  }
  injector_->apply(ideal_, step.frame_t_s, delivered_);
  if (ekf_) ekf_->update(delivered_, step.frame_t_s);
  odometry_.update(delivered_.odometry);
  for (experiment::LoopObserver* o : observers_) o->onSample(*this, step.t_s);
}

void ReplayLoop::controlStep(double t) {
  clock_.set(t);
  if (!log_.exact) now_s_ = t;
  const bool can_hand_over = driver_ && driver_->canHandOver();
  if (has_gps_) {
    const auto& st = integrity_->check(delivered_.gps, t, pass_.goal);
    if (st.handover_now && can_hand_over) {
      driver_->requestTeleoperation(std::string("GPS integrity: ") + localisation::toString(st.handover_reason));
      operator_->startTeleoperation(t);
    }
    if (st.handover_now) pass_.result.handover_reason = localisation::toString(st.handover_reason);
    if (st.resumed_now && can_hand_over) driver_->requestSemiautonomy();
  }
  ++pass_.result.control_steps;
  control::ControllerOutput gps_only;
  const control::ControllerOutput* out = &gps_only;
  if (driver_) {
    out = driver_->step();
    if (out == nullptr) return;
  } else {  // no controller: the monitor's verdict only, no command
    const double nan = std::nan("");
    gps_only.command = {nan, nan};
    gps_only.mode = integrity_->status().teleoperation ? control::Mode::Teleoperation : control::Mode::Semiautonomy;
    gps_only.goal_distance_m = (estimate().position() - pass_.goal).norm();
  }
  pass_.commands.push_back({t, out->command, out->behaviour, out->mode});
  for (experiment::LoopObserver* o : observers_) o->onControl(*this, *out, t, period_s_);
}

void ReplayLoop::run() {
  if (driver_) {
    if (spec_.op.start_mode == "teleoperation") {
      driver_->requestTeleoperation("experiment starts in teleoperation");
      operator_->startTeleoperation(0.0);
    }
    driver_->start(pass_.goal, spec_.controller.goal_reach_tolerance_m);
  }
  long j = 0;
  bool first = true;
  for (const LogStep& step : log_.steps) {
    for (; controlling_ && controlTime(j) < step.t_s - kTimeEps_s; ++j) controlStep(controlTime(j));
    applyStep(step);
    // As the closed loop: the goal test follows each step after the first.
    if (!first && controlling_ && driver_ &&
        (estimate().position() - pass_.goal).norm() <= spec_.controller.goal_reach_tolerance_m) {
      controlling_ = false;
      pass_.goal_reached_s = step.t_s;
    }
    first = false;
  }
  double t_end = 0.0;
  for (const LogStep& s : log_.steps) t_end = std::max(t_end, s.t_s);
  for (; controlling_ && controlTime(j) <= t_end + kTimeEps_s; ++j) controlStep(controlTime(j));
  endRun();
}

void ReplayLoop::endRun() {
  pass_.fault_ledger_csv = injector_->ledger().toCsv();
  const experiment::LoopEndInfo info{experiment::LoopEnd::TimeUp, static_cast<long>(log_.steps.size()),
                                     static_cast<long>(log_.steps.size()), spec_.dt_s};
  for (experiment::LoopObserver* o : observers_) o->onEnd(*this, info, pass_.result);
}

}  // namespace ibis::replay
