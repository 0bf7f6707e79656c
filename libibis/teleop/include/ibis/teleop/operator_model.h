#pragma once
/// Models of the human operator who takes over after a handover to teleoperation.
/// The operator watches the robot (camera, line of sight), so the caller passes the pose the
/// operator sees: ground truth in simulation, not the (possibly corrupted) GPS/INS estimate.
///   stop      stops the robot and waits (zero command);
///   script    replays a teleop::TeleopScript (times are simulation times, as in the runner);
///   drive_on  stops for reaction_delay_s after the handover, then drives to the goal with a
///             proportional heading law at speed_mps and stops within goal_tolerance_m.
/// YAML (`operator:` map of an experiment, strict):
///   operator: {model: drive_on, reaction_delay_s: 5, speed_mps: 0.5}
///   operator: {model: script, teleop_file: drive.csv}
///   operator: {model: stop}
#include <memory>
#include <string>
#include <vector>

#include "ibis/core/wheel_speeds.h"
#include "ibis/teleop/teleop_script.h"
#include "ibis/core/geometry.h"

namespace ibis::io {
class Node;
}

namespace ibis::teleop {

class OperatorModel {
 public:
  virtual ~OperatorModel() = default;
  /// Called once when control is handed over (the operator's reaction starts here). If never
  /// called, the first command() call counts as the handover.
  virtual void startTeleoperation(double t_s) {
    start_t_s_ = t_s;
    started_ = true;
  }
  /// Wheel-speed command at t_s.
  virtual WheelSpeeds command(double t_s, const Pose2& X_WB_seen, const Vec2& goal_W) = 0;
  [[nodiscard]] virtual const char* name() const = 0;
  [[nodiscard]] bool started() const { return started_; }
  [[nodiscard]] double startTime_s() const { return start_t_s_; }

 protected:
  void startIfNeeded(double t_s) {
    if (!started_) startTeleoperation(t_s);
  }

 private:
  double start_t_s_{0.0};
  bool started_{false};
};

class StopOperator final : public OperatorModel {
 public:
  WheelSpeeds command(double t_s, const Pose2& X_WB_seen, const Vec2& goal_W) override;
  [[nodiscard]] const char* name() const override { return "stop"; }
};

class ScriptOperator final : public OperatorModel {
 public:
  explicit ScriptOperator(teleop::TeleopScript script) : script_(std::move(script)) {}
  WheelSpeeds command(double t_s, const Pose2& X_WB_seen, const Vec2& goal_W) override;
  [[nodiscard]] const char* name() const override { return "script"; }
  [[nodiscard]] const teleop::TeleopScript& script() const { return script_; }

 private:
  teleop::TeleopScript script_;
};

struct DriveOnParams {
  double reaction_delay_s{5.0};
  double speed_mps{0.5};
  /// Wheel-speed difference per radian of heading error (right - left = 2 * gain * error),
  /// clamped to +-speed_mps.
  double heading_gain_mps_per_rad{0.5};
  double goal_tolerance_m{0.5};
};

class DriveOnOperator final : public OperatorModel {
 public:
  explicit DriveOnOperator(const DriveOnParams& p);
  /// Zero until startTime_s() + reaction_delay_s; then v = speed * max(0, cos e) and
  /// left/right = v -/+ clamp(gain * e, +-speed), e = heading error to the goal (turns on the spot
  /// when the goal is behind); zero within goal_tolerance_m of the goal.
  WheelSpeeds command(double t_s, const Pose2& X_WB_seen, const Vec2& goal_W) override;
  [[nodiscard]] const char* name() const override { return "drive_on"; }
  [[nodiscard]] const DriveOnParams& params() const { return p_; }

 private:
  DriveOnParams p_;
};

enum class OperatorKind { Stop, Script, DriveOn };

struct OperatorModelSpec {
  OperatorKind kind{OperatorKind::Stop};
  std::string teleop_file;  ///< resolved path (script)
  DriveOnParams drive_on;
};

/// Parses an `operator:` map. Keys by model: all: model; script: teleop_file (required);
/// drive_on: reaction_delay_s, speed_mps, heading_gain_mps_per_rad, goal_tolerance_m (optional).
/// `extra_keys` are tolerated (keys the caller parses itself, e.g. start_mode, abort_t_s).
/// Keys of another model, unknown keys and a missing/unloadable teleop file are ConfigErrors.
[[nodiscard]] OperatorModelSpec parseOperatorModelSpec(const io::Node& node,
                                                       const std::vector<std::string>& extra_keys = {});
/// Builds the model (loads the teleop script for `script`).
[[nodiscard]] std::unique_ptr<OperatorModel> makeOperatorModel(const OperatorModelSpec& spec);

}  // namespace ibis::teleop
