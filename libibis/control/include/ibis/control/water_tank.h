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
};

class WaterTank {
 public:
  explicit WaterTank(const WaterTankParams& params) : params_(params) {}

  /// One step; returns the behaviour in force after it.
  Behaviour update(double goal_distance_m, double v_ref_mps, double dt_s, const Situation& s);
  void reset();
  /// Forces a behaviour (empties the tank).
  void setBehaviour(Behaviour b, double goal_distance_m);

  [[nodiscard]] double level() const { return level_; }
  [[nodiscard]] double capacity() const;
  [[nodiscard]] Behaviour behaviour() const { return behaviour_; }
  [[nodiscard]] bool switchedLastStep() const { return switched_; }
  [[nodiscard]] double goalDistanceAtSwitch() const { return e_switch_m_; }

  /// The qualitative selection on overflow in GoToGoalAvoid.
  [[nodiscard]] static Behaviour select(const Situation& s);

 private:
  WaterTankParams params_;
  double level_{0.0};
  Behaviour behaviour_{Behaviour::GoToGoalAvoid};
  bool has_prev_{false};
  double prev_e_m_{0.0};
  double e_switch_m_{0.0};
  bool switched_{false};
};

}  // namespace ibis::control
