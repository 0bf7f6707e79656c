#include "ibis/localisation/gps_integrity.h"

#include <cmath>

#include "ibis/io/field_table.h"
#include "ibis/io/yaml.h"
#include "ibis/sensors/sensor_suite.h"

namespace ibis::localisation {

const char* toString(GpsFault f) {
  switch (f) {
    case GpsFault::None: return "none";
    case GpsFault::NoFix: return "no_fix";
    case GpsFault::StaleFix: return "stale_fix";
    case GpsFault::PositionJump: return "position_jump";
    case GpsFault::GoalDistanceJump: return "goal_distance_jump";
  }
  return "?";
}

const io::FieldTable<GpsIntegrityParams>& gpsIntegrityTable() {
  using P = GpsIntegrityParams;
  using io::Range;
  static const io::FieldTable<P> t({
      io::boolean<P>(IBIS_FIELD(P, enabled), "false: GPS faults never hand over to teleoperation"),
      io::real<P>(IBIS_FIELD(P, fix_timeout_s), "s", Range::closed(1e-3, 1e4), "no new fix for this long: a GPS failure (5 fixes at 5 Hz)"),
      io::real<P>(IBIS_FIELD(P, jump_threshold_m), "m", Range::closed(1e-3, 1e6), "a fix this far from the prediction: a position jump"),
      io::real<P>(IBIS_FIELD(P, goal_jump_threshold_m), "m", Range::closed(1e-3, 1e6), "the goal distance changing by this much in one fix: a jump"),
      io::boolean<P>(IBIS_FIELD(P, resume_semiautonomy_on_recovery), "true: back to semiautonomy once the GPS is healthy again (the study latches)"),
      io::real<P>(IBIS_FIELD(P, recovery_time_s), "s", Range::closed(0, 1e4), "healthy time before resuming (with resume_semiautonomy_on_recovery)"),
  });
  return t;
}

GpsIntegrityParams parseGpsIntegrityParams(const io::Node& n) {
  GpsIntegrityParams p;
  gpsIntegrityTable().read(n, p);
  return p;
}

GpsIntegrityMonitor::GpsIntegrityMonitor(const GpsIntegrityParams& params, const GeodeticOrigin& origin)
    : params_(params), origin_(origin) {}

const GpsIntegrityStatus& GpsIntegrityMonitor::check(const GpsReading& gps, double t_s, const Vec2& goal_W) {
  if (t_first_s_ < 0.0) t_first_s_ = t_s;
  st_.handover_now = false;
  st_.resumed_now = false;
  st_.fault = GpsFault::None;
  st_.goal_jump_m = 0.0;
  if (!params_.enabled) return st_;

  GpsFault fault = GpsFault::None;
  const bool has_reading = gps.t_s >= 0.0;
  // New by its time stamp (a fix sampled between two iterations is held with fresh = false).
  const bool new_fix = has_reading && gps.fix_quality > 0 && gps.t_s > last_fix_t_s_;
  if (new_fix) {
    const Vec3 enu = sensors::geodeticToEnu(origin_, gps.latitude_deg, gps.longitude_deg, gps.altitude_m);
    const Vec2 p(enu.x(), enu.y());
    st_.jump_m = have_fix_ ? (p - last_fix_W_).norm() : 0.0;
    if (have_fix_ && st_.jump_m > params_.jump_threshold_m) fault = GpsFault::PositionJump;
    last_fix_W_ = p;
    last_fix_t_s_ = gps.t_s;
    have_fix_ = true;
    st_.p_W = p;
    st_.has_position = true;
  } else if (has_reading && gps.fix_quality <= 0) {
    fault = GpsFault::NoFix;
  }
  if (fault == GpsFault::None) {
    const double ref_t_s = last_fix_t_s_ >= 0.0 ? last_fix_t_s_ : t_first_s_;
    if (t_s - ref_t_s > params_.fix_timeout_s) fault = GpsFault::StaleFix;
  }
  if (fault == GpsFault::NoFix || fault == GpsFault::StaleFix) {
    // After an outage the first fix starts a new reference: the robot may have moved meanwhile.
    have_fix_ = false;
    have_goal_dist_ = false;
  } else if (st_.has_position) {
    const double e = (goal_W - st_.p_W).norm();
    if (have_goal_dist_) {
      st_.goal_jump_m = std::abs(e - last_goal_dist_m_);
      if (fault == GpsFault::None && st_.goal_jump_m > params_.goal_jump_threshold_m)
        fault = GpsFault::GoalDistanceJump;
    }
    last_goal_dist_m_ = e;
    have_goal_dist_ = true;
  }

  st_.fault = fault;
  if (fault != GpsFault::None) {
    healthy_since_s_ = -1.0;
    if (!st_.teleoperation) {
      st_.teleoperation = true;
      st_.handover_now = true;
      st_.handover_reason = fault;
      st_.handover_t_s = t_s;
      ++handovers_;
    }
  } else {
    if (healthy_since_s_ < 0.0) healthy_since_s_ = t_s;
    if (st_.teleoperation && params_.resume_semiautonomy_on_recovery &&
        t_s - healthy_since_s_ >= params_.recovery_time_s) {
      st_.teleoperation = false;
      st_.resumed_now = true;
    }
  }
  return st_;
}

}  // namespace ibis::localisation
