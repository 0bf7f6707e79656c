#pragma once
/// A scripted operator for teleoperation: a time-stamped CSV file
///   t_s,left_mps,right_mps
///   0.0,0.5,0.5
///   4.0,0.3,0.6
/// Rows sorted by time (non-decreasing), speeds |u| <= 3 m/s (above the platform's 2.78 m/s is a
/// typo, not a command). Blank lines and lines starting with '#' are skipped. The command is
/// piecewise constant: at time t, the last row with t_s <= t (zero before the first row).
#include <string>
#include <vector>

#include "ibis/core/wheel_speeds.h"
#include "ibis/core/error.h"

namespace ibis::teleop {

class TeleopScript {
 public:
  static constexpr double kMaxSpeedMps = 3.0;

  /// ConfigError "file:line: column: message" on any bad header, number or order.
  [[nodiscard]] static TeleopScript loadFile(const std::string& path);
  [[nodiscard]] static TeleopScript parseString(const std::string& text, const std::string& name);

  /// O(log n).
  [[nodiscard]] WheelSpeeds commandAt(double t_s) const;
  [[nodiscard]] std::size_t size() const { return t_s_.size(); }
  /// Time of the last command (0 for an empty script).
  [[nodiscard]] double lastTime_s() const { return t_s_.empty() ? 0.0 : t_s_.back(); }
  [[nodiscard]] const std::string& source() const { return source_; }

 private:
  std::string source_;
  std::vector<double> t_s_;
  std::vector<WheelSpeeds> cmd_;
};

}  // namespace ibis::teleop
