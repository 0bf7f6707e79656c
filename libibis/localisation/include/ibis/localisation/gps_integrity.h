#pragma once
/// GPS integrity monitor (docs/study.md#48-failure-detection): each control iteration, semiautonomy hands over to
/// teleoperation when
///   - the fix is lost: the latest GGA has fix_quality 0, or no GGA newer than fix_timeout_s;
///   - the GPS-derived position jumps by more than jump_threshold_m between consecutive fixes;
///   - the GPS-derived distance to the goal jumps by more than goal_jump_threshold_m between
///     successive iterations ("compares the robot position and its distance to the goal").
/// Positions are the antenna's, in ENU of the world's geodetic origin (sensors::geodeticToEnu),
/// independent of the EKF (a jump the filter would smooth away must still be seen).
/// The handover latches, as in the study; with resume_semiautonomy_on_recovery it is released
/// after recovery_time_s of healthy GPS (valid fresh fixes, no jump).
#include <string>

#include "ibis/core/geometry.h"
#include "ibis/core/readings.h"
#include "ibis/core/geodetic.h"

namespace ibis::io {
class Node;
template <class T>
class FieldTable;
}

namespace ibis::localisation {

struct GpsIntegrityParams {
  bool enabled{true};
  double fix_timeout_s{1.0};           ///< 5 missed fixes at 5 Hz
  double jump_threshold_m{10.0};       ///< paper §3.5
  double goal_jump_threshold_m{10.0};  ///< paper §3.5
  bool resume_semiautonomy_on_recovery{false};  ///< the study latches teleoperation
  double recovery_time_s{2.0};         ///< healthy time before resuming (when enabled)
};

/// Parses an `integrity:` map (all keys optional, unknown keys are errors).
[[nodiscard]] GpsIntegrityParams parseGpsIntegrityParams(const io::Node& node);
/// Its field table (keys, units, ranges, defaults, docs), for the reference and nested reading.
[[nodiscard]] const io::FieldTable<GpsIntegrityParams>& gpsIntegrityTable();

enum class GpsFault { None, NoFix, StaleFix, PositionJump, GoalDistanceJump };
const char* toString(GpsFault f);

struct GpsIntegrityStatus {
  bool teleoperation{false};      ///< hand control to the operator (latched)
  bool handover_now{false};       ///< true on the iteration the handover happens
  bool resumed_now{false};        ///< true on the iteration semiautonomy resumes
  GpsFault fault{GpsFault::None};        ///< fault detected in this iteration (None if healthy)
  GpsFault handover_reason{GpsFault::None};  ///< reason of the latest handover
  double handover_t_s{-1.0};      ///< time of the latest handover (-1: never)
  double jump_m{0.0};             ///< position change at the latest fresh fix
  double goal_jump_m{0.0};        ///< goal-distance change in this iteration
  bool has_position{false};
  Vec2 p_W{0.0, 0.0};             ///< latest valid GPS (antenna) position
};

class GpsIntegrityMonitor {
 public:
  GpsIntegrityMonitor(const GpsIntegrityParams& params, const GeodeticOrigin& origin);

  /// One control iteration: the latest delivered GGA (fresh or held), the time and the goal.
  const GpsIntegrityStatus& check(const GpsReading& gps, double t_s, const Vec2& goal_W);
  [[nodiscard]] const GpsIntegrityStatus& status() const { return st_; }
  [[nodiscard]] int handovers() const { return handovers_; }
  [[nodiscard]] const GpsIntegrityParams& params() const { return params_; }

 private:
  GpsIntegrityParams params_;
  GeodeticOrigin origin_;
  GpsIntegrityStatus st_;
  double t_first_s_{-1.0};        ///< first check (timeout reference before any fix)
  double last_fix_t_s_{-1.0};     ///< sample time of the last fix used
  bool have_fix_{false};          ///< reference for the jump check (reset by an outage)
  Vec2 last_fix_W_{0.0, 0.0};
  bool have_goal_dist_{false};
  double last_goal_dist_m_{0.0};
  double healthy_since_s_{-1.0};
  int handovers_{0};
};

}  // namespace ibis::localisation
