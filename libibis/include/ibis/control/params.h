#pragma once
/// Gains of the IBIS semiautonomy controller (experiments/controllers/*.yaml). The in-class
/// defaults are the documented default choice (experiments/controllers/ibis_default.yaml holds
/// the same values). The paper (paper.md §3) gives only the weights c_j and alpha(n); every other
/// gain is a reimplementation choice, grouped by the sub-behaviour that uses it.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "ibis/core/error.h"
#include "ibis/core/geometry.h"

namespace ibis::io {
class Node;
}

namespace ibis::control {

/// Credibility coefficient alpha(n) of the rangefinders (paper.md §4), n = failed rangefinders.
struct AlphaLaw {
  enum class Kind {
    Power,   ///< "power": 1 - (0.13 n)^0.88 (paper.md §4.3 form A, the default)
    Linear,  ///< "linear": 1 - 0.13 n / 0.88 (form C)
    PowerN,  ///< "power_n": 1 - 0.13 n^0.88 (form B)
    Table    ///< "table": explicit alpha(0..7); n > 7 gives 0
  };
  Kind kind{Kind::Power};
  std::array<double, 8> table{{1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0}};
};
const char* toString(AlphaLaw::Kind k);

/// Nominal weights c1..c4 of one composite behaviour (before failure handling).
struct WeightSet {
  double c1{1.0};  ///< goal heading
  double c2{1.0};  ///< speed
  double c3{0.6};  ///< VFH (scanner); 0 when the scanner has failed
  double c4{0.4};  ///< Braitenberg (rangefinders); times alpha(n)
};

/// Sub-behaviour 1: turn toward the goal bearing (also the follow behaviours' direction).
struct HeadingParams {
  double gain_per_s{1.0};        ///< K_psi: omega = K_psi * heading error
  double omega_max_radps{0.8};   ///< saturation of omega
};

/// Sub-behaviour 2: common speed V(goal distance, nearest obstacle distance).
struct SpeedParams {
  double goal_slowdown_distance_m{3.0};      ///< V ramps down linearly inside this goal distance
  double obstacle_stop_distance_m{1.2};      ///< V = 0 when the nearest obstacle ahead is this close (from body origin)
  double obstacle_slowdown_distance_m{6.0};  ///< V ramps down inside this distance
  double corridor_half_width_m{0.75};        ///< path corridor: robot half width 0.425 + margin
  /// Share sigma of the forward speed carried by the avoidance sub-behaviours 3 and 4
  /// (u_2 = (1 - sigma) V, forward parts of u_3, u_4 = sigma V f_j). With c3* + c4* = 1 the
  /// nominal sum is V; a scanner failure drops the open-field speed to (1 - sigma + c4 sigma) V
  /// = 0.64 V for sigma = 0.6, the -37 % of the study's Sim 3 vmax.
  double avoid_speed_share{0.6};
};

/// Sub-behaviour 3: modified VFH+ on the raw scanner beams (paper.md §10.2-10.3).
struct VfhParams {
  double sector_width_rad{deg2rad(5.0)};
  double span_rad{deg2rad(90.0)};      ///< histogram covers body directions [-span, +span]
  double robot_radius_m{0.77};         ///< half-diagonal of the 1.3 x 0.85 m footprint
  double safety_distance_m{0.3};       ///< r_rs = robot_radius + safety
  double threshold_low{1.0};           ///< binary histogram hysteresis: free below
  double threshold_high{2.0};          ///< blocked above; in between: previous state
  double a{1.0};                       ///< magnitude m = a - b d^2 (clipped >= 0)
  double b{1.0 / 64.0};
  double d_max_m{8.0};                 ///< beams farther than this are ignored
  double wide_valley_rad{deg2rad(40.0)};  ///< s_max: valleys wider than this are wide
  double mu1{5.0}, mu2{2.0}, mu3{2.0};    ///< cost weights: target, heading, previous (mu1 > mu2 + mu3)
  double ground_tolerance_m{0.5};      ///< beam is an obstacle when shorter than ground range - tol
  double density_stop{6.0};            ///< h_m: polar density ahead that stops the VFH speed
  double narrow_speed_factor{0.5};     ///< speed factor in a narrow valley
  /// omega_3 = K3 wrap(direction - target); K3 = K_psi / c3* so that c1 u_1 + c3 u_3 steers at
  /// the VFH direction with gain K_psi.
  double heading_gain_per_s{1.0 / 0.6};
  double omega_max_radps{0.8 / 0.6};
};

/// Per-sensor Braitenberg weights (override of the yaw-derived default).
struct BraitenbergSensorWeights {
  std::string name;
  double slow{0.0};   ///< common forward inhibition
  double left{0.0};   ///< inhibition of the left wheels
  double right{0.0};  ///< inhibition of the right wheels
  Where where;        ///< for errors (sensor not on the robot)
};

/// Sub-behaviour 4: Braitenberg 3b (crossed inhibition) map from the rangefinders.
struct BraitenbergParams {
  double ground_tolerance_m{0.4};           ///< |reading - expected ground range| within this: ground
  double overhang_clearance_height_m{1.05};  ///< robot height 0.95 + margin 0.1
  double proximity_near_m{0.5};             ///< proximity 1 at this horizontal distance
  double proximity_far_m{4.0};              ///< proximity 0 beyond this
  double hole_proximity{0.8};               ///< proximity of a detected hole (seen at the ground range)
  double slow_gain{1.0};                    ///< default slow weight = slow_gain * max(0, cos yaw)
  double turn_gain{1.5};                    ///< default crossed weight = turn_gain * max(0, -/+ sin yaw) * max(cos yaw, side_weight)
  double side_weight{0.3};
  double centre_bias{0.6};                  ///< centre sensors also inhibit the left wheels (turn left on ties)
  double turn_speed_mps{2.0};               ///< wheel speed scale of the crossed inhibition
  std::vector<BraitenbergSensorWeights> sensors;  ///< optional overrides by rangefinder name
};

/// WaterTank behaviour switching (paper.md §3.6).
struct WaterTankParams {
  bool enabled{true};
  double capacity_m{3.0};                ///< overflow level (the tank holds metres of lost progress)
  double k_exp{0.5};                     ///< expected progress = k_exp * v_ref * dt
  double leak_mps{0.1};
  double follow_capacity_factor{2.0};    ///< capacity multiplier while following an obstacle
  double leave_progress_m{0.5};          ///< leave follow when e < e_at_switch - this and the goal is clear
  double front_blocked_distance_m{3.0};  ///< "obstacle ahead": nearest corridor obstacle closer than this
  double leave_max_bearing_rad{deg2rad(90.0)};  ///< goal bearing must be within this to be judged clear
  /// Same with the scanner failed: only the front rangefinders (+-25 deg) look there.
  double leave_max_bearing_no_scanner_rad{deg2rad(30.0)};
  double clear_check_distance_m{5.0};    ///< corridor toward the goal checked up to this distance
};

/// Follow-obstacle behaviours (wall following at a set lateral distance).
struct FollowParams {
  double distance_set_m{1.3};             ///< lateral distance from the body axis to the obstacle
  double gain_rad_per_m{0.6};
  double max_angle_rad{deg2rad(45.0)};
  double front_turn_distance_m{2.5};      ///< obstacle ahead closer than this: turn away from it
  double front_turn_angle_rad{deg2rad(60.0)};
  double search_angle_rad{deg2rad(30.0)}; ///< obstacle lost: arc toward its side
  double look_ahead_m{3.0};               ///< side window along x_B
  double look_behind_m{1.0};
  /// Own weight set: the follow direction replaces the goal bearing as the target of
  /// sub-behaviours 1 and 3; a lower c2 drives more slowly beside the obstacle.
  WeightSet weights{1.0, 0.7, 0.6, 0.4};
};

struct ControllerParams {
  double control_rate_hz{20.0};
  double semiautonomy_speed_max_mps{1.4};  ///< cap on each wheel command in semiautonomy
  double goal_reach_tolerance_m{0.5};      ///< paper: e <= 0.5 m
  double track_eff_factor{1.4};            ///< effective (slip-corrected) track / geometric track
  std::optional<double> operator_abort_t_s;  ///< operator aborts at this time (none by default)
  HeadingParams heading;
  SpeedParams speed;
  VfhParams vfh;
  BraitenbergParams braitenberg;
  WeightSet weights;  ///< go to goal and avoid obstacles: (1, 1, 0.6, 0.4)
  AlphaLaw alpha;
  WaterTankParams water_tank;
  FollowParams follow;
};

/// Parses and validates a controller map (unknown keys, out-of-range values -> ConfigError).
/// Absent keys keep the in-class defaults.
[[nodiscard]] ControllerParams parseControllerParams(const io::Node& node);
[[nodiscard]] ControllerParams loadControllerParams(const std::string& path);
/// Every parameter as YAML text that parseControllerParams reads back (provenance).
[[nodiscard]] std::string toYaml(const ControllerParams& p);

}  // namespace ibis::control
