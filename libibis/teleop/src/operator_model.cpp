#include "ibis/teleop/operator_model.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "ibis/core/error.h"
#include "ibis/io/yaml.h"

namespace ibis::teleop {

WheelSpeeds StopOperator::command(double t_s, const Pose2&, const Vec2&) {
  startIfNeeded(t_s);
  return {};
}

WheelSpeeds ScriptOperator::command(double t_s, const Pose2&, const Vec2&) {
  startIfNeeded(t_s);
  return script_.commandAt(t_s);
}

DriveOnOperator::DriveOnOperator(const DriveOnParams& p) : p_(p) {
  IBIS_CHECK(p.reaction_delay_s >= 0.0, "reaction_delay_s must be >= 0");
  IBIS_CHECK(p.speed_mps >= 0.0, "speed_mps must be >= 0");
  IBIS_CHECK(p.heading_gain_mps_per_rad >= 0.0, "heading_gain_mps_per_rad must be >= 0");
}

WheelSpeeds DriveOnOperator::command(double t_s, const Pose2& X_WB_seen, const Vec2& goal_W) {
  startIfNeeded(t_s);
  if (t_s < startTime_s() + p_.reaction_delay_s) return {};  // stopped while taking in the scene
  const Vec2 to_goal = goal_W - X_WB_seen.position();
  if (to_goal.norm() <= p_.goal_tolerance_m) return {};
  const double e = wrapAngle(std::atan2(to_goal.y(), to_goal.x()) - X_WB_seen.yaw_rad);
  const double v = p_.speed_mps * std::max(0.0, std::cos(e));
  const double turn = std::clamp(p_.heading_gain_mps_per_rad * e, -p_.speed_mps, p_.speed_mps);
  return {v - turn, v + turn};
}

OperatorModelSpec parseOperatorModelSpec(const io::Node& n, const std::vector<std::string>& extra_keys) {
  n.expectMap();
  OperatorModelSpec s;
  // Without `model`, a teleop_file means the scripted operator (the runner's older `operator:` form).
  const std::string model =
      n.getChoice("model", n.has("teleop_file") ? "script" : "stop", {"stop", "script", "drive_on"});
  std::vector<std::string> allowed = extra_keys;
  allowed.emplace_back("model");
  if (model == "script") {
    s.kind = OperatorKind::Script;
    allowed.emplace_back("teleop_file");
  } else if (model == "drive_on") {
    s.kind = OperatorKind::DriveOn;
    for (const char* k : {"reaction_delay_s", "speed_mps", "heading_gain_mps_per_rad", "goal_tolerance_m"})
      allowed.emplace_back(k);
  } else {
    s.kind = OperatorKind::Stop;
  }
  n.allowKeys(allowed);
  if (s.kind == OperatorKind::Script) {
    s.teleop_file = n.at("teleop_file").inputFile();
    (void)teleop::TeleopScript::loadFile(s.teleop_file);  // validate now (file:line errors), before any run
  }
  if (s.kind == OperatorKind::DriveOn) {
    DriveOnParams& d = s.drive_on;
    d.reaction_delay_s = n.getDouble("reaction_delay_s", d.reaction_delay_s, 0.0, 1e4);
    d.speed_mps = n.getDouble("speed_mps", d.speed_mps, 0.0, teleop::TeleopScript::kMaxSpeedMps);
    d.heading_gain_mps_per_rad = n.getDouble("heading_gain_mps_per_rad", d.heading_gain_mps_per_rad, 0.0, 100.0);
    d.goal_tolerance_m = n.getDouble("goal_tolerance_m", d.goal_tolerance_m, 0.0, 1e3);
  }
  return s;
}

std::unique_ptr<OperatorModel> makeOperatorModel(const OperatorModelSpec& spec) {
  switch (spec.kind) {
    case OperatorKind::Stop: return std::make_unique<StopOperator>();
    case OperatorKind::Script:
      return std::make_unique<ScriptOperator>(teleop::TeleopScript::loadFile(spec.teleop_file));
    case OperatorKind::DriveOn: return std::make_unique<DriveOnOperator>(spec.drive_on);
  }
  return std::make_unique<StopOperator>();
}

}  // namespace ibis::teleop
