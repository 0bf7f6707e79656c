#pragma once
/// Sub-behaviour 1: turn toward the goal bearing (docs/study.md#4-the-reconstruction-in-ibis, §10.3). A differential wheel
/// term only: omega = sat(K_psi wrap(bearing - yaw), omega_max), u_L1 = -omega B/2,
/// u_R1 = +omega B/2 (B: effective track). The follow behaviours reuse it with their own
/// direction in place of the goal bearing.
#include "ibis/control/controller.h"
#include "ibis/control/params.h"

namespace ibis::control {

/// Goal bearing relative to the body heading, wrapped to (-pi, pi]; positive: goal to the left.
[[nodiscard]] double goalHeadingError(const Pose2& X_WB, const Vec2& goal_W);

/// omega = sat(K_psi * heading_error, omega_max).
[[nodiscard]] double headingOmega(double heading_error_rad, const HeadingParams& p);

/// Wheel speeds of a pure turn at omega about the body centre: (-omega B/2, +omega B/2).
[[nodiscard]] WheelSpeeds turnWheels(double omega_radps, double track_eff_m);

/// u_L1, u_R1 for the given heading error.
[[nodiscard]] WheelSpeeds goalHeadingWheels(double heading_error_rad, const HeadingParams& p, double track_eff_m);

}  // namespace ibis::control
