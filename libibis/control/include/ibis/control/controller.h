#pragma once
/// The IBIS semiautonomy controller (docs/study.md#3-the-semiautonomy-algorithm-as-published): four weighted sub-behaviours
///   u_i = sum_j c_j u_ij,  i in {L, R}
/// (1 goal heading, 2 speed, 3 modified VFH on the 101 scanner beams, 4 Braitenberg map of the
/// rangefinders), weights c1 = c2 = 1, c3 = 0.6 (0 when the scanner has failed),
/// c4 = 0.4 alpha(n) with n failed rangefinders, a WaterTank that switches composite behaviours,
/// and the modes semiautonomy / teleoperation / emergency stop / aborted.
/// Pure C++: inputs are what the robot's navigation controller receives (sensor readings, the
/// pose estimate of the position controller, failure flags), never ground truth.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "ibis/core/geometry.h"
#include "ibis/core/readings.h"
#include "ibis/core/sensor_specs.h"
#include "ibis/core/wheel_speeds.h"

namespace ibis::io {
class Node;
}

namespace ibis::control {

enum class Mode { Semiautonomy, Teleoperation, EmergencyStop, Aborted, GoalReached };
enum class Behaviour { GoToGoalAvoid, FollowObstacleLeft, FollowObstacleRight };
const char* toString(Mode m);
const char* toString(Behaviour b);

/// Which environmental sensors the controller currently treats as failed (set by failure detection).
struct SensorHealth {
  bool scanner_failed{false};
  std::vector<bool> rangefinder_failed;  ///< one per rangefinder, robot-file order
  [[nodiscard]] int failedRangefinders() const;
};

/// SensorHealth in fixed-size form, for ControllerOutput (returned every step without allocating).
struct HealthSummary {
  bool scanner_failed{false};
  std::uint64_t rangefinder_failed_bits{0};  ///< bit k set: rangefinder k failed (k < 64)
  int failed_rangefinders{0};                ///< n of alpha(n)
  [[nodiscard]] bool rangefinderFailed(int k) const {
    return k >= 0 && k < 64 && ((rangefinder_failed_bits >> k) & 1u) != 0;
  }
};
[[nodiscard]] inline HealthSummary summarize(const SensorHealth& h) {
  HealthSummary s;
  s.scanner_failed = h.scanner_failed;
  for (std::size_t k = 0; k < h.rangefinder_failed.size() && k < 64; ++k)
    if (h.rangefinder_failed[k]) {
      s.rangefinder_failed_bits |= std::uint64_t{1} << k;
      ++s.failed_rangefinders;
    }
  return s;
}

/// Everything one control step consumes.
struct ControllerInput {
  double t_s{0.0};
  Pose2 X_WB_estimate;       ///< from localisation (GPS/INS), not ground truth
  double speed_mps{0.0};     ///< measured forward speed (odometry)
  Vec2 goal_W{0.0, 0.0};
  const SensorFrame* sensors{nullptr};
  SensorHealth health;
  /// Operator command, used in teleoperation mode.
  WheelSpeeds operator_command;
};

/// Everything one control step produces (logged per step in timeseries.csv).
struct ControllerOutput {
  WheelSpeeds command;                        ///< u_L, u_R (total, after the speed cap)
  std::array<WheelSpeeds, 4> sub_behaviour;   ///< u_Lj, u_Rj, j = 1..4 (before weighting)
  std::array<double, 4> weights{};            ///< c1..c4
  double water_tank_level{0.0};
  Behaviour behaviour{Behaviour::GoToGoalAvoid};
  Mode mode{Mode::Semiautonomy};
  double goal_distance_m{0.0};
  double goal_heading_error_rad{0.0};
  double nearest_obstacle_m{0.0};            ///< nearest obstacle in the path corridor (+inf: none)
  double speed_law_mps{0.0};                  ///< V of sub-behaviour 2 (before the share split)
  double vfh_direction_rad{0.0};              ///< VFH steering direction (body frame)
  bool vfh_blocked{false};                    ///< VFH found no free valley
  HealthSummary health;                       ///< failure flags in force (detected OR forced via input.health)
};

}  // namespace ibis::control
