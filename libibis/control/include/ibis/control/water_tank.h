#pragma once
/// WaterTank behaviour switching (docs/study.md#47-watertank-and-the-follow-behaviours). Each step
///   progress = e_{k-1} - e_k,  expected = k_exp v_ref dt,
///   W = max(0, W + max(0, expected - progress) - leak dt)
/// (v_ref: the speed the robot would drive with no obstacle, V_cap g(e)). While following an
/// obstacle the progress is the distance driven, |speed| dt, instead: following has to lead away
/// from the goal for a while (out of a U-shaped trap), so it counts as ineffective only when the
/// robot stops making headway along the obstacle. The tank fills while
/// the active behaviour makes too little progress toward the goal and overflows at its capacity
/// (capacity * follow_capacity_factor while following an obstacle). On overflow:
///  - in GoToGoalAvoid, the qualitative situation picks the next behaviour: obstacle ahead and
///    goal ahead-right (bearing <= 0) -> FollowObstacleLeft (keep the obstacle on the robot's
///    left, pass it on the right); obstacle ahead and goal to the left -> FollowObstacleRight;
///    otherwise stay in GoToGoalAvoid;
///  - in a follow behaviour (following is not paying off either) -> back to GoToGoalAvoid.
/// Bug-style leave condition of a follow behaviour: goal bearing clear and goal distance smaller
/// than at the switch by leave_progress_m -> GoToGoalAvoid. The tank is emptied on every switch
/// and on every overflow.
/// Leave rule LeaveRule::BestDistance (robust.follow_leave: best_distance, DistBug): goal bearing
/// clear and e - F < e_best - leave_progress_m, F the free distance toward the goal
/// (Situation::goal_free_m), e_best the smallest goal distance since the follow began; so the
/// robot hands back as soon as the free way toward the goal would take it closer than it has
/// been, even from farther away than at the switch (and never into a trap it has been in: there
/// the free distance stops at the wall it met).
#include "ibis/control/controller.h"
#include "ibis/control/params.h"

namespace ibis::control {

/// What the behaviour selection looks at.
struct Situation {
  bool obstacle_ahead{false};
  double goal_bearing_rad{0.0};  ///< body frame, positive left
  bool goal_bearing_clear{false};
  double speed_mps{0.0};  ///< measured forward speed (the follow behaviours' progress)
  /// Side of the nearest obstacle when known (+1 left, -1 right); 0: choose the side from the goal bearing.
  int obstacle_side{0};
  /// Free distance along the goal bearing (path corridor; capped at the goal distance and the
  /// checked reach). Only read by LeaveRule::BestDistance.
  double goal_free_m{0.0};
};

enum class LeaveRule { Study, BestDistance };

class WaterTank {
 public:
  explicit WaterTank(const WaterTankParams& params, LeaveRule rule = LeaveRule::Study)
      : params_(params), rule_(rule) {}

  /// One step; returns the behaviour in force after it.
  Behaviour update(double goal_distance_m, double v_ref_mps, double dt_s, const Situation& s);
  void reset();
  /// The goal distance it is fed changed its reference by d (a new route: control/route_guide.h):
  /// the distances it remembers move with it, so that only progress counts.
  void shiftDistance(double d_m);
  /// Forces a behaviour (empties the tank).
  void setBehaviour(Behaviour b, double goal_distance_m);

  [[nodiscard]] double level() const { return level_; }
  [[nodiscard]] double capacity() const;
  [[nodiscard]] Behaviour behaviour() const { return behaviour_; }
  [[nodiscard]] bool switchedLastStep() const { return switched_; }
  [[nodiscard]] double goalDistanceAtSwitch() const { return e_switch_m_; }
  /// Smallest goal distance since the last switch.
  [[nodiscard]] double bestGoalDistance() const { return e_best_m_; }

  /// The qualitative selection on overflow in GoToGoalAvoid.
  [[nodiscard]] static Behaviour select(const Situation& s);

 private:
  /// The follow behaviour's leave condition of this step (rule_).
  [[nodiscard]] bool leaveFollow(double e_m, const Situation& s) const;

  WaterTankParams params_;
  LeaveRule rule_{LeaveRule::Study};
  double level_{0.0};
  Behaviour behaviour_{Behaviour::GoToGoalAvoid};
  bool has_prev_{false};
  double prev_e_m_{0.0};
  double e_switch_m_{0.0};
  double e_best_m_{0.0};
  bool switched_{false};
};

}  // namespace ibis::control
