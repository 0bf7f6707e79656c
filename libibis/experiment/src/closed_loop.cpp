#include "ibis/experiment/closed_loop.h"

#include <algorithm>
#include <cmath>

#include "ibis/experiment/controllers.h"
#include "ibis/experiment/runner.h"
#include "ibis/faults/fault_injector.h"
#include "ibis/localisation/gps_ins_ekf.h"
#include "ibis/localisation/gps_integrity.h"
#include "ibis/navigation/ibis_navigator.h"
#include "ibis/sim/simulation.h"
#include "ibis/teleop/operator_model.h"
#include "sim_robot_interface.h"

namespace ibis::experiment {

/// The pieces that speak MRPT or drive the operator: kept out of the header.
struct ClosedLoop::Parts {
  Parts(const ExperimentSpec& spec, sim::Simulation& sim, const SensorFrame& delivered,
        const localisation::GpsInsLocaliser& localiser)
      : op(teleop::makeOperatorModel(spec.op.model)),
        integrity(spec.localisation.integrity, spec.world.origin),
        clock(0.0),
        robot(sim, delivered, localiser, *op, spec.goal_m) {
    robot.setMinLoggingLevel(mrpt::system::LVL_WARN);  // MRPT's interface logs every event at INFO
  }
  std::unique_ptr<teleop::OperatorModel> op;
  localisation::GpsIntegrityMonitor integrity;
  navigation::SimulatedClock clock;  ///< mrpt::Clock follows simulated time (deterministic runs)
  SimRobotInterface robot;
};

ClosedLoop::ClosedLoop(const ExperimentSpec& spec, const RunSpec& run, RunResult& result, const std::string& cache_dir)
    : spec_(spec), result_(result) {
  // Common random numbers: the noise depends on (world, seed) only, not on the run's name.
  const Rng run_rng = episodeRng(spec.world.name, run.seed);
  sim_ = std::make_unique<sim::Simulation>(spec.world, spec.robot, spec.start, run_rng);
  // Faults sit between the ideal sensors and the controller: the navigator only sees delivered_.
  injector_ = std::make_unique<faults::FaultInjector>(run.faults, spec.robot.sensors, spec.world.origin, run_rng);
  // A sensor that a fault silences for good is not simulated from then on: same frames, less work.
  for (const faults::FaultInjector::Replaced& r : injector_->valuesReplacedForGood())
    sim_->skipSensorValuesFrom(r.sensor, r.from_s);
  delivered_ = sim_->sensors();
  injector_->apply(sim_->sensors(), 0.0, delivered_);
  // The position controller: GPS/INS EKF on the delivered (possibly faulted) readings.
  localiser_ = std::make_unique<localisation::GpsInsLocaliser>(spec.localisation, spec.robot.sensors,
                                                               spec.world.origin, spec.start);
  ideal_localisation_ = spec.localisation.mode == localisation::LocalisationMode::Ideal;
  updateLocalisation();
  parts_ = std::make_unique<Parts>(spec, *sim_, delivered_, *localiser_);

  const double control_period_s = 1.0 / spec.controller.control_rate_hz;
  const DriverContext context{spec, parts_->robot, parts_->robot, parts_->robot.commandRef(), control_period_s,
                              cache_dir, result};
  driver_ = ControllerRegistry::instance().make(spec.baseline.type, context);
  result.controller = spec.baseline.label();
  control_every_ = std::max(1L, std::lround(1.0 / (spec.controller.control_rate_hz * spec.dt_s)));
  max_steps_ = std::lround(spec.t_max_s / spec.dt_s);
  best_goal_distance_m_ = (spec.start.position() - spec.goal_m).norm();
}

const char* toString(LoopEnd e) {
  switch (e) {
    case LoopEnd::Running: return "running";
    case LoopEnd::GoalReached: return "goal_reached";
    case LoopEnd::TimeUp: return "time_up";
    case LoopEnd::StoppedAtRest: return "stopped_at_rest";
    case LoopEnd::Fell: return "fell";
    case LoopEnd::OutOfBounds: return "out_of_bounds";
    case LoopEnd::Stuck: return "stuck";
  }
  return "?";
}

LoopEnd ClosedLoop::checkRun() {
  const RunChecks& c = spec_.checks;
  if (!c.enabled) return LoopEnd::Running;
  if (sim_->holeFraction() >= c.fall_fraction) return LoopEnd::Fell;
  if (c.bounds && sim_->outOfBounds()) return LoopEnd::OutOfBounds;
  if (c.stuck_time_s > 0.0) {
    // Progress is judged on ground truth: the check is about the robot, not what it believes.
    const double d = (sim_->truth().X_WB.position() - spec_.goal_m).norm();
    if (d <= best_goal_distance_m_ - c.stuck_progress_m) {
      best_goal_distance_m_ = d;
      best_since_s_ = sim_->time_s();
    } else if (sim_->time_s() - best_since_s_ >= c.stuck_time_s) {
      return LoopEnd::Stuck;
    }
  }
  return LoopEnd::Running;
}

ClosedLoop::~ClosedLoop() = default;

void ClosedLoop::updateLocalisation() {
  if (ideal_localisation_)
    localiser_->updateIdeal(sim_->truth());
  else
    localiser_->update(delivered_, sim_->time_s());
}

void ClosedLoop::start() {
  if (spec_.op.start_mode == "teleoperation" && driver_->canHandOver()) {
    driver_->requestTeleoperation("experiment starts in teleoperation");
    parts_->op->startTeleoperation(0.0);
  }
  driver_->start(spec_.goal_m, spec_.controller.goal_reach_tolerance_m);
}

void ClosedLoop::controlStep(double t) {
  parts_->clock.set(t);
  if (!ideal_localisation_) {
    const auto& st = parts_->integrity.check(delivered_.gps, t, spec_.goal_m);
    if (st.handover_now && driver_->canHandOver()) {
      driver_->requestTeleoperation(std::string("GPS integrity: ") + localisation::toString(st.handover_reason));
      parts_->op->startTeleoperation(t);
      result_.handover_reason = localisation::toString(st.handover_reason);
    }
    if (st.resumed_now && driver_->canHandOver()) driver_->requestSemiautonomy();
  }
  const control::ControllerOutput* out = driver_->step();
  ++result_.control_steps;
  if (out == nullptr) return;
  if (out->mode == control::Mode::EmergencyStop) emergency_stop_ = true;
  if (out->mode == control::Mode::GoalReached) controller_at_goal_ = true;
  const double period_s = static_cast<double>(control_every_) * spec_.dt_s;
  for (LoopObserver* o : observers_) o->onControl(*this, *out, t, period_s);
}

bool ClosedLoop::step() {
  if (end_ != LoopEnd::Running) return false;
  if (k_ >= max_steps_) {
    end_ = LoopEnd::TimeUp;
    return false;
  }
  const double t = static_cast<double>(k_) * spec_.dt_s;
  if (k_ % control_every_ == 0) controlStep(t);
  for (LoopObserver* o : observers_) o->onSample(*this, t);
  sim_->step(parts_->robot.command(), spec_.dt_s);
  injector_->apply(sim_->sensors(), sim_->time_s(), delivered_);
  updateLocalisation();
  ++k_;
  for (LoopObserver* o : observers_) o->onAdvance(*this);
  // At the goal by the signal the indices use (IndexSource: the estimate, as the controller sees
  // it, or ground truth).
  const Vec2 position =
      spec_.index_source == IndexSource::Truth ? sim_->truth().X_WB.position() : estimate().position();
  const bool at_rest = sim_->truth().left_wheel_mps == 0.0 && sim_->truth().right_wheel_mps == 0.0;
  if ((position - spec_.goal_m).norm() <= spec_.controller.goal_reach_tolerance_m) {
    end_ = LoopEnd::GoalReached;
  } else if (const LoopEnd checked = checkRun(); checked != LoopEnd::Running) {
    end_ = checked;
  } else if ((emergency_stop_ || controller_at_goal_) && at_rest) {
    // A latched emergency stop (or a goal the controller believes reached while the robot is
    // really short of it) with the robot at rest ends the motion for good: the robot stands
    // still until Tmax. The rest is not simulated; the observers count it (IndexObserver).
    end_ = LoopEnd::StoppedAtRest;
  } else if (k_ >= max_steps_) {
    end_ = LoopEnd::TimeUp;
  }
  return end_ == LoopEnd::Running;
}

void ClosedLoop::run() {
  start();
  while (step()) {
  }
  const LoopEndInfo info = end();
  for (LoopObserver* o : observers_) o->onEnd(*this, info, result_);
}

double ClosedLoop::time_s() const { return sim_->time_s(); }
Pose2 ClosedLoop::estimate() const { return localiser_->estimate(); }
Eigen::Matrix3d ClosedLoop::estimateCovariance() const { return localiser_->covariance(); }
double ClosedLoop::estimatedSpeed_mps() const { return localiser_->speed_mps(); }
const robot::PlatformState* ClosedLoop::truth() const { return &sim_->truth(); }
std::uint64_t ClosedLoop::faultsActiveMask(double t_s) const { return injector_->activeMask(t_s); }
bool ClosedLoop::bodyContact() const { return sim_->inContact(); }
double ClosedLoop::bodyClearance_m(double search_radius_m) const { return sim_->clearance_m(search_radius_m); }

}  // namespace ibis::experiment
