#include "ibis/control/controller.h"

namespace ibis::control {

const char* toString(Mode m) {
  switch (m) {
    case Mode::Semiautonomy: return "semiautonomy";
    case Mode::Teleoperation: return "teleoperation";
    case Mode::EmergencyStop: return "emergency_stop";
    case Mode::Aborted: return "aborted";
    case Mode::GoalReached: return "goal_reached";
  }
  return "?";
}

const char* toString(Behaviour b) {
  switch (b) {
    case Behaviour::GoToGoalAvoid: return "go_to_goal_avoid";
    case Behaviour::FollowObstacleLeft: return "follow_obstacle_left";
    case Behaviour::FollowObstacleRight: return "follow_obstacle_right";
  }
  return "?";
}

int SensorHealth::failedRangefinders() const {
  int n = 0;
  for (bool f : rangefinder_failed) n += f ? 1 : 0;
  return n;
}

}  // namespace ibis::control
