#include "ibis/robot/platform.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "ibis/core/error.h"

namespace ibis::robot {
namespace {

// sin(x)/x, with its series near 0 (the chord of a nearly straight arc).
double sinc(double x) {
  if (std::abs(x) < 1e-4) {
    const double x2 = x * x;
    return 1.0 - x2 / 6.0 + x2 * x2 / 120.0;
  }
  return std::sin(x) / x;
}

// Moves a pose along a circular arc of length d_m that turns by dyaw_rad. The chord from start to
// end has length d*sinc(dyaw/2) and points at the mid-arc heading: exact for any dyaw, and a
// straight line in the limit dyaw -> 0 without a branch.
void integrateArc(Pose2& X, double d_m, double dyaw_rad) {
  const double chord = d_m * sinc(0.5 * dyaw_rad);
  const double mid = X.yaw_rad + 0.5 * dyaw_rad;
  X.x_m += chord * std::cos(mid);
  X.y_m += chord * std::sin(mid);
  X.yaw_rad = wrapAngle(X.yaw_rad + dyaw_rad);
}

// One wheel side: saturate the command, follow it with the first-order lag, then bound the change.
double wheelUpdate(double v, double cmd, double a_lag, double dv_max, double v_max) {
  const double u = std::clamp(cmd, -v_max, v_max);
  const double target = v + a_lag * (u - v);
  return v + std::clamp(target - v, -dv_max, dv_max);
}

}  // namespace

SkidSteerPlatform::SkidSteerPlatform(const PlatformParams& params, const Pose2& X_WB0) : params_(params) {
  IBIS_CHECK(params.body.track_m > 0.0, "track_m must be > 0");
  IBIS_CHECK(params.wheel_speed_max_mps > 0.0, "wheel_speed_max_mps must be > 0");
  IBIS_CHECK(params.wheel_accel_max_mps2 > 0.0, "wheel_accel_max_mps2 must be > 0");
  IBIS_CHECK(params.wheel_lag_tau_s >= 0.0, "wheel_lag_tau_s must be >= 0");
  IBIS_CHECK(params.slip_track_factor >= 1.0, "slip_track_factor must be >= 1");
  state_.X_WB = X_WB0;
}

void SkidSteerPlatform::step(const WheelSpeeds& cmd, double dt_s) {
  IBIS_CHECK(dt_s > 0.0, "dt_s must be > 0, got " + std::to_string(dt_s));
  const PlatformParams& p = params_;
  PlatformState& s = state_;

  // Exact discretisation of dv/dt = (u - v)/tau over a step with u held constant.
  const double a_lag = p.wheel_lag_tau_s > 0.0 ? 1.0 - std::exp(-dt_s / p.wheel_lag_tau_s) : 1.0;
  const double dv_max = p.wheel_accel_max_mps2 * dt_s;
  const double v_old = s.v_mps;
  s.left_wheel_mps = wheelUpdate(s.left_wheel_mps, cmd.left_mps, a_lag, dv_max, p.wheel_speed_max_mps);
  s.right_wheel_mps = wheelUpdate(s.right_wheel_mps, cmd.right_mps, a_lag, dv_max, p.wheel_speed_max_mps);

  // Ground truth: skid-steer slip widens the effective track.
  s.v_mps = 0.5 * (s.left_wheel_mps + s.right_wheel_mps);
  s.omega_radps = (s.right_wheel_mps - s.left_wheel_mps) / (p.slip_track_factor * p.body.track_m);
  s.accel_x_mps2 = (s.v_mps - v_old) / dt_s;
  integrateArc(s.X_WB, s.v_mps * dt_s, s.omega_radps * dt_s);

  // Encoders: scaled wheel travel and the nominal track (they know nothing of slip).
  const double k = 1.0 + p.encoder_scale_error;
  s.encoder_left_mps = k * s.left_wheel_mps;
  s.encoder_right_mps = k * s.right_wheel_mps;
  s.encoder_v_mps = 0.5 * (s.encoder_left_mps + s.encoder_right_mps);
  s.encoder_omega_radps = (s.encoder_right_mps - s.encoder_left_mps) / p.body.track_m;
  integrateArc(s.X_OB_encoders, s.encoder_v_mps * dt_s, s.encoder_omega_radps * dt_s);

  s.t_s += dt_s;
}

void SkidSteerPlatform::brake() {
  PlatformState& s = state_;
  s.left_wheel_mps = s.right_wheel_mps = 0.0;
  s.v_mps = s.omega_radps = 0.0;
  s.accel_x_mps2 = 0.0;
  s.encoder_left_mps = s.encoder_right_mps = 0.0;
  s.encoder_v_mps = s.encoder_omega_radps = 0.0;
}

}  // namespace ibis::robot
