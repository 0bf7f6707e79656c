#pragma once
/// Gains of the IBIS semiautonomy controller (experiments/controllers/*.yaml). The in-class
/// defaults are the documented default choice (experiments/controllers/ibis_default.yaml holds
/// the same values). The paper (docs/study.md#3-the-semiautonomy-algorithm-as-published) gives only the weights c_j and alpha(n); every other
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

/// Credibility coefficient alpha(n) of the rangefinders (docs/study.md#46-weights-and-the-credibility-coefficient-αn), n = failed rangefinders.
struct AlphaLaw {
  enum class Kind {
    Power,   ///< "power": 1 - (0.13 n)^0.88 (docs/study.md#46-weights-and-the-credibility-coefficient-αn form A, the default)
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
  /// Saturation of omega. 1 rad/s (was 0.8): turns back toward the goal quickly enough after a
  /// swerve to meet the next obstacle from the goal line; a skid-steer IBIS turns this in place.
  double omega_max_radps{1.0};
};

/// Sub-behaviour 2: common speed V(goal distance, nearest obstacle distance).
struct SpeedParams {
  double goal_slowdown_distance_m{3.0};      ///< V ramps down linearly inside this goal distance
  /// The goal ramp's floor: V's goal factor is at least this (0: the study, down to 0 at the goal).
  /// The linear ramp makes the last metres an exponential crawl (goal distance e shrinks at
  /// V(e) proportional to e), which near walls, where the proximity factor slows the robot too,
  /// outlasts the time limit 0.5 m from the goal.
  double goal_speed_factor_min{0.0};
  double obstacle_stop_distance_m{1.2};      ///< V = 0 when the nearest obstacle ahead is this close (from body origin)
  /// V ramps down inside this distance. 8 m (was 6): the robot starts braking for an obstacle on
  /// its path while the VFH (d_max 6 m) has not yet swerved, so it arrives slow.
  double obstacle_slowdown_distance_m{8.0};
  double corridor_half_width_m{0.75};        ///< path corridor: robot half width 0.425 + margin
  /// The path corridor's half-width while the scanner is failed (0: corridor_half_width_m, the
  /// study): the rangefinders' few rays see little of what lies beside the way, so a narrow
  /// corridor tuned for the scan lets the robot graze what they miss.
  double corridor_half_width_no_scanner_m{0.0};
  [[nodiscard]] double corridorHalfWidth_m(bool scanner_ok) const {
    return scanner_ok || !(corridor_half_width_no_scanner_m > 0.0) ? corridor_half_width_m : corridor_half_width_no_scanner_m;
  }
  /// Share sigma of the forward speed carried by the avoidance sub-behaviours 3 and 4
  /// (u_2 = (1 - sigma) V, forward parts of u_3, u_4 = sigma V f_j). With c3* + c4* = 1 the
  /// nominal sum is V; a scanner failure drops the open-field speed to (1 - sigma + c4 sigma) V
  /// = 0.64 V for sigma = 0.6, the -37 % of the study's Sim 3 vmax.
  double avoid_speed_share{0.6};
  /// "Distance to the nearest obstacle" also counts obstacles beside the path: the clearance c
  /// from the robot's footprint (its body, from the robot file) to the nearest obstacle point ahead of the body centre
  /// (scanner obstacle beams and remembered holes/overhangs; live rangefinder echoes slow through f_4)
  /// scales V by m + (1 - m) clip(c / proximity_slowdown_m, 0, 1), m = proximity_speed_min, so
  /// the robot slows while it threads past obstacles but never stops beside one.
  /// 4 m / 0.3: passing obstacles a metre or two away the robot drives at about 0.5-0.8 m/s and
  /// regains the 1.4 m/s cap only in the open (the study's Sim 1: "the closer the obstacles, the
  /// more it slows", vmax / mean = 1.85).
  double proximity_slowdown_m{4.0};
  double proximity_speed_min{0.3};
  /// In a passage, obstacle points beside the body (along its length) on both sides, each within
  /// this of its side: the proximity factor is left out (the walls beside cannot be met by driving
  /// on; the path corridor's term still brakes for what is ahead, the footprint guard for the
  /// turns). Along a 1.6-1.9 m corridor the proximity factor alone held the robot at 0.4 of its
  /// cap. 0: off (the study).
  double passage_side_gap_m{0.0};
};

/// Sub-behaviour 3: modified VFH+ on the raw scanner beams (docs/study.md#44-sub-behaviour-3-modified-vfh-on-the-101-beams).
struct VfhParams {
  double sector_width_rad{deg2rad(5.0)};
  double span_rad{deg2rad(90.0)};      ///< histogram covers body directions [-span, +span]
  /// r_rs = robot_radius + safety = 0.8 m (was 0.77 + 0.3): between the half width 0.425 m
  /// (passing beside) and the half-diagonal 0.77 m (turning): with the half-diagonal plus 0.3 m
  /// every 2-2.5 m gap of the paper scenario closed and the robot went round everything.
  double robot_radius_m{0.6};
  double safety_distance_m{0.2};
  double threshold_low{1.0};           ///< binary histogram hysteresis: free below
  double threshold_high{2.0};          ///< blocked above; in between: previous state
  double a{1.0};                       ///< magnitude m = a - b d^2 (clipped >= 0)
  double b{1.0 / 36.0};                ///< a - b d_max^2 = 0
  /// Beams farther than this are ignored. 6 m (was 8): reacts to the next obstacle, not to the
  /// one after it (obstacles ~5 m apart), so the robot swerves late and close, as reactive VFH+.
  double d_max_m{6.0};
  /// s_max: valleys wider than this are wide; the candidate sits s_max/2 inside the border.
  /// 15 deg (was 40): a 20 deg offset put the robot 2-3 m off every obstacle seen at 6-8 m.
  double wide_valley_rad{deg2rad(15.0)};
  double mu1{5.0}, mu2{2.0}, mu3{2.0};    ///< cost weights: target, heading, previous (mu1 > mu2 + mu3)
  double ground_tolerance_m{0.5};      ///< beam is an obstacle when shorter than ground range - tol
  double density_stop{6.0};            ///< h_m: polar density ahead that stops the VFH speed
  double narrow_speed_factor{0.5};     ///< speed factor in a narrow valley
  /// omega_3 = K3 wrap(direction - target); K3 = K_psi / c3* so that c1 u_1 + c3 u_3 steers at
  /// the VFH direction with gain K_psi.
  double heading_gain_per_s{1.0 / 0.6};
  double omega_max_radps{1.0 / 0.6};  ///< heading.omega_max_radps / c3*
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
  /// Wheel speed scale of the crossed inhibition. 1.5 m/s (was 2): side units passing an obstacle
  /// 1 m away no longer throw the robot off its course.
  double turn_speed_mps{1.5};
  std::vector<BraitenbergSensorWeights> sensors;  ///< optional overrides by rangefinder name
  /// Short-term memory of rangefinder hazards (world frame, from the pose estimate): a hole is
  /// seen only while a unit's ground spot lies in it and an overhang only right in front, so
  /// without memory the robot would forget them before it gets there (convex obstacles stay in
  /// view as they come closer and are not remembered). Remembered hazards join
  /// the obstacle points (speed, VFH histogram, WaterTank, follow). 0 s disables the memory.
  double memory_time_s{20.0};
  double memory_range_m{8.0};   ///< forget hazards farther than this from the robot
  double memory_merge_m{0.25};  ///< a new hazard this close to a remembered one refreshes it
};

/// WaterTank behaviour switching (docs/study.md#47-watertank-and-the-follow-behaviours).
struct WaterTankParams {
  bool enabled{true};
  double capacity_m{3.0};                ///< overflow level (the tank holds metres of lost progress)
  double k_exp{0.5};                     ///< expected progress = k_exp * v_ref * dt
  double leak_mps{0.1};
  double follow_capacity_factor{2.0};    ///< capacity multiplier while following an obstacle
  double leave_progress_m{0.5};          ///< leave follow when e < e_at_switch - this and the goal is clear
  /// "Obstacle ahead": nearest corridor obstacle closer than this. 5 m (was 3): facing a wall the
  /// robot stalls ~3-4 m short of it (speed law, VFH all blocked), which must still count as ahead.
  double front_blocked_distance_m{5.0};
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
  /// Obstacle ahead closer than this: turn away from it. 4.5 m (was 2.5), for the same reason as
  /// water_tank.front_blocked_distance_m: a follow behaviour must turn off a wall it stalled before.
  double front_turn_distance_m{4.5};
  double front_turn_angle_rad{deg2rad(60.0)};
  double search_angle_rad{deg2rad(30.0)}; ///< obstacle lost: arc toward its side
  double look_ahead_m{3.0};               ///< side window along x_B
  double look_behind_m{1.0};
  /// Own weight set: the follow direction replaces the goal bearing as the target of
  /// sub-behaviours 1 and 3; a lower c2 drives more slowly beside the obstacle.
  WeightSet weights{1.0, 0.7, 0.6, 0.4};
};

/// Failure detection of the environment sensors (docs/study.md#48-failure-detection; control/failure_detection.h).
struct DetectionParams {
  bool enabled{true};                     ///< false: only externally forced health flags count
  double sentinel_m{0.01};                ///< the interface's failure flag in the data path (type 1)
  double sentinel_tolerance_m{1e-6};
  double scanner_sentinel_fraction{0.5};  ///< scanner failed when at least this fraction of beams reads the sentinel
  double silence_timeout_periods{5.0};    ///< failed after this many sensor periods without a sample ...
  double silence_margin_s{0.02};          ///< ... plus this margin
  double startup_timeout_s{0.0};          ///< a sensor that never reported is failed after this (0: never)
  int latch_after_out_of_envelope{0};     ///< consecutive out-of-envelope samples that flag a sensor (0: never)
  int recovery_valid_samples{0};          ///< consecutive valid samples that clear a failure (0: never, the study)
};

/// Parameters of the candidate readings of the study's unpublished laws (docs/readings.md), used
/// only by the variants of control/src/sub_behaviours_readings.cpp. Written back by toYaml only
/// when they differ from these defaults (older controller files and provenance stay as they were).
struct ReadingParams {
  /// Speed variants failure_cap / failure_cap_rf: V is multiplied by this while a failure is
  /// detected. 0.5 ("half speed") is a round a-priori figure, not fitted to any simulation.
  double failure_speed_factor{0.5};
  /// Braitenberg variant failed_max_proximity: the proximity a failed rangefinder is read as.
  double failed_proximity{1.0};
};

/// Route guidance (RobustParams::route_guidance; control/route_guide.h).
struct RouteParams {
  double resolution_m{0.1};  ///< grid cell size
  double radius_m{0.75};     ///< obstacles are grown by this disc before planning
  double margin_m{8.0};      ///< the grid covers the start-goal box grown by this
  double lookahead_m{2.0};   ///< the carrot lies this far along the route
  double replan_s{1.0};      ///< a new route at least this often (sooner when the route is blocked)
};

/// Options beyond the study (docs/worlds.md#the-robust-controller), each off by default: with
/// the defaults the controller is the study's, bit for bit (the paper experiments do not change).
/// experiments/controllers/robust.yaml switches them on.
struct RobustParams {
  /// Obstacle memory for the scanner's blind sectors: scanner obstacle points within
  /// blind_memory_range_m are kept in the world frame (from the pose estimate); once they leave
  /// the scanner's field of view (beside the robot, between its +-50 deg and the side
  /// rangefinders) they still join the obstacle points (speed, VFH, WaterTank, follow) for this
  /// long. Points back in the field of view are dropped: the live scan speaks for them. 0: off.
  double blind_memory_s{0.0};
  double blind_memory_range_m{3.0};   ///< only points this close to the robot are kept
  double blind_memory_merge_m{0.15};  ///< a point this close to a kept one refreshes it
  /// Body contact anywhere as a bumper event: the drive is stalled (a wheel commanded at least
  /// stall_command_mps turns at less than stall_ratio of its command, by the wheel encoders)
  /// for stall_time_s -> emergency stop, as a bumper contact. The bumpers cover only the front
  /// and rear faces; a side contact blocks the body but trips no bumper. Off: the study.
  bool contact_stop{false};
  double stall_time_s{0.5};
  double stall_ratio{0.2};
  double stall_command_mps{0.2};
  /// Leaving a follow behaviour: "study" (goal distance below the distance at the switch by
  /// water_tank.leave_progress_m, goal bearing clear) or "best_distance" (DistBug: the free
  /// distance F toward the goal would bring the robot closer than the best goal distance since
  /// the follow began: e - F < e_best - leave_progress_m).
  std::string follow_leave{"study"};
  /// The up-tilted rangefinder inside its minimum range: an overhang seen within
  /// overhang_keep_band_m of the minimum range and then lost (no echo, or an echo below the
  /// minimum range) is inside it: it is kept as a hazard (world frame, braitenberg.memory_time_s)
  /// and, while a kept overhang lies within the body's turning sweep (half-diagonal +
  /// overhang_sweep_margin_m) ahead, the robot does not turn: it backs straight off at
  /// overhang_backoff_mps. Off: the study (the overhang is forgotten under the minimum range).
  bool overhang_keep{false};
  double overhang_keep_band_m{0.5};
  double overhang_sweep_margin_m{0.15};
  double overhang_backoff_mps{0.3};
  /// A WaterTank overflow in goal-seeking with nothing in the path corridor ahead is a deadlock
  /// (the goal heading and the avoidance cancel, e.g. the goal behind a ditch beside the robot):
  /// the study stays in goal-seeking (nothing ahead to follow). With the option, an obstacle
  /// point within deadlock_clearance_m of the footprint is followed, on its own side.
  bool deadlock_follow{false};
  double deadlock_clearance_m{2.0};
  /// Route guidance (control/route_guide.h): sub-behaviour 1 and the WaterTank steer for a point
  /// on the shortest route over the controller's own obstacle map (MRPT occupancy grid and
  /// wavefront planner) instead of straight for the goal. Off: the study.
  bool route_guidance{false};
  RouteParams route;
  /// Footprint guard: the weighted sum is checked before it is sent. The body (grown by
  /// footprint_guard_margin_m) is swept along the commanded arc for the time it needs to stop
  /// (v / footprint_guard_decel_mps2 + footprint_guard_latency_s, at least that latency) against
  /// every perceived obstacle point; a command that would touch one is replaced by the nearest
  /// safe share of its speed and turn, a creep ahead, a backward share, or a stop
  /// (control/footprint_guard.h). Off: the study.
  bool footprint_guard{false};
  double footprint_guard_margin_m{0.1};
  double footprint_guard_decel_mps2{1.0};
  double footprint_guard_latency_s{0.5};
  /// When no forward (or standing) share of the command is safe, the guard creeps straight ahead
  /// at this speed if that is safe, before it tries the backward shares; 0: no creep.
  double footprint_guard_creep_mps{0.0};
  /// Recovery, as a navigation stack's recovery behaviours: when the robot has not moved (both
  /// wheel encoders below 0.05 m/s) for recovery_after_s in semiautonomy, whatever holds it (the
  /// goal heading and the VFH turning opposite ways and cancelling, the guard allowing only a
  /// creep of a turn, the Braitenberg map braking into a wall behind), it drives for
  /// recovery_hold_s the first safe move (by the footprint guard's sweep) of a fixed list at
  /// recovery_speed_mps: pivot forward toward the target, turn on the spot toward it, straight
  /// ahead, back while turning toward it, straight back, then the same away from it; nothing
  /// safe: a stop. The target is sub-behaviour 1's (the route's carrot with route guidance).
  /// 0: off (the study).
  double recovery_after_s{0.0};
  double recovery_hold_s{2.0};
  double recovery_speed_mps{0.3};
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
  DetectionParams detection;
  /// The registered variant in each sub-behaviour slot (goal_heading, speed, vfh, braitenberg;
  /// control/sub_behaviour.h): "study" is the documented reconstruction.
  std::array<std::string, 4> sub_behaviours{{"study", "study", "study", "study"}};
  ReadingParams readings;
  RobustParams robust;
};

/// Parses and validates a controller map (unknown keys, out-of-range values -> ConfigError).
/// Absent keys keep the in-class defaults, or those of `base` (overrides on a controller file).
[[nodiscard]] ControllerParams parseControllerParams(const io::Node& node);
[[nodiscard]] ControllerParams parseControllerParams(const io::Node& node, const ControllerParams& base);
[[nodiscard]] ControllerParams loadControllerParams(const std::string& path);
/// Every parameter as YAML text that parseControllerParams reads back bit for bit (provenance,
/// calibration output); with docs, each key's doc line as a comment and the file's header
/// (`ibis defaults controller`, experiments/controllers/ibis_default.yaml).
[[nodiscard]] std::string toYaml(const ControllerParams& p, bool docs = false);
/// The controller parameters' reference (docs/parameters.md).
[[nodiscard]] std::string controllerMarkdown();

}  // namespace ibis::control
