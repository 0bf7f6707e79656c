#include "ibis/experiment/observers.h"

#include <stdexcept>

#include <cmath>
#include <iomanip>
#include <limits>

#include "ibis/experiment/runner.h"
#include "ibis/interop/rawlog_writer.h"

namespace ibis::experiment {
namespace {

/// min_clearance_m is searched within this radius (a run that never comes closer reports it):
/// what matters is how close the robot came, and a small radius keeps the per-step check cheap.
constexpr double kClearanceSearch_m = 5.0;

}  // namespace

// ------------------------------------------------------------------------------ indices

IndexObserver::IndexObserver(double dt_s, double failure_t_s, double goal_tolerance_m, double t_max_s,
                             const Footprint& body, bool truth)
    : acc_(dt_s, failure_t_s, goal_tolerance_m, t_max_s),
      truth_(truth),
      min_clearance_m_(std::numeric_limits<double>::infinity()),
      clearance_bound_(body) {}

void IndexObserver::onAdvance(const LoopView& view) {
  // The exact clearance only where it could be a new minimum (the same minimum, a fraction of
  // the cost: most steps are far from the closest approach).
  const robot::PlatformState* body = view.truth();
  if (body == nullptr || !clearance_bound_.above(body->X_WB, min_clearance_m_)) {
    const double clearance_m = view.bodyClearance_m(kClearanceSearch_m);
    min_clearance_m_ = std::min(min_clearance_m_, clearance_m);
    if (body != nullptr) clearance_bound_.set(body->X_WB, clearance_m);
  }
  const bool truth = truth_ && view.truth() != nullptr;
  const Vec2 position = truth ? view.truth()->X_WB.position() : view.estimate().position();
  const double speed_mps = truth ? view.truth()->v_mps : view.estimatedSpeed_mps();
  last_goal_distance_m_ = (position - view.goal()).norm();
  acc_.add(metrics::RunSample{view.time_s(), last_goal_distance_m_, std::abs(speed_mps)});
}

void IndexObserver::onEnd(const LoopView& view, const LoopEndInfo& end, RunResult& result) {
  if (end.why == LoopEnd::StoppedAtRest) {
    // The robot stands still, e-stopped, until Tmax: the indices count that time as the study
    // defines them (e at its last value, v = 0) without simulating it.
    for (long j = end.steps; j < end.max_steps && !acc_.done(); ++j)
      acc_.add(metrics::RunSample{static_cast<double>(j + 1) * end.dt_s, last_goal_distance_m_, 0.0});
    result.stopped_at_s = view.time_s();
  }
  result.indices = acc_.finish();
  result.min_clearance_m = min_clearance_m_;
}

// ------------------------------------------------------------------------------ modes

void ModeObserver::onControl(const LoopView&, const control::ControllerOutput& o, double, double period_s) {
  behaviour_time_s_[control::toString(o.behaviour)] += period_s;
  mode_time_s_[control::toString(o.mode)] += period_s;
  if (o.behaviour != prev_behaviour_) ++switches_;
  if (o.mode == control::Mode::Teleoperation && prev_mode_ == control::Mode::Semiautonomy) ++handovers_;
  if (o.mode == control::Mode::EmergencyStop) emergency_stop_ = true;
  if (o.mode == control::Mode::Aborted) aborted_ = true;
  prev_behaviour_ = o.behaviour;
  prev_mode_ = o.mode;
}

void ModeObserver::onEnd(const LoopView& view, const LoopEndInfo& end, RunResult& result) {
  if (end.why == LoopEnd::StoppedAtRest)  // standing e-stopped until Tmax
    mode_time_s_[control::toString(control::Mode::EmergencyStop)] +=
        static_cast<double>(end.max_steps) * end.dt_s - view.time_s();
  result.behaviour_time_s = behaviour_time_s_;
  result.mode_time_s = mode_time_s_;
  result.behaviour_switches = switches_;
  result.handovers = handovers_;
  result.emergency_stop = emergency_stop_;
  result.aborted = aborted_;
}

// ------------------------------------------------------------------------------ detection

DetectionObserver::DetectionObserver(const std::vector<faults::FaultSpec>& faults, const SensorSuiteSpec& sensors,
                                     const faults::DetectorThresholds& thresholds)
    : scorer_(faults, sensors, thresholds), flags_(sensors.rangefinders.size()) {}

void DetectionObserver::onControl(const LoopView&, const control::ControllerOutput& o, double t_s, double) {
  for (std::size_t k = 0; k < flags_.size(); ++k) flags_[k] = o.health.rangefinderFailed(static_cast<int>(k));
  scorer_.step(t_s, o.health.scanner_failed, flags_);
}

void DetectionObserver::onEnd(const LoopView&, const LoopEndInfo&, RunResult& result) {
  result.detection = scorer_.finish();
}

// ------------------------------------------------------------------------------ localisation

void LocalisationObserver::onControl(const LoopView& view, const control::ControllerOutput& o, double t_s, double) {
  if (view.truth() == nullptr) return;
  metrics_.add(t_s, view.estimate(), view.truth()->X_WB, o.mode == control::Mode::Teleoperation);
}

void LocalisationObserver::onEnd(const LoopView&, const LoopEndInfo&, RunResult& result) {
  const localisation::LocalisationSummary loc = metrics_.summary();
  result.loc_rmse_m = loc.loc_rmse_m;
  result.loc_max_error_m = loc.loc_max_error_m;
  result.handover_t_s = loc.handover_t_s;
  result.handover_latency_s = std::isfinite(first_gps_fault_s_) && std::isfinite(loc.handover_t_s)
                                  ? loc.handover_t_s - first_gps_fault_s_
                                  : std::nan("");
  result.teleop_distance_m = loc.teleop_distance_m;
  result.teleop_time_s = loc.teleop_time_s;
}

// ------------------------------------------------------------------------------ time series

std::vector<std::pair<std::string, int>> figureBeams(const ScannerSpec& sc) {
  std::vector<std::pair<std::string, int>> out;
  for (int deg = -50; deg <= 50; deg += 10) {
    int best = -1;
    double best_err = 1e9;
    for (int i = 0; i < sc.beams; ++i) {
      const double err = std::abs(rad2deg(sc.beamAngle(i)) - deg);
      if (err < best_err) best_err = err, best = i;
    }
    if (best >= 0 && best_err < 0.51) out.emplace_back("L" + std::string(deg > 0 ? "+" : "") + std::to_string(deg), best);
  }
  return out;
}

TimeseriesColumns timeseriesColumnsFromString(const std::string& name) {
  if (name == "none") return TimeseriesColumns::none;
  if (name == "control") return TimeseriesColumns::control;
  if (name == "full") return TimeseriesColumns::full;
  throw std::invalid_argument("unknown time-series setting '" + name + "' (none, control, full)");
}

const char* toString(TimeseriesColumns c) {
  switch (c) {
    case TimeseriesColumns::none: return "none";
    case TimeseriesColumns::control: return "control";
    case TimeseriesColumns::full: return "full";
  }
  return "full";
}

TimeseriesObserver::TimeseriesObserver(const std::string& path, const SensorSuiteSpec& spec, TimeseriesColumns columns)
    : file_(path), beams_(figureBeams(spec.scanner)), full_(columns == TimeseriesColumns::full) {
  std::ostream& out = file_.stream();
  out << std::setprecision(6);
  out << "t_s,x_m,y_m,yaw_rad,est_x_m,est_y_m,est_yaw_rad,est_std_x_m,est_std_y_m,est_std_yaw_rad,loc_error_m,"
         "speed_mps,goal_distance_m,goal_heading_error_rad,nearest_obstacle_m";
  if (full_)
    for (int j = 1; j <= 4; ++j) out << ",u_L" << j << "_mps,u_R" << j << "_mps";
  out << ",u_L_mps,u_R_mps,wheel_L_mps,wheel_R_mps,c1,c2,c3,c4,water_tank,behaviour,mode";
  if (full_) {
    for (const auto& b : beams_) out << ",scan_" << b.first << "_m";
    for (const auto& r : spec.rangefinders) out << ",rf_" << r.name << "_m";
  }
  out << ",bumper_contact,body_contact,scanner_failed,rangefinders_failed,faults_active\n";
}

void TimeseriesObserver::onControl(const LoopView& view, const control::ControllerOutput& o, double t_s, double) {
  static const robot::PlatformState kNoTruth = [] {  // a log without ground truth: NaN columns
    robot::PlatformState s;
    const double nan = std::nan("");
    s.t_s = s.X_WB.x_m = s.X_WB.y_m = s.X_WB.yaw_rad = nan;
    s.left_wheel_mps = s.right_wheel_mps = s.v_mps = nan;
    return s;
  }();
  const robot::PlatformState& truth = view.truth() != nullptr ? *view.truth() : kNoTruth;
  const Pose2 estimate = view.estimate();
  const Eigen::Matrix3d cov = view.estimateCovariance();
  const SensorFrame& f = view.delivered();
  std::ostream& out = file_.stream();
  out << t_s << ',' << truth.X_WB.x_m << ',' << truth.X_WB.y_m << ',' << truth.X_WB.yaw_rad << ',' << estimate.x_m
      << ',' << estimate.y_m << ',' << estimate.yaw_rad << ',' << std::sqrt(std::max(0.0, cov(0, 0))) << ','
      << std::sqrt(std::max(0.0, cov(1, 1))) << ',' << std::sqrt(std::max(0.0, cov(2, 2))) << ','
      << (estimate.position() - truth.X_WB.position()).norm() << ',' << truth.v_mps << ',' << o.goal_distance_m << ','
      << o.goal_heading_error_rad << ',' << o.nearest_obstacle_m;
  if (full_)
    for (int j = 0; j < 4; ++j) out << ',' << o.sub_behaviour[j].left_mps << ',' << o.sub_behaviour[j].right_mps;
  out << ',' << o.command.left_mps << ',' << o.command.right_mps << ',' << truth.left_wheel_mps << ','
      << truth.right_wheel_mps;
  for (double c : o.weights) out << ',' << c;
  out << ',' << o.water_tank_level << ',' << control::toString(o.behaviour) << ',' << control::toString(o.mode);
  if (full_) {
    for (const auto& b : beams_) out << ',' << (f.scan.valid[b.second] ? f.scan.range_m[b.second] : std::nan(""));
    for (const auto& r : f.ranges) out << ',' << (r.echo ? r.range_m : std::nan(""));
  }
  bool bumper = false;
  for (const auto& b : f.bumpers) bumper = bumper || b.contact;
  out << ',' << bumper << ',' << view.bodyContact() << ',' << o.health.scanner_failed << ','
      << o.health.failed_rangefinders << ',' << __builtin_popcountll(view.faultsActiveMask(t_s)) << '\n';
}

void TimeseriesObserver::onEnd(const LoopView&, const LoopEndInfo&, RunResult&) { file_.commit(); }

// ------------------------------------------------------------------------------ rawlog

RawlogObserver::RawlogObserver(const std::string& path, const std::string& comment, const SensorSuiteSpec& sensors)
    : writer_(std::make_unique<interop::RawlogWriter>(path, comment)), sensors_(sensors) {}

RawlogObserver::~RawlogObserver() = default;

void RawlogObserver::onSample(const LoopView& view, double t_s) {
  const Pose2 truth = view.truth() != nullptr ? view.truth()->X_WB : view.estimate();
  writer_->writeFrame(view.delivered(), sensors_, truth, t_s);
}

void RawlogObserver::onEnd(const LoopView&, const LoopEndInfo&, RunResult&) { writer_->close(); }

}  // namespace ibis::experiment
