#pragma once
/// The IBIS platform: a six-wheeled skid-steer vehicle driven by left/right wheel-speed commands.
/// Model (per side): command saturation at wheel_speed_max_mps, an acceleration limit, and a
/// first-order lag tau; the body turns with an effective track slip_track_factor * track_m
/// (skid-steer slip makes turning need more wheel-speed difference than a differential drive).
/// Encoders integrate the wheel speeds with the nominal track (and a scale error), separately
/// from ground truth, so odometry drifts in heading as on the real robot.
#include "ibis/core/geometry.h"
#include "ibis/core/wheel_speeds.h"
#include "ibis/core/sensor_specs.h"

namespace ibis::robot {

struct PlatformParams {
  double mass_kg{295.0};
  BodySpec body;                     ///< length, width, height, track (the robot file's platform section)
  double wheel_speed_max_mps{2.78};  ///< 10 km/h
  double wheel_accel_max_mps2{1.5};
  double wheel_lag_tau_s{0.15};
  double slip_track_factor{1.4};     ///< effective track / geometric track (>= 1)
  double encoder_scale_error{0.01};  ///< encoders over-read wheel travel by this fraction

  [[nodiscard]] Footprint footprint() const { return body.footprint(); }
};

struct PlatformState {
  double t_s{0.0};
  Pose2 X_WB;                     ///< ground truth
  double left_wheel_mps{0.0};     ///< actual wheel surface speeds
  double right_wheel_mps{0.0};
  double v_mps{0.0};              ///< body forward speed
  double omega_radps{0.0};        ///< body yaw rate
  double accel_x_mps2{0.0};       ///< body-frame acceleration (for the IMU)
  Pose2 X_OB_encoders;            ///< encoder odometry (odometry frame O = start pose)
  // What the encoders believe (scale error, nominal track): the odometry sensor reports these.
  double encoder_left_mps{0.0};
  double encoder_right_mps{0.0};
  double encoder_v_mps{0.0};
  double encoder_omega_radps{0.0};
};

class SkidSteerPlatform {
 public:
  SkidSteerPlatform(const PlatformParams& params, const Pose2& X_WB0);
  /// Advances by dt_s with the wheel command held constant (exact integration over arcs).
  /// The wheel speeds are updated first (saturation, lag, acceleration limit) and then held over
  /// the step (zero-order hold), so tau = 0 with a large acceleration limit is an ideal drive.
  void step(const WheelSpeeds& cmd, double dt_s);
  /// Stops the wheels at once (emergency stop on a bumper contact: brakes, not the lag).
  void brake();
  [[nodiscard]] const PlatformState& state() const { return state_; }
  [[nodiscard]] const PlatformParams& params() const { return params_; }
  /// Restores a previous state (used to undo a step that would penetrate an obstacle).
  void setState(const PlatformState& s) { state_ = s; }

 private:
  PlatformParams params_;
  PlatformState state_;
};

}  // namespace ibis::robot
