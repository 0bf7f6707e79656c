#pragma once
/// The IBIS semiautonomy controller (docs/study.md#3-the-semiautonomy-algorithm-as-published): combines the four sub-behaviours
///   u_i = sum_j c_j u_ij,  i in {L, R}
/// with the weights of the active composite behaviour (weights.h), the WaterTank switching
/// (water_tank.h, wall_follow.h) and the modes.
///
/// Conventions of the sum (all speeds are commanded linear wheel speeds, m/s):
///  - u_1 = (-omega_1 B/2, +omega_1 B/2): turning only, omega_1 = sat(K_psi * target);
///  - u_2 = (1 - sigma) V on both sides (speed.h);
///  - u_3 = sigma V f_3 -+ omega_3 B/2, omega_3 a correction relative to the target (vfh.h);
///  - u_4 = sigma V f_4 - crossed inhibitions (braitenberg.h);
///  B = track_eff_factor * body.track_m. In the open, with nominal weights, sum = (V_cap, V_cap) when
///  the goal is ahead; the turning terms steer at the VFH direction (c3 K3 = K_psi).
/// Each wheel is then limited to +-semiautonomy_speed_max_mps, scaling both wheels together so the
/// turn is kept.
///
/// Modes (checked in this order every step):
///  - EmergencyStop: latched on any bumper contact, in every mode; command 0; with
///    robust.contact_stop also on a stalled drive (a body contact anywhere, e.g. the side);
///  - Aborted: latched when t >= operator_abort_t_s (if set); command 0;
///  - GoalReached: latched when the goal distance <= goal_reach_tolerance_m; command 0;
///  - Teleoperation (requestTeleoperation()): command = input.operator_command;
///  - Semiautonomy (default).
/// Failure detection (failure_detection.h, params.detection) runs first in every step: the flags in
/// force are the detected ones OR those forced through input.health; the sub-behaviours see the
/// detector's filtered frame (out-of-envelope samples dropped) and the weights follow the flags.
/// step() does not allocate after construction (buffers are sized from the robot build).
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "ibis/control/braitenberg.h"
#include "ibis/control/controller.h"
#include "ibis/control/failure_detection.h"
#include "ibis/control/footprint_guard.h"
#include "ibis/control/params.h"
#include "ibis/control/route_guide.h"
#include "ibis/control/sub_behaviour.h"
#include "ibis/control/vfh.h"
#include "ibis/control/wall_follow.h"
#include "ibis/control/water_tank.h"

namespace ibis::control {

class IbisController {
 public:
  /// robot_build: the robot's known body (footprint, track) and sensor layout.
  IbisController(const ControllerParams& params, const SensorSuiteSpec& robot_build);

  IbisController(const IbisController&) = delete;  // the sub-behaviours refer to its members
  IbisController& operator=(const IbisController&) = delete;
  ~IbisController();

  ControllerOutput step(const ControllerInput& input);
  /// Back to the initial state (semiautonomy, empty tank, no VFH history, no latched mode).
  void reset();

  /// Hands control to the operator (e.g. a GPS fault). Ignored in a latched mode.
  void requestTeleoperation(const std::string& reason);
  /// Returns control to the semiautonomy (tank emptied, VFH history cleared). Ignored in a latched mode.
  void requestSemiautonomy();

  [[nodiscard]] Mode mode() const { return mode_; }
  [[nodiscard]] Behaviour behaviour() const { return tank_.behaviour(); }
  [[nodiscard]] const std::string& teleoperationReason() const { return teleop_reason_; }
  [[nodiscard]] const ControllerParams& params() const { return params_; }
  [[nodiscard]] double trackEff() const { return track_eff_m_; }
  [[nodiscard]] const Vfh& vfh() const { return vfh_; }
  [[nodiscard]] const Braitenberg& braitenberg() const { return braitenberg_; }
  /// Obstacle points (body frame) used in the last semiautonomy step.
  [[nodiscard]] const std::vector<Vec2>& obstaclePoints() const { return points_; }
  /// Failure flags used in the last step: detected (params.detection) OR forced by input.health.
  [[nodiscard]] const SensorHealth& health() const { return health_; }
  [[nodiscard]] const FailureDetector& detector() const { return detector_; }
  /// Rangefinder hazards currently remembered (params.braitenberg.memory_*).
  [[nodiscard]] std::size_t rememberedHazards() const { return memory_.size(); }
  /// Scanner points kept for the blind sectors (params.robust.blind_memory_s), in or out of view.
  [[nodiscard]] std::size_t blindSectorPoints() const { return blind_.size(); }
  /// Remembered overhangs (seen, or kept inside the up-tilted rangefinder's minimum range).
  [[nodiscard]] std::size_t rememberedOverhangs() const;
  /// True while a remembered overhang lies in the turning sweep ahead and the robot backs off
  /// (params.robust.overhang_keep).
  [[nodiscard]] bool backingOffOverhang() const { return backing_off_; }
  /// The mission's operating area (world frame), for the route guidance: its routes keep the
  /// whole footprint inside. Without it the route map is the start-goal box grown by a margin.
  void setOperatingArea(const Vec2& min_W, const Vec2& max_W);
  /// The route guidance's map and route (params.robust.route_guidance).
  [[nodiscard]] const RouteGuide& routeGuide() const { return route_; }

 private:
  /// One step's output (step() keeps its command for the stall detection).
  ControllerOutput decide(const ControllerInput& in);
  [[nodiscard]] bool latched() const;
  /// robust.route_guidance: maps this step's obstacle points, points ctx at the route's carrot.
  void guideByRoute(const ControllerInput& in, StepContext& ctx);
  [[nodiscard]] bool bearingClear(double bearing_rad, double goal_distance_m, bool scanner_ok) const;
  /// health_ = detected OR forced; excluded_ = failed OR this sample dropped by the envelope filter.
  void mergeHealth(const SensorHealth& forced);
  /// Adds this step's holes and overhangs to the memory, forgets old or far ones, and appends the
  /// remembered ones (body frame), then this step's convex rangefinder hazards, to points_.
  /// remember_convex: also remember convex obstacles (scanner failed: the rangefinders lose them).
  void rememberHazards(const Pose2& X_WB, double t_s, bool remember_convex);
  /// robust.blind_memory_s: forgets kept scanner points that are old, far or back in view,
  /// appends the others (body frame) to points_, then keeps this step's scanner points.
  void rememberBlindSectors(const Pose2& X_WB, double t_s);
  /// True when the body-frame point lies in the scanner's field of view (and range).
  [[nodiscard]] bool inScannerView(const Vec2& p_B) const;
  /// robust.contact_stop: a wheel commanded at least stall_command_mps turns (encoders) at less
  /// than stall_ratio of its command, for stall_time_s.
  [[nodiscard]] bool driveStalled(const ControllerInput& in);
  /// robust.overhang_keep: an up-tilted unit that saw an overhang near its minimum range and now
  /// sees nothing (or reads below the minimum range) keeps it as a hazard inside that range.
  void keepOverhangsInsideMinRange(const Pose2& X_WB, double t_s, const SensorFrame* frame);
  /// Adds (or refreshes) a remembered hazard at p_W; move: a refreshed one moves to p_W.
  void rememberAt(const Vec2& p_W, double t_s, bool overhang, bool move = false);
  /// robust.overhang_keep: a remembered overhang within the turning sweep ahead of the body.
  [[nodiscard]] bool overhangInSweep(const Pose2& X_WB) const;
  /// Straight back at robust.overhang_backoff_mps (0 with an obstacle close behind).
  [[nodiscard]] WheelSpeeds backOff() const;
  /// The points the footprint guard checks: this step's, and with route guidance every mapped
  /// cell within its reach (in guarded_).
  const std::vector<Vec2>& guardedPoints(const Pose2& X_WB);
  /// robust.recovery_after_s: u, or while a recovery runs the first move safe against guarded_B
  /// (guardedPoints), toward the side of target_rad (body frame) first.
  [[nodiscard]] WheelSpeeds recover(const ControllerInput& in, double target_rad, const WheelSpeeds& u,
                                    const std::vector<Vec2>& guarded_B);
  /// Free distance along bearing in the path corridor (nearest obstacle point ahead within
  /// speed.corridorHalfWidth_m() of the line), up to cap_m: the one corridor test of the
  /// controller (bearingClear, rangefinderTarget, the DistBug leave rule).
  [[nodiscard]] double freeAlong(double bearing_rad, double cap_m) const;
  /// Goal-heading target for the scanner-failed robot: the free direction nearest the goal bearing.
  [[nodiscard]] double rangefinderTarget(double bearing_rad, double goal_distance_m);
  /// Failure detection and the flags in force; returns the frame the sub-behaviours see.
  const SensorFrame* detectFailures(const ControllerInput& in);
  /// Latched modes and teleoperation; true when they decide this step's command.
  bool updateMode(const ControllerInput& in, double goal_distance_m, ControllerOutput& out);
  /// Fills points_ (scanner obstacle beams, remembered and live rangefinder hazards), n_scan_, n_vfh_.
  void perceive(const ControllerInput& in, const SensorFrame* frame, bool scanner_ok);
  /// Side (+1 left, -1 right, 0 none) of the nearest obstacle point beside or ahead of the body;
  /// its clearance to the footprint in *clearance_m when given (inf: none).
  [[nodiscard]] int nearestHazardSide(double* clearance_m = nullptr) const;
  /// The WaterTank's composite behaviour, its weights and the target direction of sub-behaviours 1 and 3.
  void decideBehaviour(const ControllerInput& in, StepContext& ctx, ControllerOutput& out);
  /// u = sum_j c_j u_j, each wheel within the semiautonomy cap (both scaled together).
  [[nodiscard]] WheelSpeeds weightedSum(const ControllerOutput& out) const;

  struct RememberedHazard {
    Vec2 p_W;
    double t_s;
    bool overhang{false};
  };

  ControllerParams params_;
  SensorSuiteSpec build_;
  double track_eff_m_;
  Vfh vfh_;
  Braitenberg braitenberg_;
  WaterTank tank_;
  std::vector<Vec2> points_;
  std::size_t n_scan_{0}, n_vfh_{0};
  std::array<std::unique_ptr<SubBehaviour>, 4> sub_;  ///< slots 1..4 (params.sub_behaviours)
  FailureDetector detector_;
  SensorHealth health_;
  std::vector<bool> excluded_;  ///< rangefinders sub-behaviour 4 skips this step
  std::vector<RememberedHazard> memory_;  ///< fixed capacity (kMemoryCapacity), no allocation per step
  std::vector<RememberedHazard> blind_;   ///< robust.blind_memory_s: kept scanner points (kBlindCapacity)
  std::vector<char> overhang_near_;       ///< per rangefinder: saw an overhang near its minimum range last step
  WheelSpeeds last_command_;              ///< the command of the previous step (stall detection)
  double stall_since_s_{-1.0};            ///< start of the current stall (< 0: none)
  double still_since_s_{-1.0};            ///< robust.recovery_after_s: since when the wheels stand (< 0: moving)
  double recovery_until_s_{-1.0};         ///< ... a recovery runs until then
  bool backing_off_{false};
  RouteGuide route_;  ///< robust.route_guidance: own obstacle map and route
  FootprintGuard guard_;       ///< robust.footprint_guard
  std::vector<Vec2> guarded_;  ///< robust.footprint_guard: the points its sweep is checked against
  Mode mode_{Mode::Semiautonomy};
  std::string teleop_reason_;
  bool has_last_t_{false};
  int deflect_side_{0};  ///< side rangefinderTarget last turned to (+1 left, -1 right, 0 none)
  double last_t_s_{0.0};
};

}  // namespace ibis::control
